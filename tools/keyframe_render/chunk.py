"""render-chunk: one chunk, the frames FIRST..LAST of DIR/PREFIX, with one POV-Ray process.

What runs on this machine for each chunk of render-frames (local.py) and in each task
of a Slurm array (slurm.py). The frames' names come from the manifest beside them
(manifest.py), POV-Ray's command line and its images' names from povray.py, and a
blurred frame's mean from average.py. Each frame is written under POV-Ray's name in
the chunk's working folder and renamed into place as soon as it is whole (a PNG ends
with its IEND chunk, a sub-frame's PPM has all its bytes): a failed, killed or
cancelled chunk keeps every frame it finished and leaves no partial PNG under a final
name. With sub-frames, as soon as a frame's N are whole they are averaged into its
PNG, which is renamed into place, and deleted: only whole frames ever reach DIR.

Prints "rendered NAME" (its PNG) for each frame as it is moved into place, and keeps
the count in STATE/done-FIRST. STATE is a folder every chunk of the run shares: a
chunk that fails makes STATE/failed, and the others then stop. A failure is reported
with the frame's (or sub-frame's) name and POV-Ray's or ImageMagick's message.

KF_QUALITY: POV-Ray's antialiasing and quality options for every frame (quality.WORDS);
unset, empty or blank, make render's own (quality.py). KF_SUBFRAME_QUALITY: the same
for each sub-frame of a blurred frame. KF_AVERAGE_GROUP (for the tests): at most this
many images in one ImageMagick average (average.py).
"""
import argparse
import os
import select
import shutil
import signal
import socket
import subprocess
import sys

from . import average as average_module
from . import common
from . import manifest as manifest_module
from . import povray
from . import quality as quality_module

TOOL = "render-chunk"
RUN = "render-frames"  # the name a run's errors go under, locally and on Slurm
LOOK = 0.25  # s between looks at POV-Ray's images: four a second costs nothing beside it
# POV-Ray 3.7 gives its render thread a few seconds to start; on a loaded machine it
# sometimes does not, and fails with this. That is retried from the first frame (or
# sub-frame) not yet finished.
THREAD_TIMEOUT = "Timed out waiting for worker thread startup"
ATTEMPTS = 3
PNG_END = bytes.fromhex("49454e44ae426082")  # IEND and its CRC


def command(entry, directory, prefix, width, height, state, first=None, last=None, threads=1, tasks=None):
    """The command line of the chunk FIRST..LAST with THREADS render threads, or with
    TASKS (a file of "FIRST LAST" lines) that of a Slurm task: its chunk on line
    SLURM_ARRAY_TASK_ID + 1, with SLURM_CPUS_PER_TASK threads. ENTRY is render-chunk."""
    words = [entry, "--dir=" + directory, "--prefix=" + prefix, "--width=%s" % width, "--height=%s" % height,
             "--state=" + state]
    if tasks is not None:
        return words + ["--tasks=" + tasks]
    return words + ["--first=%d" % first, "--last=%d" % last, "--threads=%d" % threads]


def arguments(argv):
    parser = argparse.ArgumentParser(prog=TOOL)
    for name in ("dir", "prefix", "state"):
        parser.add_argument("--" + name, required=True)
    for name in ("width", "height"):
        parser.add_argument("--" + name, required=True, type=int)
    parser.add_argument("--first", type=int)
    parser.add_argument("--last", type=int)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--tasks")
    args = parser.parse_args(argv)
    if args.tasks is not None:
        with open(args.tasks) as stream:
            line = stream.readlines()[int(os.environ["SLURM_ARRAY_TASK_ID"])]
        args.first, args.last = (int(word) for word in line.split())
        args.threads = int(os.environ.get("SLURM_CPUS_PER_TASK") or 1)
    elif args.first is None or args.last is None:
        parser.error("--first and --last, or --tasks")
    return args


def say_failure(state, lines):
    """LINES on standard error if this is the run's first failure (mkdir is atomic:
    only the first chunk speaks), after a new line if the progress is on a terminal."""
    try:
        os.mkdir(os.path.join(state, "failed"))
    except OSError:
        return False
    if lines:
        if sys.stderr.isatty():
            lines = [""] + lines
        sys.stderr.write("".join(line + "\n" for line in lines))
        sys.stderr.flush()
    return True


def indented(lines):
    return ["  " + line for line in lines]


