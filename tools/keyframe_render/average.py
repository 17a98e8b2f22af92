"""A blurred frame's PNG: the mean of its sub-frames, with ImageMagick, in linear light.

-set colorspace RGB: the sub-frames' values are linear light (POV-Ray wrote them with
File_Gamma=1.0, povray.py), so the mean is taken of light, not of sRGB codes (which
would darken every blurred edge), and -colorspace sRGB then encodes it, before -depth
8: left to the PNG writer, the encoding would come after the values were cut to 8 bits
in linear light, and the dark edges of a streak would lose up to 6 codes.
"""
import os
import subprocess

# ImageMagick's pixel cache holds 8 bytes a pixel (16-bit RGBA) an image, and Debian's
# policy.xml gives it 256 MiB of memory (then 512 MiB mapped and 1 GiB of disk, slowly,
# then it fails): 64 sub-frames of 1920x1080 are 1 GiB. So each average holds its
# images and its result in 192 MiB, and more sub-frames than that are averaged in
# groups first.
MEMORY = 192 * 1024 * 1024  # bytes
PIXEL = 8  # bytes


def group_size(width, height, override=None):
    """At most this many images in one average; OVERRIDE (KF_AVERAGE_GROUP, for the
    tests) in place of what fits in MEMORY."""
    group = int(override) if override else MEMORY // (width * height * PIXEL) - 1
    return max(group, 2)


def _fraction(weight, total):
    """WEIGHT / TOTAL with 9 decimals, cut (not rounded): -poly's weight."""
    return "%d.%09d" % (weight // total, weight * 1000000000 // total % 1000000000)


def mean_command(out, total, weighted):
    """convert's command line for the mean of WEIGHTED, (file, whole-number weight)
    pairs, weights summing to TOTAL, into OUT: a 16-bit linear MIFF, or with OUT a
    .png the final 8-bit sRGB PNG."""
    files = [name for name, _ in weighted]
    terms = " ".join("%s,1" % _fraction(weight, total) for _, weight in weighted)
    if out.endswith(".png") and total == len(files):
        # All weights 1 (no groups before): the plain mean, a third cheaper than -poly.
        return (["convert"] + files + ["-set", "colorspace", "RGB", "-evaluate-sequence", "mean",
                                       "-colorspace", "sRGB", "-depth", "8", "PNG24:" + out])
    if out.endswith(".png"):
        return (["convert"] + files + ["-set", "colorspace", "RGB", "-poly", terms,
                                       "-colorspace", "sRGB", "-depth", "8", "PNG24:" + out])
    return ["convert"] + files + ["-set", "colorspace", "RGB", "-poly", terms, "-depth", "16", "MIFF:" + out]


def commands(files, out, work, group):
    """The convert command lines, in order, that average FILES (weight 1 each) into the
    PNG OUT, at most GROUP images at a time: groups of nearly equal size first, into
    WORK/mean-LEVEL-G.miff, each weighted by its size after."""
    weighted = [(name, 1) for name in files]
    level = 0
    out_commands = []
    while len(weighted) > group:
        n = len(weighted)
        m = (n + group - 1) // group
        following = []
        for g in range(m):
            part = weighted[g * n // m:(g + 1) * n // m]
            total = sum(weight for _, weight in part)
            name = os.path.join(work, "mean-%d-%d.miff" % (level, g))
            out_commands.append(mean_command(name, total, part))
            following.append((name, total))
        weighted = following
        level += 1
    out_commands.append(mean_command(out, len(files), weighted))
    return out_commands


def average(files, out, work, group, log):
    """Runs commands(), their output into the open file LOG: convert's exit status (a
    negative one: stopped by that signal) at the first that fails, else 0."""
    for command in commands(files, out, work, group):
        # close_fds=False: the folder's lock is ImageMagick's too, as POV-Ray's (chunk.py).
        status = subprocess.run(command, stdin=subprocess.DEVNULL, stdout=log, stderr=log,
                                close_fds=False).returncode
        if status != 0:
            return status
    return 0
