"""tools/keyframe_render without POV-Ray: the plan, the chunks, a failure and an
interrupt, with the stand-ins of tests/checkers/fake/ on PATH (they record their
arguments and write whole 1x1 PNGs). Run by CTest (render.driver-pytest) or by hand:
pytest-3 tests/render/test_render_driver.py. Anything that takes time is waited for
by its event (a file appearing, a process ending), never by a fixed sleep.
"""
import fcntl
import os
import random
import re
import signal
import subprocess
import sys
import time

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TOOLS = os.path.join(ROOT, "tools")
FAKE = os.path.join(ROOT, "tests", "checkers", "fake")
sys.path.insert(0, TOOLS)

from keyframe_render import manifest, plan  # noqa: E402

DEADLINE = 120  # s: the most any event here is waited for, on a loaded machine


def write_frames(directory, prefix="f_", frames=10, subframes=1):
    """Scenes, a template and a manifest as keyframe writes them (docs/frame-manifest.md)."""
    os.makedirs(directory, exist_ok=True)
    stem = prefix.replace("%", "%%") + "%04d"
    lines = ["# test", "format=1", "prefix=" + prefix, "frames=%d" % frames, "digits=4",
             "subframes=%d" % subframes, "shutter=0.5", "fps=2", "t0=0", "width=32", "height=24",
             "template=default.inc", "scene=%s.pov" % stem, "subframe_scene=%s_s%%02d.pov" % stem,
             "image=%s.png" % stem, "first=", "last=",
             'pov_scene=concat("%s", str(KF_Render_Frame, -4, 0), ".pov")' % prefix,
             'pov_subframe_scene=concat("%s", str(KF_Render_Frame, -4, 0), "_s", str(KF_Render_Subframe, -2, 0), ".pov")' % prefix]
    with open(os.path.join(directory, prefix + "frames.txt"), "w") as stream:
        stream.write("\n".join(lines) + "\n")
    with open(os.path.join(directory, "default.inc"), "w") as stream:
        stream.write("// template\n")
    for i in range(frames):
        open(os.path.join(directory, "%s%04d.pov" % (prefix, i)), "w").close()
        for k in range(subframes if subframes > 1 else 0):
            open(os.path.join(directory, "%s%04d_s%02d.pov" % (prefix, i, k)), "w").close()
    return directory


def set_time(path, seconds):
    os.utime(path, ns=(seconds * 10**9, seconds * 10**9))


def age_all(directory, scenes=1000, pngs=2000):
    """Scenes and templates at SCENES, PNGs at PNGS (seconds since the epoch)."""
    for name in os.listdir(directory):
        path = os.path.join(directory, name)
        if name.endswith((".pov", ".inc")):
            set_time(path, scenes)
        elif name.endswith(".png"):
            set_time(path, pngs)


def touch_pngs(directory, prefix="f_", frames=10):
    for i in range(frames):
        open(os.path.join(directory, "%s%04d.png" % (prefix, i)), "w").close()


@pytest.fixture
def env(tmp_path):
    environment = dict(os.environ)
    environment["PATH"] = FAKE + os.pathsep + environment["PATH"]
    environment["KF_FAKE_LOG"] = str(tmp_path / "calls.log")
    return environment


def render_frames(directory, prefix, jobs, env, **kwargs):
    return subprocess.run([os.path.join(TOOLS, "render-frames"), str(directory), prefix, "32", "24", str(jobs)],
                          env=env, capture_output=True, text=True, timeout=DEADLINE, **kwargs)


def povray_calls(env):
    """Each POV-Ray call's (+SF, +EF, +KFF)."""
    if not os.path.exists(env["KF_FAKE_LOG"]):
        return []
    calls = []
    with open(env["KF_FAKE_LOG"]) as stream:
        for line in stream:
            if line.startswith("+I"):
                numbers = {k: int(v) for k, v in re.findall(r"\+(SF|EF|KFF)(\d+)", line)}
                calls.append((numbers["SF"], numbers["EF"], numbers["KFF"]))
    return sorted(calls)


