"""render-slurm DIR PREFIX WIDTH HEIGHT CHUNKS [SBATCH_OPTIONS...]: make render SCHEDULER=slurm.

Renders the frames that need it (plan.py) as a Slurm job array, one task a chunk (at
most CHUNKS), each task one POV-Ray process over its chunk (tools/render-chunk, which
runs chunk.py) with the threads Slurm gave it. SBATCH_OPTIONS (make's SLURM_ARGS) go to sbatch; KF_QUALITY and
KF_SUBFRAME_QUALITY, when set, are written into the task script (sbatch's --export may drop them).

DIR must be on a file system the nodes share: the tasks read the frames from it and
write the PNGs into it, and each task first says it has seen it. sbatch --wait keeps
this process until the job ends, with the progress meanwhile; a failed task names its
frame and POV-Ray's message; finished frames are kept, also when the job is cancelled
or a task killed (SIGTERM before SIGKILL: the chunk moves what is finished into
place). Ctrl-C here cancels the job. What runs on a node is the task script,
render-chunk and a copy of this package, all beside the frames.
"""
import os
import shlex
import shutil
import signal
import subprocess
import sys
import time

from . import chunk
from . import common
from . import povray

TOOL = "render-slurm"
# These are ours to set: the array is the chunks, the output is where the task logs
# are read from, and --wait/--parsable are how the job is followed.
OURS_EXACT = {"-a", "--array", "-o", "--output", "-e", "--error", "-W", "--wait", "--parsable"}
OURS_PREFIXES = ("-a", "--array=", "-o", "--output=", "-e", "--error=")

TASK = """\
if [ ! -d "$job/state" ]; then
  echo "render-slurm: error: task $SLURM_ARRAY_TASK_ID on $(hostname) cannot see $job: is it on a file system the nodes share?" >&2
  exit 1
fi
touch "$job/state/seen-$SLURM_ARRAY_TASK_ID"
"""


