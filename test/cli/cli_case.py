# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""What a row of the CLI table is (`Case`), and the steps a row may take before and after its
command: runs of the tool or of a script of test/cli, files written or compared.

A row's arguments may hold these placeholders, which the runner (test_cli.py) replaces:
TOOL (the toposig under test), DATA (test/data), EXAMPLES (examples/data), OUT (the case's own
empty folder, also the working directory of every command) and CLI (test/cli, the helpers).
Paths given to the steps below without a placeholder are taken relative to OUT."""
import dataclasses
import os
import re
import stat
import threading

TOOL = "{tool}"
DATA = "{data}"
EXAMPLES = "{examples}"
OUT = "{out}"
CLI = "{cli}"

def data_folder():
    """What DATA stands for: $TOPOSIG_TEST_DATA, by default test/data of this source tree."""
    default = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")
    return os.path.abspath(os.environ.get("TOPOSIG_TEST_DATA", default))


# A regular expression that only an empty stream matches ("$" alone also matches "\n").
EMPTY = r"\A\Z"


@dataclasses.dataclass(frozen=True)
class Interrupt:
    """Ctrl-C: SIGINT sent `after` seconds into the command, once the `checks` (steps) have run."""
    after: float
    checks: tuple = ()


@dataclasses.dataclass(frozen=True)
class Case:
    """One CLI case.  `command` is run with OUT as working directory; it must exit with `status`
    (not by a signal); its standard output must match the regular expression `stdout` and its
    standard error `stderr` (re.search; None: not checked; a placeholder in them stands for its
    value, quoted); the files `writes` must exist afterwards and nothing match the glob patterns
    `leaves_no`.  The steps `setup` run before the command, `then` after it, each checking what
    it does.  `stdout_to` appends the standard output to that file instead of capturing it;
    `interrupt` sends Ctrl-C.  `timeout` is in seconds, for the whole case.  `requires` names
    what the build or the machine must have for the case to run: "cairo", "no cairo",
    "three.js", "no three.js", "mpi", "rsvg-convert" or "/dev/full"."""
    name: str
    command: list
    status: int
    stdout: str = None
    stderr: str = None
    writes: tuple = ()
    leaves_no: tuple = ()
    setup: tuple = ()
    then: tuple = ()
    stdout_to: str = None
    interrupt: Interrupt = None
    timeout: int = 120
    requires: str = None


@dataclasses.dataclass(frozen=True)
class Step:
    """A step of a case: `action(context)` raises AssertionError when the step fails."""
    description: str
    action: object

    def __call__(self, context):
        self.action(context)

    def __repr__(self):
        return self.description


def tool(*arguments, status=0, stdout=None, stderr=None, stdout_to=None):
    """A run of the tool under test, checked as a case's command is (by default: it succeeds)."""
    return run(TOOL, *arguments, status=status, stdout=stdout, stderr=stderr, stdout_to=stdout_to)


def run(*command, status=0, stdout=None, stderr=None, stdout_to=None):
    """A run of any program, checked as a case's command is."""
    def action(context):
        context.run_checked(list(command), status, stdout, stderr, stdout_to)
    return Step("run " + " ".join(command), action)


def script(name, *arguments, prints=None):
    """A Python script of test/cli (a checker or a generator of test files), run by the runner's
    python: it must succeed, and print what matches `prints` when given."""
    def action(context):
        context.run_checked([context.python, "-B", CLI + "/" + name, *arguments], 0, prints, None, None)
    return Step("script %s %s" % (name, " ".join(arguments)), action)


def write(name, content):
    """Writes `content` (text, or bytes) into the file `name`."""
    def action(context):
        path = context.path(name)
        if isinstance(content, bytes):
            open(path, "wb").write(content)
        else:
            open(path, "w").write(content)
    return Step("write %s" % name, action)


def lines(values):
    """The text of one value a line, as `seq` writes it."""
    return "".join("%s\n" % v for v in values)


def make_folder(name):
    def action(context):
        os.makedirs(context.path(name))
    return Step("make folder %s" % name, action)


def make_fifo(name):
    def action(context):
        os.mkfifo(context.path(name))
    return Step("make fifo %s" % name, action)


def make_symlink(name, target):
    def action(context):
        os.symlink(target, context.path(name))
    return Step("make symlink %s -> %s" % (name, target), action)


def copy_fifo_in_background(fifo, copy):
    """Reads the fifo in a thread (opening it blocks until a writer opens it) into the file `copy`;
    `wait_background()` joins the thread."""
    def action(context):
        def read():
            with open(context.path(fifo), "rb") as source, open(context.path(copy), "wb") as target:
                target.write(source.read())
        thread = threading.Thread(target=read, daemon=True)
        thread.start()
        context.background.append(thread)
    return Step("copy fifo %s to %s in the background" % (fifo, copy), action)


def wait_background():
    def action(context):
        for thread in context.background:
            thread.join(context.remaining())
            assert not thread.is_alive(), "a background step did not end"
    return Step("wait for the background steps", action)


def is_fifo(name):
    def action(context):
        assert stat.S_ISFIFO(os.lstat(context.path(name)).st_mode), name + " is no longer a fifo"
    return Step("%s is a fifo" % name, action)


def is_symlink(name):
    def action(context):
        assert os.path.islink(context.path(name)), name + " is no longer a symbolic link"
    return Step("%s is a symbolic link" % name, action)


def exists(name):
    def action(context):
        assert os.path.exists(context.path(name)), name + " does not exist"
    return Step("%s exists" % name, action)