def leftovers(directory):
    work = os.path.join(directory, ".kf-render")
    return sorted(n for n in os.listdir(work) if not n.endswith(("driver.pov", "lock")))


# The plan: the up-to-date rule.

def test_fresh_frames_need_nothing(tmp_path):
    write_frames(tmp_path)
    touch_pngs(tmp_path)
    age_all(tmp_path)
    assert plan.make(str(tmp_path), "f_", 4).todo == []


def test_a_frame_renders_when_its_png_is_missing_or_not_newer_than_its_scene(tmp_path):
    write_frames(tmp_path)
    touch_pngs(tmp_path)
    age_all(tmp_path)
    os.remove(tmp_path / "f_0002.png")
    set_time(tmp_path / "f_0005.pov", 2000)  # as old as its PNG: not up to date
    set_time(tmp_path / "f_0007.pov", 2500)
    assert plan.make(str(tmp_path), "f_", 4).todo == [2, 5, 7]


def test_a_template_newer_than_a_png_renders_it_and_one_as_old_does_not(tmp_path):
    write_frames(tmp_path)
    touch_pngs(tmp_path)
    age_all(tmp_path)
    set_time(tmp_path / "default.inc", 2000)
    assert plan.make(str(tmp_path), "f_", 4).todo == []
    with open(tmp_path / "extra.inc", "w"):
        pass  # any include beside the frames counts: a template's own include
    set_time(tmp_path / "extra.inc", 2001)
    assert plan.make(str(tmp_path), "f_", 4).todo == list(range(10))


def test_a_newer_subframe_renders_its_frame(tmp_path):
    write_frames(tmp_path, subframes=3)
    touch_pngs(tmp_path)
    age_all(tmp_path)
    set_time(tmp_path / "f_0004_s02.pov", 2500)
    assert plan.make(str(tmp_path), "f_", 4).todo == [4]


# The plan: scenes that are not the manifest's.

def test_a_missing_subframe_is_named(tmp_path):
    write_frames(tmp_path, subframes=4)
    os.remove(tmp_path / "f_0002_s01.pov")
    with pytest.raises(plan.PlanError, match="render-plan: error: the sub-frame scenes in .* differ between frames:"
                       " f_0000 has _s00 _s01 _s02 _s03, f_0002 has _s00 _s02 _s03; rerun keyframe"):
        plan.make(str(tmp_path), "f_", 4)


def test_an_extra_subframe_is_named(tmp_path):
    write_frames(tmp_path, subframes=4)
    open(tmp_path / "f_0004_s04.pov", "w").close()
    with pytest.raises(plan.PlanError, match="f_0004 has _s00 _s01 _s02 _s03 _s04; rerun keyframe"):
        plan.make(str(tmp_path), "f_", 4)


def test_subframes_without_their_frame_and_subframes_the_manifest_does_not_list(tmp_path):
    write_frames(tmp_path, subframes=2)
    open(tmp_path / "f_0010_s00.pov", "w").close()
    with pytest.raises(plan.PlanError, match="without their frame .*f_0010.pov is missing beside _s00"):
        plan.make(str(tmp_path), "f_", 4)
    os.remove(tmp_path / "f_0010_s00.pov")
    write_frames(tmp_path / "plain")
    for i in range(10):
        open(tmp_path / "plain" / ("f_%04d_s00.pov" % i), "w").close()
    with pytest.raises(plan.PlanError, match="every frame .* has the sub-frame scenes _s00, where .* says 1"):
        plan.make(str(tmp_path / "plain"), "f_", 4)


