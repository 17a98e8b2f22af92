"""render-frames DIR PREFIX WIDTH HEIGHT JOBS: make render on this machine.

Renders every frame of DIR/PREFIX that needs it (plan.py) with JOBS POV-Ray
processes at a time, one render thread each, each walking a contiguous chunk with
POV-Ray's own animation loop (tools/render-chunk, chunk.py): a process a chunk pays POV-Ray's
start-up once a chunk, and several keep the cores busy while POV-Ray waits on small
frames (docs/rendering.md has the figures). A failed or interrupted frame leaves no
partial PNG; finished frames are kept; on the first failure the run stops, naming the
frame and quoting POV-Ray. KF_QUALITY goes to the chunks (chunk.py, quality.py).

The chunks are this process's own children, each in a process group of its own: an
interrupt (SIGINT, SIGTERM, SIGHUP) stops starting new ones, tells each running one
(SIGTERM: it moves what it finished into place and tidies up) and waits for it, and
then for everything it started (POV-Ray, ImageMagick), which this process adopts when
their parent ends: the folder's lock, which they all hold, is free when it returns.
"""
import os
import selectors
import shutil
import signal
import subprocess
import sys
import tempfile
import time

from . import chunk
from . import common
from . import povray

TOOL = "render-frames"
# How long what is left of a chunk's process group, once the chunk has ended, has to
# end after SIGTERM before it is killed.
STRAY_GRACE = 1  # s
PR_SET_CHILD_SUBREAPER = 36


def adopt_orphans():
    """Makes this process the parent of every process its chunks leave behind, so that
    it can wait for them (Linux's child subreaper). False where that is not to be had."""
    try:
        import ctypes
        return ctypes.CDLL(None, use_errno=True).prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def reap(group, seconds):
    """Waits for every process of process GROUP, at most SECONDS (None: as long as it
    takes). True once none is left. Each of them is this process's child, or the child
    of one in the group: orphans are adopted (adopt_orphans), so waiting for the group's
    children one by one reaches them all."""
    deadline = None if seconds is None else time.monotonic() + seconds
    while True:
        left = None if deadline is None else deadline - time.monotonic()
        if left is not None and left <= 0:
            return False
        try:
            if common.wait_with_timeout(lambda: os.waitpid(-group, 0), left) is None:
                return False
        except ChildProcessError:
            try:
                os.killpg(group, 0)
            except ProcessLookupError:
                return True
            # Members that are not ours (no subreaper here): looked for again shortly.
            time.sleep(0.02)


def end_group(group):
    """What is left of a chunk's process group once the chunk has ended (a stand-in's
    sleep, a POV-Ray the chunk could not stop) told to stop, waited for, and killed if
    it does not end within STRAY_GRACE."""
    try:
        os.killpg(group, signal.SIGTERM)
    except ProcessLookupError:
        return
    if not reap(group, STRAY_GRACE):
        try:
            os.killpg(group, signal.SIGKILL)
        except ProcessLookupError:
            return
        reap(group, None)


class Chunks:
    """The chunks of one run, at most JOBS at a time, their output lines counted."""

    def __init__(self, commands, jobs, state):
        self.waiting = list(commands)
        self.jobs = jobs
        self.state = state
        self.running = {}  # Popen -> the bytes of a line not yet ended
        self.selector = selectors.DefaultSelector()
        self.stopping = False

    def failed(self):
        return os.path.exists(os.path.join(self.state, "failed"))

    def start_more(self):
        while self.waiting and len(self.running) < self.jobs and not self.stopping and not self.failed():
            # A group of its own: a terminal's Ctrl-C reaches this process alone, which tells
            # the chunk, and what the chunk leaves behind is found by its group.
            process = subprocess.Popen(self.waiting.pop(0), stdout=subprocess.PIPE, pass_fds=common.held,
                                       process_group=0)
            self.running[process] = b""
            self.selector.register(process.stdout, selectors.EVENT_READ, process)

    def lines(self, timeout):
        """The chunks' finished lines within TIMEOUT seconds; reaps those that end."""
        out = []
        for key, _ in self.selector.select(timeout):
            process = key.data
            data = os.read(key.fileobj.fileno(), 65536)
            if data:
                pieces = (self.running[process] + data).split(b"\n")
                self.running[process] = pieces.pop()
                out += [p.decode("utf-8", "surrogateescape") for p in pieces]
            else:
                self.selector.unregister(key.fileobj)
                key.fileobj.close()
                process.wait()
                end_group(process.pid)
                del self.running[process]
        return out

    def busy(self):
        return bool(self.running) or (bool(self.waiting) and not self.stopping and not self.failed())

    def stop(self):
        """No chunk starts any more; each running one is told, and waited for."""
        self.stopping = True
        for process in self.running:
            try:
                process.send_signal(signal.SIGTERM)
            except ProcessLookupError:
                pass