def file_matches(name, regex):
    """The file's text (undecodable bytes replaced) matches the regular expression (re.search)."""
    def action(context):
        text = open(context.path(name), "rb").read().decode(errors="replace")
        assert re.search(regex, text), "%s does not match /%s/; it holds:\n%s" % (name, regex, text[:2000])
    return Step("%s matches /%s/" % (name, regex), action)


def same_files(first, second):
    def action(context):
        assert open(context.path(first), "rb").read() == open(context.path(second), "rb").read(), \
            "%s and %s differ" % (first, second)
    return Step("%s and %s are identical" % (first, second), action)


def different_files(first, second):
    def action(context):
        assert open(context.path(first), "rb").read() != open(context.path(second), "rb").read(), \
            "%s and %s are identical" % (first, second)
    return Step("%s and %s differ" % (first, second), action)


def count_files(pattern, count):
    """`count` files of OUT match the glob pattern."""
    def action(context):
        found = context.glob(pattern)
        assert len(found) == count, "%d files match %s, not %d: %s" % (len(found), pattern, count, found)
    return Step("%d files match %s" % (count, pattern), action)


def rewrite_lines(source, target, version=None, drop=(), replace=()):
    """Copies the file `source` to `target` line by line, as `sed` would edit a model file: the
    version at the end of its first line set to `version`, the lines that start with one of the
    prefixes `drop` left out, and in each line that starts with `old` of a pair (old, new) of
    `replace`, that start changed to `new`.  Bytes, so that a binary payload is kept as it is."""
    def action(context):
        data = open(context.path(source), "rb").read().split(b"\n")
        if version is not None:
            assert data[0][-2:] == b" 6", "%s: its first line does not end with version 6" % source
            data[0] = data[0][:-1] + str(version).encode()
        data = [line for line in data if not line.startswith(tuple(p.encode() for p in drop))]
        for old, new in replace:
            data = [new.encode() + line[len(old):] if line.startswith(old.encode()) else line for line in data]
        open(context.path(target), "wb").write(b"\n".join(data))
    return Step("rewrite %s as %s" % (source, target), action)


def change_byte(name, from_end):
    """Changes the byte `from_end` bytes before the end of the file (to 1 if it is 0, else to 0)."""
    def action(context):
        data = bytearray(open(context.path(name), "rb").read())
        data[-from_end] = 1 if data[-from_end] == 0 else 0
        open(context.path(name), "wb").write(bytes(data))
    return Step("change the byte %d before the end of %s" % (from_end, name), action)


def replace_each_line(source, target, text):
    """Writes `target` with as many lines as `source`, each of them `text`."""
    def action(context):
        count = len(open(context.path(source)).read().splitlines())
        open(context.path(target), "w").write(lines([text] * count))
    return Step("write %s: %s lines of %s" % (target, source, text), action)


def line_count(name, count, skip=0):
    """The file has `count` lines after its first `skip` ones."""
    def action(context):
        found = len(open(context.path(name)).read().splitlines()) - skip
        assert found == count, "%s has %d lines after the first %d, not %d" % (name, found, skip, count)
    return Step("%s has %d lines after the first %d" % (name, count, skip), action)


def csv_rows_are_listed(csv, listed, count):
    """The vertex ids of the rows of the signature CSV (its first column, under the header) are,
    in order, the `count` lines of the file `listed`."""
    def action(context):
        rows = [line.split(",")[0] for line in open(context.path(csv)).read().splitlines()[1:]]
        ids = open(context.path(listed)).read().splitlines()
        assert rows == ids, "the rows of %s are of vertices %s, %s lists %s" % (csv, rows, listed, ids)
        assert len(ids) == count, "%s lists %d vertices, not %d" % (listed, len(ids), count)
    return Step("the rows of %s are of the %d vertices of %s" % (csv, count, listed), action)


def diagrams_are_listed(diagrams, listed, count):
    """The base vertices of the points of the diagrams file (its first column, runs of equal ids
    taken once) are, in order, the `count` lines of the file `listed`."""
    def action(context):
        ids = []
        for line in open(context.path(diagrams)).read().splitlines():
            vertex = line.split(" ")[0]
            if not ids or ids[-1] != vertex:
                ids.append(vertex)
        wanted = open(context.path(listed)).read().splitlines()
        assert ids == wanted, "%s has diagrams of vertices %s, %s lists %s" % (diagrams, ids, listed, wanted)
        assert len(ids) == count, "%s lists %d vertices, not %d" % (listed, len(ids), count)
    return Step("the diagrams of %s are of the %d vertices of %s" % (diagrams, count, listed), action)


def circles_match_diagram(svg, *diagrams_arguments):
    """The SVG of plot-diagram has one circle per finite point of the diagram that
    `toposig diagrams DIAGRAMS_ARGUMENTS` prints (one line per point, the last one essential)."""
    def action(context):
        circles = open(context.path(svg)).read().count("<circle")
        printed = context.run_checked([TOOL, "diagrams", *diagrams_arguments], 0, None, None, None)
        points = len(printed.stdout.splitlines())
        assert circles == points - 1, "%s has %d circles for %d points" % (svg, circles, points)
    return Step("the circles of %s are the finite points of the diagram" % svg, action)


def png_of_size(name, width=None, height=None):
    """The file is a PNG (its signature), of the given size when given (its IHDR chunk)."""
    def action(context):
        data = open(context.path(name), "rb").read(24)
        assert data[:8] == b"\x89PNG\r\n\x1a\n", "%s is not a PNG: it starts with %r" % (name, data[:8])
        size = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
        if width is not None:
            assert size == (width, height), "%s is of %d x %d pixels, not %d x %d" % ((name,) + size + (width, height))
    return Step("%s is a PNG" % name + ("" if width is None else " of %d x %d" % (width, height)), action)
