"""make render's driver: the plan, the chunks and their coordination (docs/rendering.md).

Standard library only: a minimal Debian has python3 and nothing more. The frames'
names come from the manifest keyframe writes beside them (frame_manifest.py), never
from a rule of our own.
"""
