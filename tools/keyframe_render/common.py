"""What the local and the Slurm render share: the lock, the working names, and the
checks before anything starts."""
import fcntl
import glob
import os
import re
import shutil
import signal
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


# What the lock file says of the render that holds it: "rendering PID" while its
# chunks run, "stopping PID" once it has been told to stop (or a chunk failed) and is
# waiting for every process it started to end. Read by a render that finds the lock
# taken: one that is stopping is waited for, one that renders is not.
RENDERING = "rendering"
STOPPING = "stopping"
# The most a render waits for one that is stopping: its chunks tidy up within a second
# or two (a blurred frame's last average may take longer on a slow shared disk).
STOPPING_WAIT = 60  # s


def lock_path(directory, prefix):
    return os.path.join(directory, WORK, safe(prefix) + "lock")


def say_state(fd, word):
    """The lock file's text, overwritten in place (a reader never sees it empty)."""
    text = ("%s %d\n" % (word, os.getpid())).encode()
    os.pwrite(fd, text, 0)
    os.ftruncate(fd, len(text))


def holder(directory, prefix):
    """(state word, pid) the lock file names, or ("", 0)."""
    try:
        with open(lock_path(directory, prefix), encoding="utf-8", errors="replace") as stream:
            word, pid = stream.read(64).split()[:2]
        return word, int(pid)
    except (OSError, ValueError):
        return "", 0


def alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass
    return True


class _TimedOut(Exception):
    pass


def _time_out(number, frame):
    raise _TimedOut()


def wait_with_timeout(call, seconds):
    """CALL(), a call that blocks (flock, waitpid), cut short after SECONDS (None: never):
    its result, or None then. An interval timer interrupts it: no polling."""
    if seconds is None:
        return call()
    previous = signal.signal(signal.SIGALRM, _time_out)
    signal.setitimer(signal.ITIMER_REAL, max(seconds, 1e-3))
    try:
        return call()
    except _TimedOut:
        return None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def lock(tool, directory, prefix):
    """The folder's lock for PREFIX, held until the process ends; None when another
    render holds it (said so). One render at a time in a folder: a second would take
    the first one's frames and working files from under it. A render that is stopping
    (its driver interrupted, still waiting for its processes) is waited for, saying so;
    one still rendering, or whose driver has gone while a chunk of it lives on (killed
    outright), is refused at once."""
    os.makedirs(os.path.join(directory, WORK), exist_ok=True)
    # Not truncated on opening: the holder's state is in it.
    fd = os.open(lock_path(directory, prefix), os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o666)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        word, pid = holder(directory, prefix)
        ending = word == STOPPING and alive(pid)
        if ending:
            print("%s: the render of %sNNNN.pov in %s is stopping (process %d); waiting for it to end"
                  % (tool, prefix, directory, pid), file=sys.stderr, flush=True)
        if not (ending and wait_with_timeout(lambda: fcntl.flock(fd, fcntl.LOCK_EX) or True, STOPPING_WAIT)):
            os.close(fd)
            if ending:
                error(tool, "the render of %sNNNN.pov in %s is still stopping after %d s (process %d)"
                      % (prefix, directory, STOPPING_WAIT, pid))
            else:
                error(tool, "another render of %sNNNN.pov is running in %s" % (prefix, directory))
            return None
    say_state(fd, RENDERING)
    held.append(fd)
    return fd


def stopping():
    """Says in the lock file that this render is stopping (see lock)."""
    for fd in held:
        say_state(fd, STOPPING)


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
