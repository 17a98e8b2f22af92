#!/usr/bin/python3
"""readme_check.py CHECK ARGS...: what README.md says about the repository is still true.

  layout README ROOT          README's Layout names every folder of src/ and tests/,
                              every file and folder of docs/ and tools/, and nothing
                              that is not there
  links ROOT [--as PATH FILE] every relative link in ROOT's README.md and docs/*.md
                              leads to a file, and its #anchor to a heading of that
                              file; with --as, FILE's links instead, read as if FILE
                              were ROOT/PATH
  names FILE ROOT KEYFRAME    every `make TARGET` in FILE (the README, a doc) is a
                              target of ROOT/Makefile, every VARIABLE given to make
                              is one the Makefile uses, every keyframe --option is
                              in `KEYFRAME --help`
  tests README BUILD          the labels README lists are the suite's labels, every
                              test it names exists, and its test count is near the
                              suite's (ctest -N over BUILD, which runs nothing)

Each problem is printed on a line of its own; the exit status is 1 if there is one.
The README is an argument so that a test can give it a broken copy.
"""
# Debian's python3, standard library only (see tools/frame-manifest).
import os
import re
import shlex
import subprocess
import sys
import tempfile

# The share by which the suite may grow or shrink before the README's count of its
# tests, and with it the time measured for them, is stale and needs measuring again.
TEST_COUNT_TOLERANCE = 0.10


def section(text, title):
    """The lines of the `## title` section of a Markdown text."""
    lines = text.splitlines()
    start = next((i for i, line in enumerate(lines) if line.strip() == "## " + title), None)
    if start is None:
        return []
    end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
    return lines[start + 1:end]


def prose_and_code(text):
    """Splits Markdown into its prose lines and its code: fenced or indented blocks,
    each line a piece, and the inline code spans of the prose (a span may go on over
    a line's end)."""
    prose, code = [], []
    fenced = False
    for line in text.splitlines():
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if fenced or line.startswith("    ") or line.startswith("\t"):
            code.append(line.strip())
            continue
        # A table cell's `a\|b` is one span: the backslash only escapes the table's bar.
        prose.append(line.replace("\\|", "|"))
    # Spans within a paragraph; a table row is a paragraph of its own.
    paragraph = []
    for line in prose + [""]:
        if line.strip() and not line.startswith("|"):
            paragraph.append(line)
            continue
        for chunk in ("\n".join(paragraph), line):
            code.extend(" ".join(span.split()) for span in re.findall(r"`([^`]+)`", chunk))
        paragraph = []
    return [re.sub(r"`[^`]+`", "", line) for line in prose], code


# --- layout -----------------------------------------------------------------------

# The folders whose every entry the Layout names (a subfolder as one entry, with its
# trailing slash), and those whose folders only it names.
EVERY_ENTRY = ("docs", "tools")
EVERY_FOLDER = ("src", "tests")


def tracked_files(root):
    """The files git tracks under root, which are there. git's list rather than the
    folders themselves: build folders, out/, node_modules and an editor's leftovers are
    not part of the map and need no list of exceptions here."""
    run = subprocess.run(["git", "-C", root, "ls-files", "-z"], capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"readme_check: the Layout is checked against git's files, and git ls-files failed in {root}:\n"
                 + run.stderr)
    listing = run.stdout
    return {path for path in listing.split("\0") if path and os.path.exists(os.path.join(root, path))}


def layout_entries(readme_text):
    """The paths the Layout names: one item a line, `- `path`: what it is`."""
    entries = []
    for line in section(readme_text, "Layout"):
        match = re.match(r"- (?:`([^`]+)`|\[([^\]]+)\]\([^)]*\))", line)
        if match:
            entries.append(match.group(1) or match.group(2))
    return entries


def check_layout(readme, root):
    with open(readme, encoding="utf-8") as f:
        named = layout_entries(f.read())
    files = tracked_files(root)
    folders = {os.path.dirname(path) + "/" for path in files}
    folders |= {parent for folder in folders for parent in ancestors(folder)}
    required = set()
    for path in files:
        parts = path.split("/")
        if len(parts) < 2:
            continue
        if parts[0] in EVERY_ENTRY:
            required.add(parts[0] + "/" + parts[1] + ("/" if len(parts) > 2 else ""))
        elif parts[0] in EVERY_FOLDER and len(parts) > 2:
            required.add(parts[0] + "/" + parts[1] + "/")
    problems = []
    if not named:
        problems.append(f"{readme}: no Layout section with `- `path`: ...` items")
    for path in sorted(required - set(named)):
        problems.append(f"{readme}: the Layout does not name {path}")
    for path in named:
        if path not in files and path not in folders:
            problems.append(f"{readme}: the Layout names {path}, which git does not track")
    return problems


def ancestors(folder):
    parts = folder.rstrip("/").split("/")
    return {"/".join(parts[:i]) + "/" for i in range(1, len(parts))}


