# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Runs the CLI cases of the tables in cases/ (see cli_case.py for what a row says): one pytest
test per row, test_cli[NAME] for the table `cli` and test_sanitized[NAME] for `sanitized`.

Environment: TOPOSIG_TOOL (the toposig of the table cli), TOPOSIG_SANITIZED_TOOL (that of the
table sanitized: its cases are skipped without it), TOPOSIG_TEST_DATA and TOPOSIG_EXAMPLE_DATA
(by default test/data and examples/data of this source tree), TOPOSIG_WITH_CAIRO=1 when the tool
has the render command.  CMake registers each row as the ctest test cli_NAME or sanitized_NAME.

  python3 test_cli.py --list TABLE    prints "NAME TIMEOUT" for each row of TABLE that can run here
  TOPOSIG_TOOL=build/src/toposig python3 -m pytest -q test/cli/test_cli.py -k bottleneck"""
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import pytest

from cases import TABLES
from cli_case import CLI, DATA, EXAMPLES, OUT, TOOL, data_folder

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL_VARIABLES = {"cli": "TOPOSIG_TOOL", "sanitized": "TOPOSIG_SANITIZED_TOOL"}
# What a failure message quotes of each stream, at most.
QUOTED = 4000


def available():
    """What the `requires` of a row may ask for and this build and machine have."""
    have = {"cairo" if os.environ.get("TOPOSIG_WITH_CAIRO") == "1" else "no cairo",
            "three.js" if os.environ.get("TOPOSIG_WITH_THREE") == "1" else "no three.js"}
    if os.environ.get("TOPOSIG_WITH_MPI") == "1":
        have.add("mpi")
    if shutil.which("rsvg-convert"):
        have.add("rsvg-convert")
    if os.path.exists("/dev/full"):
        have.add("/dev/full")
    return have


def runnable(table):
    have = available()
    return [case for case in TABLES[table] if case.requires is None or case.requires in have]


class Context:
    """A case's run: its placeholders' values, its folder, its deadline."""

    def __init__(self, case, tool, out):
        self.case = case
        self.python = sys.executable
        self.out = str(out)
        examples = os.environ.get("TOPOSIG_EXAMPLE_DATA", os.path.join(HERE, "..", "..", "examples", "data"))
        self.values = {TOOL: tool, OUT: self.out, CLI: HERE, DATA: data_folder(),
                       EXAMPLES: os.path.abspath(examples)}
        self.deadline = time.monotonic() + case.timeout
        self.background = []

    def expand(self, argument):
        for placeholder, value in self.values.items():
            argument = argument.replace(placeholder, value)
        return argument

    def expand_regex(self, regex):
        """The regular expression with the placeholders it names replaced by their values, quoted."""
        if regex is None:
            return None
        for placeholder, value in self.values.items():
            regex = regex.replace(placeholder, re.escape(value))
        return regex

    def path(self, name):
        return os.path.join(self.out, self.expand(name))

    def glob(self, pattern):
        return sorted(os.path.relpath(p, self.out) for p in glob.glob(self.path(pattern)))

    def remaining(self):
        left = self.deadline - time.monotonic()
        if left <= 0:
            pytest.fail("%s: past its timeout of %d s" % (self.case.name, self.case.timeout))
        return left

    def start(self, command, stdout_to):
        """Starts the command; its standard output is captured, or appended to the file `stdout_to`."""
        arguments = [self.expand(a) for a in command]
        output = subprocess.PIPE if stdout_to is None else open(self.path(stdout_to), "ab")
        try:
            return arguments, subprocess.Popen(arguments, cwd=self.out, stdin=subprocess.DEVNULL,
                                               stdout=output, stderr=subprocess.PIPE)
        finally:
            if stdout_to is not None:
                output.close()

    def finish(self, arguments, process):
        try:
            stdout, stderr = process.communicate(timeout=self.remaining())
        except subprocess.TimeoutExpired:
            process.kill()
            process.communicate()
            pytest.fail("%s: timed out after %d s: %s" % (self.case.name, self.case.timeout, " ".join(arguments)))
        return Result(arguments, process.returncode, decode(stdout), decode(stderr))

    def run_checked(self, command, status, stdout, stderr, stdout_to):
        arguments, process = self.start(command, stdout_to)
        result = self.finish(arguments, process)
        result.check(status, self.expand_regex(stdout), self.expand_regex(stderr))
        return result


class Result:
    def __init__(self, arguments, status, stdout, stderr):
        self.arguments, self.status, self.stdout, self.stderr = arguments, status, stdout, stderr

    def check(self, status, stdout, stderr):
        assert self.status >= 0, self.report("killed by signal %s" % signal.Signals(-self.status).name)
        assert self.status == status, self.report("exit status %d, expected %d" % (self.status, status))
        for stream, text, regex in (("output", self.stdout, stdout), ("error", self.stderr, stderr)):
            if regex is not None:
                assert re.search(regex, text), self.report("standard %s does not match /%s/" % (stream, regex))

    def report(self, problem):
        return "%s\n  command: %s\n  exit status: %d\n  standard output:\n%s\n  standard error:\n%s" % (
            problem, " ".join(self.arguments), self.status, quote(self.stdout), quote(self.stderr))


def decode(data):
    return "" if data is None else data.decode(errors="replace")


def quote(text):
    cut = text[:QUOTED] + ("\n[... %d more characters]" % (len(text) - QUOTED) if len(text) > QUOTED else "")
    return "\n".join("    | " + line for line in cut.split("\n"))


def run_case(case, tool, out):
    context = Context(case, tool, out)
    for step in case.setup:
        step(context)
    arguments, process = context.start(case.command, case.stdout_to)
    if case.interrupt:
        try:
            time.sleep(case.interrupt.after)
            for step in case.interrupt.checks:
                step(context)
        except BaseException:
            process.kill()
            process.communicate()
            raise
        process.send_signal(signal.SIGINT)
    result = context.finish(arguments, process)
    result.check(case.status, context.expand_regex(case.stdout), context.expand_regex(case.stderr))
    for name in case.writes:
        assert os.path.exists(context.path(name)), result.report("the file %s was not written" % name)
    for pattern in case.leaves_no:
        left = context.glob(pattern)
        assert not left, result.report("files left that match %s: %s" % (pattern, left))
    for step in case.then:
        step(context)


def tool_of(table):
    variable = TOOL_VARIABLES[table]
    tool = os.environ.get(variable)
    if not tool:
        if table == "sanitized":
            pytest.skip(variable + " is not set")
        pytest.fail(variable + " is not set: the path of the toposig to test")
    if not os.access(tool, os.X_OK):
        pytest.fail("%s=%s: no such program" % (variable, tool))
    # The commands run in the case's folder.
    return os.path.abspath(tool)


@pytest.mark.parametrize("case", runnable("cli"), ids=lambda case: case.name)
def test_cli(case, tmp_path):
    run_case(case, tool_of("cli"), tmp_path)


@pytest.mark.parametrize("case", runnable("sanitized"), ids=lambda case: case.name)
def test_sanitized(case, tmp_path):
    run_case(case, tool_of("sanitized"), tmp_path)


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] != "--list" or sys.argv[2] not in TABLES:
        sys.exit("usage: test_cli.py --list " + "|".join(TABLES))
    for case in runnable(sys.argv[2]):
        print(case.name, case.timeout)