def error_lines(log, limit=12):
    """The lines of LOG that say "error" (or "Error"), each with the 3 after it."""
    try:
        with open(log, errors="replace") as stream:
            lines = stream.read().splitlines()
    except OSError:
        return []
    taken = []
    for i, line in enumerate(lines):
        if "Error" in line or "error" in line:
            taken += [j for j in range(i, min(i + 4, len(lines))) if not taken or j > taken[-1]]
    return [lines[j] for j in taken[:limit]]


def log_says(log, text):
    try:
        with open(log, errors="replace") as stream:
            return text in stream.read()
    except OSError:
        return False


def whole_png(path):
    try:
        with open(path, "rb") as stream:
            stream.seek(-len(PNG_END), os.SEEK_END)
            return stream.read() == PNG_END
    except OSError:
        return False


def whole_ppm(path, width, height):
    """A sub-frame's PPM is whole when it is as long as its header (P6, POV-Ray's
    comment lines, width, height, 65535) and the pixels, 6 bytes each, after it."""
    try:
        size = os.stat(path).st_size
        with open(path, "rb") as stream:
            head = stream.read(1024)
    except OSError:
        return False
    length = tokens = 0
    for line in head.split(b"\n"):
        length += len(line) + 1
        if not line.startswith(b"#"):
            tokens += len(line.split())
        if tokens >= 4:
            return size == length + width * height * 6
    return False


class Signals:
    """SIGTERM and SIGINT kept as the exit status they call for (pending), and a pipe
    that wakes the chunk's nap: a handler does nothing else, and the chunk acts on the
    signal where it looks, so that nothing is cut short between a move and its count."""

    def __init__(self):
        self.pending = None
        self.wake_read, self.wake_write = os.pipe2(os.O_NONBLOCK | os.O_CLOEXEC)
        for number in (signal.SIGTERM, signal.SIGINT):
            signal.signal(number, self.on_signal)

    def on_signal(self, number, frame):
        if self.pending is None:
            self.pending = 130 if number == signal.SIGINT else 143
        try:
            os.write(self.wake_write, b"x")
        except OSError:
            pass