# --- links ------------------------------------------------------------------------


def heading_anchors(text):
    """The anchors GitHub gives a Markdown file's headings: lower case, punctuation
    dropped but for - and _, a space a hyphen, -1, -2 .. after a repeated one."""
    anchors, seen = set(), {}
    fenced = False
    for line in text.splitlines():
        if line.lstrip().startswith("```"):
            fenced = not fenced
        match = None if fenced else re.match(r"#{1,6} (.*?)#*\s*$", line)
        if not match:
            continue
        slug = re.sub(r"[^\w\- ]", "", match.group(1).strip().lower()).replace(" ", "-")
        count = seen.get(slug, 0)
        seen[slug] = count + 1
        anchors.add(slug if count == 0 else f"{slug}-{count}")
    return anchors


def check_links(root, args):
    """args: none (the README and every doc), or --as PATH FILE."""
    if args:
        if len(args) != 3 or args[0] != "--as":
            return [__doc__]
        files = [(args[2], os.path.join(root, args[1]))]
    else:
        docs = os.path.join(root, "docs")
        names = ["README.md"] + sorted("docs/" + n for n in os.listdir(docs) if n.endswith(".md"))
        files = [(os.path.join(root, n), os.path.join(root, n)) for n in names]
    problems = []
    anchors = {}

    def anchors_of(path):
        if path not in anchors:
            with open(path, encoding="utf-8") as f:
                anchors[path] = heading_anchors(f.read())
        return anchors[path]

    for read, name in files:
        with open(read, encoding="utf-8") as f:
            prose, _ = prose_and_code(f.read())
        for line in prose:
            for target in re.findall(r"\]\(([^)\s]+)\)", line):
                if re.match(r"[a-z]+:", target):
                    continue
                path, _, anchor = target.partition("#")
                full = os.path.normpath(os.path.join(os.path.dirname(name), path)) if path else name
                shown = os.path.relpath(name, root)
                if not os.path.exists(full):
                    problems.append(f"{shown}: a link to {target}: no file {os.path.relpath(full, root)}")
                elif anchor and not full.endswith(".md"):
                    problems.append(f"{shown}: a link to {target}: an anchor in a file that is not Markdown")
                elif anchor and anchor not in anchors_of(full):
                    problems.append(f"{shown}: a link to {target}: no heading #{anchor} in {os.path.relpath(full, root)}")
    return problems


# --- names ------------------------------------------------------------------------


def words(piece):
    """A piece of code as the shell would split it, its comment dropped."""
    try:
        return shlex.split(piece, comments=True)
    except ValueError:
        return piece.split()


def named_in_readme(text):
    """The make targets, make variables and keyframe options the README names.

    A target or a variable: in `make ...` code (make TARGET... VARIABLE=VALUE...), and a
    variable also in the first column of a table headed `variable`. An option: in code
    that runs keyframe, that starts with the option (a table's first column, a mention),
    or in the KFLAGS given to make; other programs' options (sbatch, clang-format) are
    not keyframe's."""
    targets, variables, options = set(), set(), set()
    _, code = prose_and_code(text)
    in_variable_table = False
    for line in text.splitlines():
        if re.match(r"\|\s*variable\s*\|", line):
            in_variable_table = True
            continue
        if not line.startswith("|"):
            in_variable_table = False
        elif in_variable_table:
            first = line.split("|")[1]
            variables.update(v for v in re.findall(r"`([A-Z][A-Z0-9_]*)`", first))
    for piece in code:
        tokens = words(piece)
        if not tokens:
            continue
        if tokens[0] == "make":
            for token in tokens[1:]:
                name, equals, value = token.partition("=")
                if equals and re.fullmatch(r"[A-Z][A-Z0-9_]*", name):
                    variables.add(name)
                    if name == "KFLAGS":
                        options.update(options_in(words(value)))
                elif re.fullmatch(r"[a-z][a-z0-9-]*", token):
                    targets.add(token)
        elif tokens[0] in ("keyframe", "build/keyframe") or tokens[0].startswith("--"):
            options.update(options_in(tokens))
        elif tokens[0].startswith("KFLAGS="):
            options.update(options_in(words(tokens[0].partition("=")[2]) + tokens[1:]))
    return targets, variables, options


def options_in(tokens):
    return {m.group(0) for t in tokens for m in [re.match(r"--[a-z][a-z0-9-]*", t)] if m}


