"""The frame manifest keyframe writes beside its frames (docs/frame-manifest.md).

Its name and its patterns are keyframe's (src/frame_manifest.cpp); this module only
reads them and applies them.
"""
import os
import re

FORMAT = 1
SUFFIX = "frames.txt"  # the name is PREFIX + this: keyframe's frame_manifest_path()


class ManifestError(Exception):
    """A manifest that is missing or not one this module reads; the text says why."""


def path(directory, prefix):
    return os.path.join(directory, prefix + SUFFIX)


class Manifest:
    def __init__(self, directory, prefix, values, templates):
        self.directory = directory
        self.prefix = prefix
        self.values = values
        self.templates = templates
        try:
            self.frames = int(values["frames"])
            self.digits = int(values["digits"])
            self.subframes = int(values["subframes"])
            self.width = int(values["width"])
            self.height = int(values["height"])
            self.fps = values["fps"]
            self.scene_pattern = values["scene"]
            self.subframe_pattern = values["subframe_scene"]
            self.image_pattern = values["image"]
        except (KeyError, ValueError) as error:
            raise ManifestError("%s: a bad or missing value (%s): rerun keyframe"
                                % (path(directory, prefix), error)) from None
        # Each pattern takes its numbers and nothing else (a '%' of the prefix doubled,
        # as keyframe writes it): else every name made from it would be wrong.
        for key, numbers in (("scene", 1), ("subframe_scene", 2), ("image", 1)):
            try:
                values[key] % ((0,) * numbers)
            except (TypeError, ValueError) as error:
                raise ManifestError("%s: %s=%s is not a pattern of %d number%s (%s): rerun keyframe"
                                    % (path(directory, prefix), key, values[key], numbers,
                                       "s" if numbers > 1 else "", error)) from None

    @property
    def pov_scene(self):
        return self.values["pov_scene"]

    @property
    def pov_subframe_scene(self):
        return self.values["pov_subframe_scene"]

    @property
    def final(self):
        return self.frames - 1

    def scene(self, frame):
        return self.scene_pattern % frame

    def subframe_scene(self, frame, subframe):
        return self.subframe_pattern % (frame, subframe)

    def image(self, frame):
        return self.image_pattern % frame

    def scenes(self, frame):
        """The scenes whose images make frame's PNG: the frame's, then its sub-frames'."""
        names = [self.scene(frame)]
        if self.subframes > 1:
            names += [self.subframe_scene(frame, k) for k in range(self.subframes)]
        return names


def read(directory, prefix):
    """The manifest of DIRECTORY/PREFIX; ManifestError when there is none."""
    file = path(directory, prefix)
    try:
        with open(file, encoding="utf-8", errors="surrogateescape") as stream:
            text = stream.read()
    except FileNotFoundError:
        raise ManifestError(
            "no frame manifest %s beside the frames: they are from a keyframe older than it,"
            " or keyframe was not run with the prefix '%s'; rerun keyframe (make render does)"
            % (file, prefix)) from None
    except OSError as error:
        raise ManifestError("cannot read %s: %s" % (file, error.strerror)) from None
    values, templates = {}, []
    for line in text.splitlines():
        if not line or line.startswith("#"):
            continue
        key, equals, value = line.partition("=")
        if not equals:
            raise ManifestError("%s: not a line of key=value: '%s'; rerun keyframe" % (file, line))
        if key == "template":
            templates.append(value)
        else:
            values[key] = value
    if values.get("format") != str(FORMAT):
        raise ManifestError("%s is of format %s, not %d: rerun keyframe with this version's tools"
                            % (file, values.get("format", "(none)"), FORMAT))
    return Manifest(directory, prefix, values, templates)


def pattern_regex(pattern):
    """A regular expression matching the names a printf pattern of keyframe's makes
    (%%, %0Nd and %d only): the numbers are its groups."""
    out = []
    for token in re.split(r"(%%|%0?\d*d)", pattern):
        if token == "%%":
            out.append("%")
        elif re.fullmatch(r"%0?\d*d", token):
            width = token[1:-1].lstrip("0")
            out.append("([0-9]{%s})" % width if width else "([0-9]+)")
        else:
            out.append(re.escape(token))
    return re.compile("".join(out))


def main(argv):
    """frame-manifest TOOL DIR PREFIX KEY...: the values of KEYs, one a line, for the
    shell tools; a missing manifest is TOOL's error (status 1)."""
    import sys
    if len(argv) < 4:
        print("usage: frame-manifest TOOL DIR PREFIX KEY...", file=sys.stderr)
        return 2
    tool, directory, prefix, keys = argv[0], argv[1], argv[2], argv[3:]
    try:
        m = read(directory, prefix)
    except ManifestError as error:
        print("%s: error: %s" % (tool, error), file=sys.stderr)
        return 1
    for key in keys:
        if key not in m.values:
            print("%s: error: %s has no %s: rerun keyframe" % (tool, path(directory, prefix), key), file=sys.stderr)
            return 1
        sys.stdout.write(m.values[key] + "\n")
    return 0
