#!/usr/bin/python3
# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""usage: checkpoint_kill.py TOOL FOLDER [--mpi]

Starts `toposig signatures --checkpoint` on a carried mesh in FOLDER and kills it with SIGKILL
once a few chunks are in the checkpoint (with --mpi: kills rank 1 of a job of 3 ranks, which
must make the job fail); then runs the command again, which must compute exactly the chunks
that are missing and write the output of one plain run, byte for byte."""
import glob
import math
import os
import re
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
tool, folder = sys.argv[1], sys.argv[2]
mpi = "--mpi" in sys.argv[3:]
os.chdir(folder)
mesh = os.path.join(os.environ.get("TOPOSIG_TEST_DATA", os.path.join(HERE, "..", "data")), "elephant.off")
vertices, chunk = 2775, 25
# The heat method on one thread: slow enough to be killed part way.
command = [tool, "signatures", mesh, "--distance", "heat", "--threads", "1", "--chunk-size", str(chunk),
           "-o", "resumed.csv", "--checkpoint", "dir"]
mpirun = ["mpirun", "--allow-run-as-root", "--oversubscribe"]
subprocess.run([tool, "signatures", mesh, "--distance", "heat", "-o", "plain.csv", "--quiet"], check=True)


def chunks_kept():
    return len(glob.glob("dir/chunk-*.bin"))


def wait_for_chunks(process, count):
    deadline = time.monotonic() + 120
    while chunks_kept() < count:
        assert process.poll() is None, "the run ended before it could be killed"
        assert time.monotonic() < deadline, "no %d chunks after 120 s" % count
        time.sleep(0.005)


def rank_process(rank):
    """The pid of the toposig process of MPI rank `rank` of this job."""
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            environment = open("/proc/%s/environ" % entry, "rb").read().split(b"\0")
            arguments = open("/proc/%s/cmdline" % entry, "rb").read().split(b"\0")
        except OSError:
            continue
        if arguments[0].endswith(b"toposig") and b"OMPI_COMM_WORLD_RANK=%d" % rank in environment \
                and os.path.realpath("/proc/%s/cwd" % entry) == os.path.realpath("."):
            return int(entry)
    raise AssertionError("no toposig process of rank %d" % rank)


if mpi:
    job = subprocess.Popen(mpirun + ["-np", "3"] + command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    wait_for_chunks(job, 3)
    os.kill(rank_process(1), signal.SIGKILL)
    output = job.communicate(timeout=120)[0].decode()
    assert job.returncode != 0, "the job did not fail when a rank was killed:\n" + output
    assert re.search(r"rank 1 .*(signal 9|Killed)", output, re.S), output
else:
    run = subprocess.Popen(command, stderr=subprocess.DEVNULL)
    wait_for_chunks(run, 3)
    run.send_signal(signal.SIGKILL)
    run.wait()
assert not os.path.exists("resumed.csv"), "an output was written by the run killed"
kept = chunks_kept()
assert 0 < kept < math.ceil(vertices / chunk), kept
rerun = subprocess.run(command, stderr=subprocess.PIPE, check=True)
report = rerun.stderr.decode()
m = re.search(r"(\d+) chunks of about %d base vertices, (\d+) from the checkpoint, (\d+) to compute" % chunk, report)
assert m, report
total = int(m.group(1))
assert kept < total and (int(m.group(2)), int(m.group(3))) == (kept, total - kept), (m.groups(), kept)
assert open("plain.csv", "rb").read() == open("resumed.csv", "rb").read(), "the resumed output differs"
print("%skilled after %d of %d chunks%s; the rerun computed the %d others; outputs identical"
      % ("rank 1 " if mpi else "", kept, total, ": the job failed" if mpi else "", total - kept))