def test_a_missing_scene_and_a_missing_manifest_say_to_rerun_keyframe(tmp_path):
    write_frames(tmp_path)
    os.remove(tmp_path / "f_0003.pov")
    with pytest.raises(plan.PlanError, match="f_0003.pov is missing .* rerun keyframe"):
        plan.make(str(tmp_path), "f_", 4)
    with pytest.raises(manifest.ManifestError, match="no frame manifest .*g_frames.txt.* rerun keyframe"):
        plan.make(str(tmp_path), "g_", 4)


# The chunks.

def test_a_pattern_with_a_lone_percent_is_refused(tmp_path, env):
    """A manifest whose patterns do not take exactly their numbers (a prefix's '%' not
    doubled) is an error naming it, not a traceback."""
    write_frames(tmp_path, prefix="a%b_", frames=2)
    file = tmp_path / "a%b_frames.txt"
    file.write_text(file.read_text().replace("a%%b_", "a%b_"))
    result = render_frames(tmp_path, "a%b_", 1, env)
    assert result.returncode == 1
    assert result.stderr.startswith("render-frames: error: %s: scene=a%%b_%%04d.pov is not a pattern of 1 number"
                                    % file), result.stderr
    assert "Traceback" not in result.stderr


def test_chunks_of_consecutive_frames_and_new_ones_after_a_gap():
    assert plan.chunk(list(range(31)), 4) == [(0, 7), (8, 15), (16, 23), (24, 30)]
    assert plan.chunk([2, 3, 4, 10] + list(range(17, 27)), 4) == [(2, 4), (10, 10), (17, 20), (21, 24), (25, 26)]
    assert plan.chunk([5], 8) == [(5, 5)]
    assert plan.chunk([], 8) == []