class Chunk:
    def __init__(self, args, m, where, quality, signals):
        self.m = m
        self.n = m.subframes
        self.where = where  # the frames' folder as given, for messages
        self.state = args.state
        self.first, self.last = args.first, args.last
        self.width, self.height, self.threads = args.width, args.height, args.threads
        self.quality = quality
        self.work = common.work_folder(m.prefix, self.first, self.last)
        self.sub = os.path.join(self.work, "sub")  # the sub-frames of the frame being rendered
        self.base = os.path.join(self.work, "f")
        self.final = povray.last_number(m.final, self.n)
        self.group = average_module.group_size(self.width, self.height, os.environ.get("KF_AVERAGE_GROUP"))
        self.finished = 0  # frames moved into place
        self.taken = 0  # POV-Ray's images taken from it: frames, or with sub-frames, sub-frames
        self.signals = signals
        self.stopping = False
        self.process = None

    @property
    def pending(self):
        return self.signals.pending

    @pending.setter
    def pending(self, status):
        self.signals.pending = status

    def nap(self):
        select.select([self.signals.wake_read], [], [], LOOK)

    def ignore_signals(self):
        for number in (signal.SIGTERM, signal.SIGINT):
            signal.signal(number, signal.SIG_IGN)

    def next_number(self):
        return self.first * self.n + self.taken + 1

    def image(self, number):
        return povray.image(self.base, number, self.final, povray.extension(self.n))

    def whole(self, path):
        return whole_ppm(path, self.width, self.height) if self.n > 1 else whole_png(path)

    def move(self, source, target):
        try:
            os.replace(source, target)
            return True
        except OSError as e:
            print("%s: error: cannot move %s to %s: %s" % (TOOL, source, target, e.strerror), file=sys.stderr,
                  flush=True)
            return False

    def done_frame(self, name):
        """A frame is done: its PNG is in place. Says so on a line, and keeps the count.
        The run may have gone (an interrupted render-frames): the frame is kept anyway."""
        self.finished += 1
        try:
            with open(os.path.join(self.state, "done-%d" % self.first), "w") as stream:
                stream.write("%d\n" % self.finished)
        except OSError:
            pass
        # One unbuffered write, as the shell's echo was: a closed pipe (a driver killed
        # outright) loses the line and nothing else, now or when this process exits.
        try:
            os.write(sys.stdout.fileno(), ("rendered %s\n" % name).encode("utf-8", "surrogateescape"))
        except OSError:
            pass

    def complete(self):
        """With sub-frames: once all N of a frame are taken, its mean into place and its
        sub-frames deleted. ImageMagick stopped by a signal (scancel signals every process
        of the task) is not a failure: stop() averages the frame again, the signals
        ignored. False when a move failed."""
        if not os.path.exists(os.path.join(self.sub, "%d.ppm" % (self.n - 1))):
            return True
        frame = (self.first * self.n + self.taken - 1) // self.n
        png = self.m.image(frame)
        out = os.path.join(self.work, "frame.png")
        files = [os.path.join(self.sub, "%d.ppm" % k) for k in range(self.n)]
        with open(os.path.join(self.work, "convert.log"), "w") as log:
            status = average_module.average(files, out, self.work, self.group, log)
        if status != 0:
            if self.pending is not None or (status < 0 and not self.stopping):
                self.pending = self.pending or 143
                return True
            self.average_failed(frame)
        if not self.move(out, png):
            return False
        for name in os.listdir(self.work):
            if name.startswith("mean-") and name.endswith(".miff"):
                os.remove(os.path.join(self.work, name))
        for name in os.listdir(self.sub):
            os.remove(os.path.join(self.sub, name))
        self.done_frame(png)
        return True

    def collect(self, stopped):
        """Moves the images POV-Ray has finished into place (with sub-frames: aside, and
        each frame's mean into place once its sub-frames are all there). POV-Ray walks
        the chunk in order, so while it runs an image is finished once the next one is
        begun; once it has stopped, the latest is finished if it is whole. False when a
        move failed."""
        if self.n > 1 and not self.complete():
            return False
        end = (self.last + 1) * self.n
        while self.pending is None and self.next_number() <= end:
            number = self.next_number()
            path = self.image(number)
            if not os.path.exists(path):
                break
            if number == end or not os.path.exists(self.image(number + 1)):
                if not stopped or not self.whole(path):
                    break
            if self.n == 1:
                name = self.m.image(number - 1)
                if not self.move(path, name):
                    return False
                self.taken += 1
                self.done_frame(name)
            else:
                _, subframe = povray.frame_of(number, self.n)
                if not self.move(path, os.path.join(self.sub, "%d.ppm" % subframe)):
                    return False
                self.taken += 1
                if not self.complete():
                    return False
        return True

    def end_povray(self):
        if self.process is not None:
            if self.process.poll() is None:
                self.process.terminate()
            self.process.wait()
            self.process = None

    def average_failed(self, frame):
        """ImageMagick failed on FRAME's sub-frames: the first failure of the run speaks."""
        self.ignore_signals()
        self.end_povray()
        try:
            with open(os.path.join(self.work, "convert.log"), errors="replace") as stream:
                log = stream.read().splitlines()[:12]
        except OSError:
            log = []
        say_failure(self.state, ["%s: error: ImageMagick could not average the %d sub-frames of %s:"
                                 % (RUN, self.n, os.path.join(self.where, self.m.scene(frame)))]
                    + indented(log))
        self.remove_work()
        sys.exit(1)

    def remove_work(self):
        shutil.rmtree(self.work, ignore_errors=True)

    def stop(self, status):
        """On SIGTERM or SIGINT (Slurm's scancel, Ctrl-C), or a failure: keeps what is
        finished. A second signal (Ctrl-C, then render-frames passing it on) waits."""
        self.ignore_signals()
        self.pending = None
        self.stopping = True
        self.end_povray()
        self.collect(True)
        self.remove_work()
        sys.exit(status)

    def start_povray(self):
        log = os.path.join(self.work, "povray.log")
        words = povray.command(povray.driver_name(self.m.prefix), self.base, self.final,
                               self.next_number(), (self.last + 1) * self.n, self.width, self.height,
                               self.quality, self.threads, self.n)
        with open(log, "w") as out:
            # SIGINT and SIGQUIT ignored, as a shell starts a command in the background:
            # a terminal's Ctrl-C is the chunk's to act on, and it stops POV-Ray itself.
            # close_fds=False: the folder's lock, which this process was given, is POV-Ray's
            # too (common.lock): a POV-Ray left running holds the folder.
            self.process = subprocess.Popen(words, stdin=subprocess.DEVNULL, stdout=out, stderr=out,
                                            close_fds=False, preexec_fn=_ignore_interrupts)
        return log

    def run(self):
        log = None
        status = 0
        for _ in range(ATTEMPTS):
            log = self.start_povray()
            while self.process.poll() is None:
                if not self.collect(False):
                    say_failure(self.state, [])
                    self.stop(1)  # the move said why
                if self.pending is not None:
                    self.stop(self.pending)
                if os.path.exists(os.path.join(self.state, "failed")):
                    self.stop(1)  # another chunk failed: one error is enough
                self.nap()
            returncode = self.process.wait()
            self.process = None
            status = returncode if returncode >= 0 else 128 - returncode
            if not self.collect(True):
                say_failure(self.state, [])
                self.stop(1)
            if self.pending is not None:
                self.stop(self.pending)
            if status == 0 or not log_says(log, THREAD_TIMEOUT):
                break
        if status == 0 and self.finished == self.last - self.first + 1:
            self.remove_work()
            return 0
        # Stopped from outside (Slurm's scancel signals POV-Ray too): not a frame's
        # failure. What is finished has been moved.
        if status > 128 or log_says(log, "Render cancelled by user"):
            self.remove_work()
            return 143
        # POV-Ray walks the chunk in order: the frame (or sub-frame) after those it
        # finished is the one it failed on.
        frame, subframe = povray.frame_of(self.next_number(), self.n)
        scene = self.m.scene(frame) if self.n == 1 else self.m.subframe_scene(frame, subframe)
        say_failure(self.state, ["%s: error: POV-Ray failed on %s (exit status %d):"
                                 % (RUN, os.path.join(self.where, scene), status)] + indented(error_lines(log)))
        self.remove_work()
        return 1