def main(argv):
    if len(argv) != 5:
        print("usage: render-frames DIR PREFIX WIDTH HEIGHT JOBS", file=sys.stderr)
        return 2
    directory, prefix, width, height, jobs = argv
    jobs = int(jobs)
    tools = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    if shutil.which("povray") is None:
        common.error(TOOL, "povray is not installed; install it with:")
        print("  sudo apt-get install -y povray povray-includes", file=sys.stderr)
        return 1
    plan = common.start(TOOL, directory, prefix, jobs)
    if plan is None:
        return 1
    m = plan.manifest
    if not plan.todo:
        print("render-frames: all %d frames in %s are up to date" % (plan.total, directory), flush=True)
        return 0
    if m.subframes > 1 and shutil.which("convert") is None:
        common.error(TOOL, "ImageMagick is not installed: it averages each frame's %d sub-frames"
                     " (keyframe --motion-blur); install it with:" % m.subframes)
        print("  sudo apt-get install -y imagemagick", file=sys.stderr)
        return 1

    interrupted = []
    for number in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(number, lambda number, frame: interrupted.append(number))
    adopt_orphans()
    state = tempfile.mkdtemp()
    try:
        povray.write_driver(directory, prefix, m)
        commands = [chunk.command(os.path.join(tools, "render-chunk"), directory, prefix, width, height, state,
                                  first, last) for first, last in plan.chunks]
        print("render-frames: rendering %d of %d frames in %s (%sx%s%s, %d chunks, %d processes)"
              % (len(plan.todo), plan.total, directory, width, height, common.blur_words(m),
                 len(plan.chunks), jobs), flush=True)
        return run(Chunks(commands, jobs, state), len(plan.todo), plan.total, directory, interrupted)
    finally:
        shutil.rmtree(state, ignore_errors=True)


def run(chunks, todo, total, directory, interrupted):
    terminal = sys.stdout.isatty()
    count = 0
    said_stopping = False
    while True:
        if interrupted and not chunks.stopping:
            common.stopping()
            chunks.stop()
        elif not said_stopping and chunks.failed():
            # The chunks stop themselves on a failure (render-chunk), the failing one first
            # saying why: none is signalled, so that nothing cuts its message short.
            common.stopping()
            said_stopping = True
        chunks.start_more()
        if not chunks.busy():
            break
        for line in chunks.lines(0.1):
            word, _, frame = line.partition(" ")
            if word != "rendered":
                continue
            count += 1
            if terminal:
                sys.stdout.write("\rrendered %d/%d frames" % (count, todo))
            else:
                sys.stdout.write("rendered %d/%d %s\n" % (count, todo, frame))
            sys.stdout.flush()
    if terminal:
        print(flush=True)
    if interrupted:
        print("render-frames: interrupted; the frames rendered so far are kept", file=sys.stderr, flush=True)
        return 130
    if count != todo or chunks.failed():
        print("render-frames: stopped; the frames rendered so far are kept, the rest were not rendered",
              file=sys.stderr, flush=True)
        return 1
    print("render-frames: all %d frames in %s are rendered" % (total, directory), flush=True)
    return 0
