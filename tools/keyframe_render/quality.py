"""POV-Ray's settings: make render's frames, each sub-frame of a blurred frame, make
preview's drafts, and what tools/bench-quality measures them against.

The one file that says them. The chunks take their defaults from here (chunk.py), the
Makefile its QUALITY, SUBFRAME_QUALITY and PREVIEW_QUALITY and the viewer's P its
frame's (both read the NAME = "..." lines below as they are, the viewer's build into a
header: keep each one line of one quoted string), the shell tests them through
python3 -m keyframe_render.quality NAME, and bench-quality its candidates
(docs/benchmarks.md has the measurements).
"""
import re
import sys

# Frames: the cheapest setting whose PSNR against REFERENCE was no lower than
# OLD_QUALITY's on any sampled frame.
QUALITY = "+AM2 +A0.3 +R2"
# Sub-frames: no antialiasing. Each sub-frame's camera is shifted by its own stratified
# sub-pixel offset (keyframe writes them, docs/motion-blur.md), so their mean is the
# antialiased frame: 8 sub-frames are 8 well-spread samples a pixel.
SUBFRAME_QUALITY = "-A"
# Drafts: the cheapest setting whose every sampled frame still reads (PSNR >= 30 dB,
# SSIM >= 0.95 against REFERENCE): -A, 35 dB. -A +Q8 was 8 % cheaper but leaves out
# the fog (22 dB): the far ground and the horizon change.
PREVIEW_QUALITY = "-A"
DEFAULTS = {"QUALITY": QUALITY, "SUBFRAME_QUALITY": SUBFRAME_QUALITY, "PREVIEW_QUALITY": PREVIEW_QUALITY}

# What bench-quality measures against: a render far finer than any candidate (1.8 CPU
# s a frame at 640x480), and make render's setting before QUALITY, which QUALITY had to
# match on every sampled frame.
REFERENCE = "+AM2 +A0.02 +R4"
OLD_QUALITY = "+A0.3"
# A blurred frame's reference: 32 sub-frames, each antialiased finely (each camera is
# shifted too, so this is far beyond what the sub-frames' mean needs).
BLUR_REFERENCE = "+AM2 +A0.05 +R3"
# The candidates: antialiasing method, threshold and depth, jitter, and the quality
# level (+Q; the default template has no reflection, media or radiosity, so +Q8 and
# up are the same scene). Jittered rows are measured but not chosen: the jitter is
# different in every frame and shimmers in an animation.
CANDIDATES = [
    OLD_QUALITY,
    "+A0.3 +R2",
    "+A0.5",
    "+AM2 +A0.3 +R1",
    QUALITY,
    "+AM2 +A0.35 +R2",
    "+AM2 +A0.4 +R2",
    "+AM2 +A0.5 +R2",
    "+AM2 +A0.2 +R2",
    "+AM2 +A0.3 +R3",
    "+AM2 +A0.3 +R2 +J",
    "-A",
    "-A +Q8",
    "-A +Q3",
]

# The words a setting may hold: a word POV-Ray would take for something else (+W64,
# an output option) must not reach it.
WORD = re.compile(r"[+-]A([0-9]*\.?[0-9]+)?|\+AM[12]|\+R[1-9]|[+-]J([0-9]*\.?[0-9]+)?|[+-]Q([0-9]|1[01])")
WORDS = "+A, +A<threshold>, -A, +AM1, +AM2, +R<1..9>, +J, +J<amount>, -J, +Q<0..11>"


class QualityError(Exception):
    """A setting with a word that is not one of WORDS; the text says which."""


def words(variable, value, default):
    """The words of VALUE (the environment's VARIABLE, or None), each checked. Unset,
    empty or blank, it is DEFAULT (as make's QUALITY= is): no settings at all is never
    what was meant. Only its first line counts, as a shell's read takes it."""
    found = (value or "").partition("\n")[0].split()
    if not found:
        value = default
        found = default.split()
    for word in found:
        if not WORD.fullmatch(word):
            raise QualityError("%s='%s': '%s' is not one of %s" % (variable, value, word, WORDS))
    return found


def main(argv):
    """python3 -m keyframe_render.quality NAME: the default NAME (QUALITY,
    SUBFRAME_QUALITY or PREVIEW_QUALITY), for make and the shell tests."""
    if len(argv) != 1 or argv[0] not in DEFAULTS:
        print("usage: python3 -m keyframe_render.quality %s" % "|".join(DEFAULTS), file=sys.stderr)
        return 2
    print(DEFAULTS[argv[0]])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