def _ignore_interrupts():
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGQUIT, signal.SIG_IGN)


def checked_quality(state):
    """The words for every frame and for each sub-frame, or None once the first chunk
    to find a bad one has said so."""
    try:
        return (quality_module.words("KF_QUALITY", os.environ.get("KF_QUALITY"), quality_module.QUALITY),
                quality_module.words("KF_SUBFRAME_QUALITY", os.environ.get("KF_SUBFRAME_QUALITY"),
                                     quality_module.SUBFRAME_QUALITY))
    except quality_module.QualityError as e:
        say_failure(state, ["%s: error: %s" % (RUN, e)])
        return None


def main(argv):
    signals = Signals()
    args = arguments(argv)
    where = os.path.abspath(args.dir)
    state = os.path.abspath(args.state)
    args.state = state
    try:
        os.chdir(args.dir)
    except OSError as e:
        print("%s: error: cannot enter %s: %s" % (TOOL, args.dir, e.strerror), file=sys.stderr)
        return 1
    qualities = checked_quality(state)
    if qualities is None:
        return 1
    try:
        m = manifest_module.read(".", args.prefix)
    except manifest_module.ManifestError as e:
        say_failure(state, ["%s: error: %s" % (TOOL, e)])
        return 1
    host = socket.gethostname()
    if shutil.which("povray") is None:
        print("%s: error: povray is not installed on %s" % (TOOL, host), file=sys.stderr, flush=True)
        say_failure(state, [])
        return 1
    if m.subframes > 1 and shutil.which("convert") is None:
        say_failure(state, ["%s: error: ImageMagick is not installed on %s: it averages each frame's %d sub-frames"
                            " (keyframe --motion-blur); install it with:" % (RUN, host, m.subframes),
                            "  sudo apt-get install -y imagemagick"])
        return 1
    chunk = Chunk(args, m, where, qualities[1] if m.subframes > 1 else qualities[0], signals)
    # A run that has gone (its STATE removed) or failed starts no chunk.
    if chunk.pending is not None or not os.path.isdir(state) or os.path.exists(os.path.join(state, "failed")):
        return chunk.pending or 143
    chunk.remove_work()
    os.makedirs(chunk.sub)
    for frame in range(args.first, args.last + 1):
        for scene in m.scenes(frame) if m.subframes > 1 else [m.scene(frame)]:
            if not os.path.exists(scene):
                print("%s: error: %s does not exist here (on %s): is %s on a file system this machine shares?"
                      % (TOOL, os.path.join(where, scene), host, where), file=sys.stderr, flush=True)
                say_failure(state, [])
                chunk.remove_work()
                return 1
    if chunk.pending is not None:
        chunk.remove_work()
        return chunk.pending
    return chunk.run()
