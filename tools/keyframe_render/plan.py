"""Which frames need rendering, cut into chunks of consecutive frames.

A frame needs rendering when its PNG is missing, or not newer than its scene or any
of its sub-frame scenes, or older than a template (.inc) in the folder. The chunks
are runs of consecutive frames, each at most ceil(TODO / CHUNKS) long: a process pays
POV-Ray's start-up once a chunk, and POV-Ray's own animation loop (+SF/+EF) walks a
contiguous run. There are ceil(TODO / size) of them or more (more when the frames
to render have gaps): CHUNKS when it divides TODO, fewer otherwise (198 frames in 37
chunks are 33 runs of 6), as the bash plan before this one cut them.
"""
import os

from . import manifest as manifest_module


class PlanError(Exception):
    """The scenes on disk are not those the manifest describes; the text says how."""


class Plan:
    def __init__(self, manifest, todo, chunks):
        self.manifest = manifest
        self.todo = todo  # frame numbers, ascending
        self.chunks = chunks  # (first, last) frame numbers

    @property
    def total(self):
        return self.manifest.frames


def chunk(todo, chunks):
    """TODO (ascending frame numbers) cut into contiguous runs of at most
    ceil(len(TODO) / CHUNKS) frames."""
    if not todo:
        return []
    size = -(-len(todo) // chunks)
    runs = []
    first = last = todo[0]
    for frame in todo[1:]:
        if frame == last + 1 and frame - first < size:
            last = frame
        else:
            runs.append((first, last))
            first = last = frame
    runs.append((first, last))
    return runs


def _mtime(directory, name):
    try:
        return os.stat(os.path.join(directory, name)).st_mtime_ns
    except FileNotFoundError:
        return None


def _subframe_sets(m, names):
    """Each frame's sub-frame numbers as found on disk, and the frame numbers of
    sub-frame scenes beyond the manifest's frames."""
    regex = manifest_module.pattern_regex(m.subframe_pattern)
    sets = [[] for _ in range(m.frames)]
    orphans = {}
    for name in names:
        match = regex.fullmatch(name)
        if not match:
            continue
        frame, subframe = int(match.group(1)), int(match.group(2))
        if m.subframe_scene(frame, subframe) != name:
            continue  # other digits than keyframe's: not one of its names
        if frame < m.frames:
            sets[frame].append(subframe)
        else:
            orphans.setdefault(frame, []).append(subframe)
    for found in sets:
        found.sort()
    return sets, orphans


def _shown(m, frame, subframes):
    """' _s00 _s01' for a frame's sub-frames, or ' none'."""
    stem = m.scene(frame)[:-len(".pov")]
    if not subframes:
        return " none"
    return "".join(" " + m.subframe_scene(frame, k)[len(stem):-len(".pov")] for k in subframes)


def check_subframes(m, names, where):
    """PlanError unless every frame has exactly the manifest's sub-frame scenes."""
    expected = list(range(m.subframes)) if m.subframes > 1 else []
    sets, orphans = _subframe_sets(m, names)
    for frame in sorted(orphans):
        raise PlanError(
            "render-plan: error: sub-frame scenes without their frame in '%s': %s is missing beside%s;"
            " rerun keyframe to tidy them" % (where, m.scene(frame), _shown(m, frame, orphans[frame])))
    if all(found == expected for found in sets):
        return
    stem0 = m.scene(0)[:-len(".pov")]
    for frame, found in enumerate(sets):
        if found != sets[0]:
            raise PlanError(
                "render-plan: error: the sub-frame scenes in '%s' differ between frames: %s has%s, %s has%s;"
                " rerun keyframe to tidy them"
                % (where, stem0, _shown(m, 0, sets[0]), m.scene(frame)[:-len(".pov")], _shown(m, frame, found)))
    raise PlanError(
        "render-plan: error: every frame in '%s' has the sub-frame scenes%s, where %s says %d a frame;"
        " rerun keyframe to tidy them"
        % (where, _shown(m, 0, sets[0]), manifest_module.path(m.directory, m.prefix), m.subframes))


def make(directory, prefix, chunks):
    """The plan for DIRECTORY/PREFIX in at most CHUNKS chunks (ManifestError, PlanError)."""
    m = manifest_module.read(directory, prefix)
    where = os.path.abspath(directory)
    names = os.listdir(directory)
    present = set(names)
    # Every include file beside the frames counts, not only the manifest's: a template
    # may include others of its own.
    templates = {n for n in names if n.endswith(".inc")} | set(m.templates)
    newest_template = max((t for t in (_mtime(directory, n) for n in templates) if t is not None),
                          default=None)
    for frame in range(m.frames):
        if m.scene(frame) not in present:
            raise PlanError("render-plan: error: %s is missing in '%s' (%s lists %d frames):"
                            " rerun keyframe to tidy them"
                            % (m.scene(frame), where, manifest_module.path(directory, prefix), m.frames))
    check_subframes(m, names, where)
    todo = []
    for frame in range(m.frames):
        png = _mtime(directory, m.image(frame))
        fresh = png is not None and (newest_template is None or newest_template <= png)
        for scene in m.scenes(frame):
            if not fresh:
                break
            scene_time = _mtime(directory, scene)
            fresh = scene_time is None or png > scene_time
        if not fresh:
            todo.append(frame)
    return Plan(m, todo, chunk(todo, chunks))