def make_targets(root):
    """The targets make knows, from its own database (-p): -q builds nothing."""
    # Not the flags of a make this runs under (make test): its jobserver, its -n.
    env = {k: v for k, v in os.environ.items() if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL")}
    database = subprocess.run(["make", "-C", root, "-p", "-q", "-r", "-R", ".readme-check-no-target"],
                              capture_output=True, text=True, env=env).stdout
    targets, not_a_target = set(), False
    for line in database.splitlines():
        if line.startswith("# Not a target"):
            not_a_target = True
            continue
        match = re.match(r"([A-Za-z0-9_.-]+):(?!=)", line)
        if match and not not_a_target:
            targets.add(match.group(1))
        if not line.startswith("#"):
            not_a_target = False
    return targets


def makefile_variables(root):
    """The variables the Makefile sets or reads."""
    with open(os.path.join(root, "Makefile"), encoding="utf-8") as f:
        text = f.read()
    used = set(re.findall(r"\$[({]([A-Za-z_][A-Za-z0-9_]*)[)}]", text))
    used |= set(re.findall(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*[?:+]?=", text, re.MULTILINE))
    return used


def keyframe_options(keyframe):
    help_text = subprocess.run([keyframe, "--help"], check=True, capture_output=True, text=True).stdout
    return set(re.findall(r"--[a-z][a-z0-9-]*", help_text))


def check_names(readme, root, keyframe):
    with open(readme, encoding="utf-8") as f:
        targets, variables, options = named_in_readme(f.read())
    problems = []
    if not targets and not options:
        problems.append(f"{readme}: names no make target and no keyframe option: is it the right file?")
    known = make_targets(root)
    if not known:
        problems.append(f"make -p found no targets in {root}/Makefile")
    problems += [f"{readme}: names `make {t}`, which is not a target of the Makefile" for t in sorted(targets - known)]
    used = makefile_variables(root)
    problems += [f"{readme}: names the make variable {v}, which the Makefile does not use" for v in sorted(variables - used)]
    have = keyframe_options(keyframe)
    problems += [f"{readme}: names the option {o}, which `keyframe --help` does not list" for o in sorted(options - have)]
    return problems


# --- tests ------------------------------------------------------------------------


def ctest(build, *args):
    """ctest -N over BUILD's tests, run from a folder of its own: even -N writes
    Testing/Temporary/LastTest.log, which the ctest running this test is writing."""
    with tempfile.TemporaryDirectory() as folder:
        with open(os.path.join(folder, "CTestTestfile.cmake"), "w", encoding="utf-8") as f:
            f.write(f'subdirs("{os.path.abspath(build)}")\n')
        return subprocess.run(["ctest", "-N", *args], cwd=folder, check=True, capture_output=True,
                              text=True).stdout


def check_tests(readme, build):
    with open(readme, encoding="utf-8") as f:
        text = f.read()
    lines = section(text, "Tests")
    prose = "\n".join(lines)
    problems = []
    labels_line = re.search(r"Labels select parts\s*\(([^)]*)\)", prose)
    if not labels_line:
        return [f"{readme}: the Tests section lists no labels (`Labels select parts (...)`)"]
    named_labels = set(re.findall(r"`([a-z][a-z0-9-]*)`", labels_line.group(1)))
    labels = set(re.findall(r"^  (\S+)$", ctest(build, "--print-labels"), re.MULTILINE))
    problems += [f"{readme}: lists the label {label}, which no test has" for label in sorted(named_labels - labels)]
    problems += [f"{readme}: does not list the label {label}" for label in sorted(labels - named_labels)]
    listing = ctest(build)
    tests = set(re.findall(r"Test\s+#\d+: (\S+)", listing))
    _, code = prose_and_code(prose)
    for name in code:
        # A test's name: label.name, maybe with a * for a family (render.framing-*).
        if re.fullmatch(r"[a-z]+\.[a-z0-9*-]+", name) and name.split(".")[0] in labels | named_labels:
            pattern = re.compile(re.escape(name).replace(r"\*", ".*") + "$")
            if not any(pattern.match(test) for test in tests):
                problems.append(f"{readme}: names the test {name}, which ctest does not list")
    count = re.search(r"\((\d+) tests", prose)
    if not count:
        problems.append(f"{readme}: the Tests section gives no count of tests (`(N tests`)")
    elif abs(int(count.group(1)) - len(tests)) > TEST_COUNT_TOLERANCE * len(tests):
        problems.append(f"{readme}: says {count.group(1)} tests, ctest lists {len(tests)}: "
                        "measure make test's time again and give both")
    return problems


def main(argv):
    checks = {
        "layout": (check_layout, 2),
        "links": (check_links, None),
        "names": (check_names, 3),
        "tests": (check_tests, 2),
    }
    if not argv or argv[0] not in checks:
        print(__doc__, file=sys.stderr)
        return 2
    check, arity = checks[argv[0]]
    args = argv[1:]
    if arity is not None and len(args) != arity or arity is None and not args:
        print(__doc__, file=sys.stderr)
        return 2
    problems = check(args[0], args[1:]) if arity is None else check(*args)
    for problem in problems:
        print(problem)
    if not problems:
        print(f"readme_check {argv[0]}: all true")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
