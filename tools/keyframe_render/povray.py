"""How POV-Ray is run over the frames: the driver scene, the animation loop's frame
numbers and the command line (docs/rendering.md).

POV-Ray's own animation loop walks a chunk: the driver scene includes the frame (or
sub-frame) named by frame_number, and +SF/+EF pick the chunk out of +KFI1 +KFF(last),
the same for every chunk (a per-chunk +KFI/+KFF would restart the clock; numbers start
at 1 because +SF/+EF below 1 are read as fractions of the animation). With N
sub-frames a frame, animation frame p + 1 is sub-frame p mod N of frame p div N. POV-Ray
names its own output, BASE and the number padded to the digits of +KFF (image()).
"""
import os
import subprocess
import sys

from . import common
from . import manifest as manifest_module
from . import quality as quality_module


def driver_name(prefix):
    """The driver scene's path, relative to the frames' folder."""
    return os.path.join(common.WORK, common.safe(prefix) + "driver.pov")


def driver_text(m):
    """The driver scene for the frames of manifest M, naming them by the manifest's own
    expressions of KF_Render_Frame (and KF_Render_Subframe)."""
    if m.subframes == 1:
        return ("// Renders frame frame_number - 1 of %s (tools/keyframe_render).\n"
                "#declare KF_Render_Frame = frame_number - 1;\n"
                "#include %s\n" % (m.prefix, m.pov_scene))
    return ("// Renders sub-frame mod(frame_number - 1, %d) of frame div(frame_number - 1, %d)"
            " of %s (tools/keyframe_render).\n"
            "#declare KF_Render_Frame = div(frame_number - 1, %d);\n"
            "#declare KF_Render_Subframe = mod(frame_number - 1, %d);\n"
            "#include %s\n" % (m.subframes, m.subframes, m.prefix, m.subframes, m.subframes,
                               m.pov_subframe_scene))


def write_driver(directory, prefix, m):
    """The driver scene written whole and renamed: chunks on other nodes may be reading
    it. Returns its path relative to DIRECTORY."""
    name = driver_name(prefix)
    target = os.path.join(directory, name)
    os.makedirs(os.path.dirname(target), exist_ok=True)
    temporary = "%s.%d" % (target, os.getpid())
    with open(temporary, "w", encoding="utf-8", errors="surrogateescape") as stream:
        stream.write(driver_text(m))
    os.replace(temporary, target)
    return name


def number(frame, subframe, subframes):
    """The animation frame number of FRAME's SUBFRAME (0 without sub-frames)."""
    return frame * subframes + subframe + 1


def frame_of(animation_number, subframes):
    """(frame, sub-frame) of an animation frame number: number()'s inverse."""
    return divmod(animation_number - 1, subframes)


def last_number(final, subframes):
    """+KFF for an animation whose last frame is FINAL: at least 2, as +KFI1 +KFF1 is a
    still to POV-Ray, with frame_number 0."""
    return max(number(final, subframes - 1, subframes), 2)


def extension(subframes):
    """A frame is an 8-bit sRGB PNG; a sub-frame (SUBFRAMES > 1) a 16-bit PPM in linear
    light (File_Gamma=1.0: its mean is taken of light, average.py), a PPM and not a PNG
    because an image read once is not worth compressing (a quarter of a sub-frame's
    cost at 640x480)."""
    return "ppm" if subframes > 1 else "png"


def output(subframes):
    return ["+FN"] if subframes == 1 else ["+FP16", "File_Gamma=1.0"]


def image(base, animation_number, last, ext):
    """The name POV-Ray gives the image of ANIMATION_NUMBER under +O<BASE> +KFF<LAST>."""
    return "%s%0*d.%s" % (base, len(str(last)), animation_number, ext)


def threads_words(threads):
    # +WT: POV-Ray would start a thread per online CPU, whatever this process was given
    # (None: that, as for a benchmark of POV-Ray's own threading).
    return [] if threads is None else ["+WT%d" % threads]


def command(scene, base, last, start, end, width, height, quality, threads, subframes=1, formats=None):
    """POV-Ray's command line: the animation frames START..END of +KFI1 +KFF<LAST> of
    SCENE, each into image(BASE, ...) as output(SUBFRAMES) says (or FORMATS, its
    words), at QUALITY (its words) with THREADS render threads."""
    return (["povray", "+I" + scene, "+O" + base, "+KFI1", "+KFF%d" % last, "+SF%d" % start, "+EF%d" % end,
             "+W%d" % width, "+H%d" % height] + list(quality) + (formats or output(subframes)) + ["-D"]
            + threads_words(threads))


def list_driver_text(scenes):
    """A driver scene over SCENES in turn, animation frame i + 1 the i-th: for renders
    of chosen frames (tools/bench-quality) in one POV-Ray process, as a chunk is."""
    return ("#switch (frame_number)\n"
            + "".join('  #case (%d) #include "%s" #break\n' % (i + 1, scene) for i, scene in enumerate(scenes))
            + "#end\n")


def still(scene, out, width, height, quality, threads=None):
    """POV-Ray's command line for one image of SCENE into the PNG OUT at QUALITY (its
    words), as the viewer's P renders one (src/view/povray_snapshot.cpp)."""
    return (["povray", "+I" + scene, "+O" + out, "+W%d" % width, "+H%d" % height] + list(quality)
            + ["-D", "+FN"] + threads_words(threads))


def animation(directory, prefix, width, height, quality):
    """Every frame of DIRECTORY/PREFIX (unblurred) in one POV-Ray process with its own
    threading, each image then renamed to the frame's PNG: POV-Ray's exit status."""
    m = manifest_module.read(directory, prefix)
    scene = write_driver(directory, prefix, m)
    last = last_number(m.final, 1)
    base = os.path.join(common.WORK, common.safe(prefix) + "animation")
    status = subprocess.run(command(scene, base, last, 1, m.frames, width, height, quality, None),
                            cwd=directory).returncode
    for frame in range(m.frames if status == 0 else 0):
        os.replace(os.path.join(directory, image(base, number(frame, 0, 1), last, "png")),
                   os.path.join(directory, m.image(frame)))
    return status


def main(argv):
    """For the shell tools, at make render's quality and POV-Ray's own threading:
    python3 -m keyframe_render.povray still SCENE OUT.png WIDTH HEIGHT [THREADS]: one image;
    python3 -m keyframe_render.povray animation DIR PREFIX WIDTH HEIGHT: every frame in one
    process. POV-Ray's exit status."""
    quality = quality_module.QUALITY.split()
    if len(argv) in (5, 6) and argv[0] == "still":
        threads = int(argv[5]) if len(argv) == 6 else None
        return subprocess.run(still(argv[1], argv[2], int(argv[3]), int(argv[4]), quality, threads)).returncode
    if len(argv) == 5 and argv[0] == "animation":
        try:
            return animation(argv[1], argv[2], int(argv[3]), int(argv[4]), quality)
        except manifest_module.ManifestError as e:
            print("povray: error: %s" % e, file=sys.stderr)
            return 1
    print("usage: python3 -m keyframe_render.povray still SCENE OUT.png WIDTH HEIGHT [THREADS]\n"
          "       python3 -m keyframe_render.povray animation DIR PREFIX WIDTH HEIGHT", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
