"""What the local and the Slurm render share: the lock, the working names, the driver
scene, and the checks before anything starts."""
import fcntl
import glob
import os
import re
import shutil
import sys

from . import manifest as manifest_module
from . import plan as plan_module

WORK = ".kf-render"
# The lock's descriptor once taken: the chunks are given it too, so that a chunk left
# running by a driver killed outright keeps its folder from a second render.
held = []


def safe(prefix):
    """The prefix as POV-Ray's command line takes it in +I/+O paths (no spaces), and as
    the working files' names use it: anything but letters, digits, '.', '-', '_' made '_'."""
    return re.sub(r"[^A-Za-z0-9._-]", "_", prefix)


def error(tool, text):
    print("%s: error: %s" % (tool, text), file=sys.stderr, flush=True)


def lock(tool, directory, prefix):
    """The folder's lock for PREFIX, held until the process ends; None when another
    render holds it (said so). One render at a time in a folder: a second would take
    the first one's frames and working files from under it."""
    os.makedirs(os.path.join(directory, WORK), exist_ok=True)
    fd = os.open(os.path.join(directory, WORK, safe(prefix) + "lock"),
                 os.O_WRONLY | os.O_CREAT | os.O_TRUNC | os.O_CLOEXEC, 0o666)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        error(tool, "another render of %sNNNN.pov is running in %s" % (prefix, directory))
        return None
    held.append(fd)
    return fd


def remove_stale_work(directory, prefix):
    """Working folders of a render killed outright (SIGKILL, a lost node): the lock is
    ours, so none of them is in use."""
    pattern = os.path.join(directory, WORK, glob.escape(safe(prefix)) + "[0-9]*-[0-9]*")
    for folder in glob.glob(pattern):
        shutil.rmtree(folder, ignore_errors=True)


def work_stem(prefix):
    """The start of a chunk's working folder's name, relative to the frames' folder
    (shell-safe: safe() leaves no character a shell reads)."""
    return os.path.join(WORK, safe(prefix))


def work_folder(prefix, first, last):
    """A chunk's working folder, relative to the frames' folder."""
    return "%s%d-%d" % (work_stem(prefix), first, last)


def write_driver(directory, prefix, m):
    """The scene POV-Ray's animation loop renders: it includes the frame (or sub-frame)
    frame_number stands for, named by the manifest's own expression. Written whole and
    renamed: chunks on other nodes may be reading it. Returns its path relative to
    DIRECTORY."""
    name = os.path.join(WORK, safe(prefix) + "driver.pov")
    if m.subframes == 1:
        text = ("// Renders frame frame_number - 1 of %s (tools/keyframe_render).\n"
                "#declare KF_Render_Frame = frame_number - 1;\n"
                "#include %s\n" % (m.prefix, m.pov_scene))
    else:
        text = ("// Renders sub-frame mod(frame_number - 1, %d) of frame div(frame_number - 1, %d)"
                " of %s (tools/keyframe_render).\n"
                "#declare KF_Render_Frame = div(frame_number - 1, %d);\n"
                "#declare KF_Render_Subframe = mod(frame_number - 1, %d);\n"
                "#include %s\n" % (m.subframes, m.subframes, m.prefix, m.subframes, m.subframes,
                                   m.pov_subframe_scene))
    target = os.path.join(directory, name)
    temporary = "%s.%d" % (target, os.getpid())
    with open(temporary, "w", encoding="utf-8", errors="surrogateescape") as stream:
        stream.write(text)
    os.replace(temporary, target)
    return name


def chunk_command(tools, directory, driver, work, state, width, height, threads, m, first, last):
    """render-chunk's arguments for one chunk: every name it needs comes from here."""
    return [os.path.join(tools, "render-chunk"), directory, driver, work, state, str(width), str(height),
            str(threads), str(m.final), str(m.subframes), m.scene_pattern, m.subframe_pattern,
            m.image_pattern, str(first), str(last)]


def start(tool, directory, prefix, chunks):
    """The folder locked for this render, stale work removed, and the plan; None once
    what stops it is said."""
    if lock(tool, directory, prefix) is None:
        return None
    remove_stale_work(directory, prefix)
    try:
        return plan_module.make(directory, prefix, chunks)
    except manifest_module.ManifestError as e:
        error(tool, str(e))
    except plan_module.PlanError as e:
        print(e, file=sys.stderr, flush=True)
    return None


def blur_words(m):
    return ", %d sub-frames each, averaged in linear light" % m.subframes if m.subframes > 1 else ""
