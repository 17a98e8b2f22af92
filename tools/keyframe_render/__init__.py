"""make render's driver: the plan, the chunks and their coordination, and how POV-Ray
is run (docs/rendering.md).

Standard library only: a minimal Debian has python3 and nothing more. The frames'
names come from the manifest keyframe writes beside them (manifest.py), never from a
rule of our own; POV-Ray's settings from quality.py, its command line, the driver
scene and the sub-frame numbering from povray.py, a blurred frame's mean from
average.py, and one chunk is chunk.py.
"""