def test_chunks_cover_every_frame_once_none_too_long():
    rng = random.Random(7)
    for _ in range(300):
        todo = sorted(rng.sample(range(200), rng.randint(1, 200)))
        jobs = rng.randint(1, 40)
        chunks = plan.chunk(todo, jobs)
        size = -(-len(todo) // jobs)
        covered = [f for first, last in chunks for f in range(first, last + 1)]
        assert covered == todo
        assert all(last - first + 1 <= size for first, last in chunks)
        # As many as runs of SIZE need (JOBS, when JOBS divides the frames).
        assert len(chunks) >= -(-len(todo) // size)


def test_render_frames_gives_each_chunk_its_frames(tmp_path, env):
    write_frames(tmp_path, frames=31)
    result = render_frames(tmp_path, "f_", 4, env)
    assert result.returncode == 0, result.stderr
    assert "rendering 31 of 31 frames" in result.stdout
    assert povray_calls(env) == [(1, 8, 31), (9, 16, 31), (17, 24, 31), (25, 31, 31)]
    assert len([n for n in os.listdir(tmp_path) if n.endswith(".png")]) == 31
    os.remove(env["KF_FAKE_LOG"])
    result = render_frames(tmp_path, "f_", 4, env)
    assert "render-frames: all 31 frames in %s are up to date" % tmp_path in result.stdout
    assert povray_calls(env) == []


def test_render_frames_with_subframes_walks_them(tmp_path, env):
    write_frames(tmp_path, frames=5, subframes=3)
    result = render_frames(tmp_path, "f_", 2, env)
    assert result.returncode == 0, result.stderr
    assert povray_calls(env) == [(1, 9, 15), (10, 15, 15)]
    assert sorted(n for n in os.listdir(tmp_path) if n.endswith(".png")) == ["f_%04d.png" % i for i in range(5)]



def default_settings(name):
    """A default of keyframe_render/quality.py (QUALITY, ...), as make reads it."""
    result = subprocess.run([sys.executable, "-m", "keyframe_render.quality", name], env=dict(os.environ, PYTHONPATH=TOOLS),
                            capture_output=True, text=True, check=True)
    return result.stdout.split()


def povray_words(env):
    """The words of each POV-Ray call the stand-in recorded."""
    with open(env["KF_FAKE_LOG"]) as stream:
        return [line.split() for line in stream if line.startswith("+I")]


@pytest.mark.parametrize("value", [None, "", "  "], ids=["unset", "empty", "blank"])
def test_unset_and_empty_settings_are_the_defaults(tmp_path, env, value):
    """KF_QUALITY and KF_SUBFRAME_QUALITY set empty mean their defaults, as unset does
    (and as make's QUALITY= does): an empty variable never renders with no settings."""
    for name in ("KF_QUALITY", "KF_SUBFRAME_QUALITY"):
        env.pop(name, None)
        if value is not None:
            env[name] = value
    write_frames(tmp_path / "plain", frames=2)
    write_frames(tmp_path / "blur", frames=2, subframes=2)
    for folder, settings in (("plain", "QUALITY"), ("blur", "SUBFRAME_QUALITY")):
        open(env["KF_FAKE_LOG"], "w").close()
        result = render_frames(tmp_path / folder, "f_", 1, env)
        assert result.returncode == 0, result.stderr
        words = default_settings(settings)
        assert words and words != default_settings("QUALITY" if settings != "QUALITY" else "SUBFRAME_QUALITY")
        for call in povray_words(env):
            chosen = [w for w in call if re.match(r"^[+-](A|AM|R|J|Q)", w)]
            assert chosen == words, (folder, call)


def test_settings_given_reach_povray_in_place_of_the_defaults(tmp_path, env):
    env["KF_QUALITY"] = "+A0.5 +R3"
    write_frames(tmp_path, frames=2)
    result = render_frames(tmp_path, "f_", 1, env)
    assert result.returncode == 0, result.stderr
    for call in povray_words(env):
        assert [w for w in call if re.match(r"^[+-](A|AM|R|J|Q)", w)] == ["+A0.5", "+R3"]


# The failure path.

def test_a_failing_frame_is_named_and_the_frames_before_it_kept(tmp_path, env):
    write_frames(tmp_path, frames=10)
    env["KF_FAKE_FAIL_AT"] = "6"
    result = render_frames(tmp_path, "f_", 1, env)
    assert result.returncode == 1
    assert re.search(r"render-frames: error: POV-Ray failed on .*/f_0005\.pov", result.stderr), result.stderr
    assert "broken on purpose" in result.stderr
    assert "render-frames: stopped; the frames rendered so far are kept" in result.stderr
    assert all(os.path.exists(tmp_path / ("f_%04d.png" % i)) for i in range(5))
    assert not os.path.exists(tmp_path / "f_0005.png")
    assert leftovers(tmp_path) == []


def test_no_povray_no_manifest_and_a_held_lock_are_refused(tmp_path, env):
    write_frames(tmp_path)
    no_povray = dict(env, PATH="/nonexistent")
    result = subprocess.run([sys.executable, os.path.join(TOOLS, "render-frames"), str(tmp_path), "f_", "32", "24", "2"],
                            env=no_povray, capture_output=True, text=True, timeout=DEADLINE)
    assert result.returncode == 1 and "povray is not installed" in result.stderr
    result = render_frames(tmp_path, "g_", 2, env)
    assert result.returncode == 1 and "rerun keyframe" in result.stderr
    os.makedirs(tmp_path / ".kf-render", exist_ok=True)
    with open(tmp_path / ".kf-render" / "f_lock", "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX)
        result = render_frames(tmp_path, "f_", 2, env)
    assert result.returncode == 1
    assert "render-frames: error: another render of f_NNNN.pov is running in %s" % tmp_path in result.stderr


# The interrupt path.

def wait_for(condition, what):
    deadline = time.monotonic() + DEADLINE
    while not condition():
        if time.monotonic() > deadline:
            pytest.fail("waited %d s for %s" % (DEADLINE, what))
        time.sleep(0.02)


def working_in(directory):
    """(pid, command line) of each process working in DIRECTORY (render-chunk's first
    step is to cd there)."""
    for pid in os.listdir("/proc"):
        try:
            if pid.isdigit() and os.readlink("/proc/%s/cwd" % pid) == str(directory):
                with open("/proc/%s/cmdline" % pid, "rb") as stream:
                    yield int(pid), stream.read().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            pass


def processes_in(directory):
    """Chunks and POV-Rays working in DIRECTORY."""
    return [command for _, command in working_in(directory)
            if "render-chunk" in command or "povray" in command or "convert" in command]


def lock_is_free(directory, prefix="f_"):
    """Whether the folder's lock can be taken at once (then let go again)."""
    with open(os.path.join(directory, ".kf-render", prefix + "lock"), "a") as stream:
        try:
            fcntl.flock(stream, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            return False
    return True


@pytest.mark.parametrize("signal_number", [signal.SIGINT, signal.SIGTERM, signal.SIGHUP],
                         ids=["SIGINT", "SIGTERM", "SIGHUP"])
def test_an_interrupt_keeps_finished_frames_and_leaves_nothing_else(tmp_path, env, signal_number):
    write_frames(tmp_path, frames=31)
    touch_pngs(tmp_path, frames=31)
    for i in range(1, 31, 2):
        os.remove(tmp_path / ("f_%04d.png" % i))  # 15 chunks of one frame
    age_all(tmp_path, 1000, 2000)
    env["KF_FAKE_SECONDS"] = "0.3"
    # Each stand-in leaves behind a process that holds the lock and ignores SIGTERM.
    env["KF_FAKE_LINGER"] = "60"
    before = len([n for n in os.listdir(tmp_path) if n.endswith(".png")])
    process = subprocess.Popen([os.path.join(TOOLS, "render-frames"), str(tmp_path), "f_", "32", "24", "2"],
                               env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_for(lambda: len([n for n in os.listdir(tmp_path) if n.endswith(".png")]) > before
             or process.poll() is not None, "the first frame")
    assert process.poll() is None, "the render ended before the signal"
    process.send_signal(signal_number)
    out, err = process.communicate(timeout=DEADLINE)
    assert process.returncode == 130, err
    assert "render-frames: interrupted; the frames rendered so far are kept" in err
    # Everything the driver started has ended with it, the stand-in's sleep too (it holds
    # the lock): the folder is free the moment the driver has returned.
    assert lock_is_free(tmp_path)
    assert processes_in(tmp_path) == []
    assert leftovers(tmp_path) == []
    kept = [n for n in os.listdir(tmp_path) if n.endswith(".png")]
    for name in kept:
        with open(tmp_path / name, "rb") as stream:
            data = stream.read()
        assert data == b"" or data.endswith(b"IEND\xaeB`\x82"), name + " is partial"
    assert 31 - len(kept) < 15
    os.remove(env["KF_FAKE_LOG"])
    env.pop("KF_FAKE_SECONDS")
    env.pop("KF_FAKE_LINGER")
    result = render_frames(tmp_path, "f_", 2, env)
    assert "rendering %d of 31 frames" % (31 - len(kept)) in result.stdout


def test_an_interrupt_stops_a_running_chunk_mid_way(tmp_path, env):
    write_frames(tmp_path, frames=31)
    env["KF_FAKE_SECONDS"] = "0.3"  # one chunk of 31 frames: 9 s, stopped after its first
    process = subprocess.Popen([os.path.join(TOOLS, "render-frames"), str(tmp_path), "f_", "32", "24", "1"],
                               env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_for(lambda: os.path.exists(tmp_path / "f_0000.png") or process.poll() is not None, "the first frame")
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=DEADLINE)
    assert process.returncode == 130, err
    kept = [n for n in os.listdir(tmp_path) if n.endswith(".png")]
    assert 0 < len(kept) < 31, "the chunk was not stopped: %d frames" % len(kept)
    assert processes_in(tmp_path) == [] and leftovers(tmp_path) == []


# The lock across a stop.

PR_SET_CHILD_SUBREAPER = 36


def chunk_groups(directory):
    """The process groups of the chunks working in DIRECTORY."""
    groups = set()
    for pid, command in working_in(directory):
        if "render-chunk" in command:
            try:
                groups.add(os.getpgid(pid))
            except ProcessLookupError:
                pass
    return groups


def test_a_chunk_outliving_a_driver_killed_outright_keeps_the_folder(tmp_path, env):
    """SIGKILL leaves the driver no time to stop its chunks: the one running goes on
    with the lock it was given, and a second render is refused while it lives."""
    import ctypes
    # Orphans come to this process, which can then wait for them.
    assert ctypes.CDLL(None, use_errno=True).prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0) == 0
    write_frames(tmp_path, frames=31)
    env["KF_FAKE_SECONDS"] = "0.3"  # one chunk of 31 frames: 9 s
    process = subprocess.Popen([os.path.join(TOOLS, "render-frames"), str(tmp_path), "f_", "32", "24", "1"],
                               env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        wait_for(lambda: os.path.exists(tmp_path / "f_0000.png") or process.poll() is not None, "the first frame")
        assert process.poll() is None, "the render ended before the signal"
        process.kill()
        process.wait()
        groups = chunk_groups(tmp_path)
        assert len(groups) == 1, "no chunk lives on: %s" % processes_in(tmp_path)
        second = render_frames(tmp_path, "f_", 1, env)
        assert second.returncode == 1
        assert "render-frames: error: another render of f_NNNN.pov is running in %s" % tmp_path in second.stderr
        assert "waiting" not in second.stderr
    finally:
        for group in chunk_groups(tmp_path):
            os.killpg(group, signal.SIGKILL)
            while True:
                try:
                    os.waitpid(-group, 0)
                except ChildProcessError:
                    break
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_CHILD_SUBREAPER, 0, 0, 0, 0)
    env.pop("KF_FAKE_SECONDS")
    third = render_frames(tmp_path, "f_", 1, env)
    assert third.returncode == 0, third.stderr


def hold_lock(directory, text, prefix="f_"):
    """The folder's lock, taken here, its file saying TEXT; closed to let it go."""
    os.makedirs(os.path.join(directory, ".kf-render"), exist_ok=True)
    stream = open(os.path.join(directory, ".kf-render", prefix + "lock"), "w")
    fcntl.flock(stream, fcntl.LOCK_EX)
    stream.write(text)
    stream.flush()
    return stream


def test_a_render_that_is_stopping_is_waited_for(tmp_path, env):
    write_frames(tmp_path, frames=3)
    held = hold_lock(tmp_path, "stopping %d\n" % os.getpid())
    process = subprocess.Popen([os.path.join(TOOLS, "render-frames"), str(tmp_path), "f_", "32", "24", "1"],
                               env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        said = process.stderr.readline()
        assert said == ("render-frames: the render of f_NNNN.pov in %s is stopping (process %d);"
                        " waiting for it to end\n" % (tmp_path, os.getpid())), said
        assert process.poll() is None
    finally:
        held.close()
    out, err = process.communicate(timeout=DEADLINE)
    assert process.returncode == 0, err
    assert "rendering 3 of 3 frames" in out
    with open(tmp_path / ".kf-render" / "f_lock") as stream:
        assert stream.read() == "rendering %d\n" % process.pid


def test_a_render_that_renders_or_whose_driver_has_gone_is_refused_at_once(tmp_path, env):
    write_frames(tmp_path, frames=3)
    gone = subprocess.Popen(["true"])
    gone.wait()
    for text in ("rendering %d\n" % os.getpid(), "stopping %d\n" % gone.pid, ""):
        held = hold_lock(tmp_path, text)
        try:
            result = render_frames(tmp_path, "f_", 1, env)
        finally:
            held.close()
        assert result.returncode == 1, text
        assert result.stderr == ("render-frames: error: another render of f_NNNN.pov is running in %s\n"
                                 % tmp_path), text