def main(argv):
    if len(argv) < 5:
        print("usage: render-slurm DIR PREFIX WIDTH HEIGHT CHUNKS [SBATCH_OPTIONS...]", file=sys.stderr)
        return 2
    directory = os.path.abspath(argv[0])
    prefix, width, height, chunks = argv[1], argv[2], argv[3], int(argv[4])
    options = argv[5:]
    for option in options:
        if option in OURS_EXACT or option.startswith(OURS_PREFIXES):
            common.error(TOOL, "SLURM_ARGS may not set %s: render-slurm sets it itself" % option)
            return 2
    if shutil.which("sbatch") is None:
        common.error(TOOL, "sbatch not found: SCHEDULER=slurm needs a machine that submits to a Slurm cluster")
        return 1
    plan = common.start(TOOL, directory, prefix, chunks)
    if plan is None:
        return 1
    m = plan.manifest
    todo = len(plan.todo)
    if not todo:
        print("render-slurm: all %d frames in %s are up to date" % (plan.total, directory), flush=True)
        return 0

    # Everything the tasks need lives beside the frames, on the shared file system.
    tools = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    job = os.path.join(directory, common.WORK, common.safe(prefix) + "slurm")
    shutil.rmtree(job, ignore_errors=True)
    state = os.path.join(job, "state")
    os.makedirs(state)
    with open(os.path.join(job, "chunks"), "w") as stream:
        stream.writelines("%d %d\n" % run for run in plan.chunks)
    tasks = len(plan.chunks)
    # render-chunk runs beside its own copy of the package: the node needs python3,
    # POV-Ray (and ImageMagick for sub-frames), nothing of this checkout.
    shutil.copy(os.path.join(tools, "render-chunk"), os.path.join(job, "render-chunk"))
    shutil.copytree(os.path.dirname(os.path.realpath(__file__)), os.path.join(job, "keyframe_render"),
                    ignore=shutil.ignore_patterns("__pycache__"))
    povray.write_driver(directory, prefix, m)
    task_command = chunk.command(os.path.join(job, "render-chunk"), directory, prefix, width, height, state,
                                 tasks=os.path.join(job, "chunks"))
    script = os.path.join(job, "task")
    with open(script, "w", encoding="utf-8", errors="surrogateescape") as stream:
        stream.write("#!/usr/bin/env bash\n# One task of the array: the chunk on line SLURM_ARRAY_TASK_ID + 1 of chunks.\n")
        stream.write("job=%s\n" % shlex.quote(job))
        # The settings given here, else render-chunk's own defaults on the node.
        for name in ("KF_QUALITY", "KF_SUBFRAME_QUALITY"):
            if os.environ.get(name):
                stream.write("export %s=%s\n" % (name, shlex.quote(os.environ[name])))
        stream.write(TASK)
        stream.write("exec " + shlex.join(task_command) + "\n")
    os.chmod(script, 0o755)

    print("render-slurm: rendering %d of %d frames in %s (%sx%s%s) as a Slurm job array of %d tasks"
          % (todo, plan.total, directory, width, height, common.blur_words(m), tasks), flush=True)
    with open(os.path.join(job, "sbatch.out"), "w") as out, open(os.path.join(job, "sbatch.err"), "w") as err:
        sbatch = subprocess.Popen(["sbatch", "--parsable", "--wait", "--array=0-%d" % (tasks - 1),
                                   "--job-name=keyframe-" + prefix, "--cpus-per-task=1",
                                   "--output=" + os.path.join(state, "task-%a.log")] + options + [script],
                                  stdout=out, stderr=err)

    def job_id():
        try:
            with open(os.path.join(job, "sbatch.out")) as stream:
                return stream.readline().strip().split(";")[0]
        except OSError:
            return ""

    def cancel(number, frame):
        identity = job_id()
        if identity and subprocess.run(["scancel", identity], stderr=subprocess.DEVNULL).returncode == 0:
            print("render-slurm: cancelled job %s; the frames finished so far are kept" % identity,
                  file=sys.stderr, flush=True)
        sbatch.terminate()
        sys.exit(130)
    signal.signal(signal.SIGINT, cancel)
    signal.signal(signal.SIGTERM, cancel)

    def rendered():
        total = 0
        for name in os.listdir(state):
            if name.startswith("done-"):
                try:
                    with open(os.path.join(state, name)) as stream:
                        total += int(stream.read().split()[0])
                except (OSError, ValueError, IndexError):
                    pass
        return total

    terminal = sys.stdout.isatty()
    shown = -1
    while sbatch.poll() is None:
        n = rendered()
        if n != shown:
            if terminal:
                sys.stdout.write("\rjob %s: rendered %d/%d frames" % (job_id() or "?", n, todo))
            else:
                sys.stdout.write("job %s: rendered %d/%d frames\n" % (job_id() or "?", n, todo))
            sys.stdout.flush()
            shown = n
        time.sleep(1)
    status = sbatch.wait()
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    if terminal:
        print(flush=True)
    n = rendered()
    if status == 0 and n == todo:
        print("render-slurm: all %d frames in %s are rendered (job %s, %d tasks)"
              % (plan.total, directory, job_id(), tasks), flush=True)
        shutil.rmtree(job, ignore_errors=True)
        return 0
    return report(job, state, tasks, n, todo)


def indented(path):
    try:
        with open(path, errors="replace") as stream:
            return "".join("  " + line for line in stream)
    except OSError:
        return ""


def report(job, state, tasks, n, todo):
    """What went wrong: a job never submitted; else task by task, unseen folders, then
    POV-Ray's messages."""
    if os.path.getsize(os.path.join(job, "sbatch.out")) == 0:
        common.error(TOOL, "sbatch did not submit the job:")
        sys.stderr.write(indented(os.path.join(job, "sbatch.err")))
        return 1
    sys.stderr.write(indented(os.path.join(job, "sbatch.err")))
    # A task that did not see the folder, where no task did: the folder is not shared.
    # Where others did, it did not run (the job was cancelled first, or its node failed).
    seen = [os.path.exists(os.path.join(state, "seen-%d" % t)) for t in range(tasks)]
    for t in range(tasks):
        log = os.path.join(state, "task-%d.log" % t)
        if not seen[t]:
            if any(seen):
                print("render-slurm: task %d did not run (the job was cancelled, or its node failed)" % t,
                      file=sys.stderr)
            else:
                common.error(TOOL, "task %d never saw %s: the output folder must be on a file system"
                             " the nodes share" % (t, job))
            sys.stderr.write(indented(log))
        else:
            try:
                with open(log, errors="replace") as stream:
                    lines = stream.readlines()
            except OSError:
                lines = []
            if any("error" in line for line in lines):
                for line in lines:
                    if not line.startswith("rendered "):
                        sys.stderr.write(line.replace("render-frames: ", "render-slurm: ", 1)
                                         if line.startswith("render-frames: ") else line)
    print("render-slurm: %d of %d frames rendered; the rest were not (a rerun renders only those; logs in %s)"
          % (n, todo, state), file=sys.stderr, flush=True)
    return 1
