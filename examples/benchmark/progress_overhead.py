#!/usr/bin/python3
# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The cost of the progress report of `toposig signatures`.

Runs `toposig signatures MESH --threads T -o OUT.csv` with its progress on
standard error (the default; written to a file, as in a batch job) and with
`--quiet`, alternately, ROUNDS times each, and prints the median wall times,
their ratio and whether the two outputs are byte-identical.

usage: progress_overhead.py TOPOSIG MESH [--threads T] [--rounds R] [--out DIR]
"""
import argparse
import filecmp
import os
import statistics
import subprocess
import sys
import tempfile
import time

parser = argparse.ArgumentParser()
parser.add_argument("toposig")
parser.add_argument("mesh")
parser.add_argument("--threads", type=int, default=2)
parser.add_argument("--rounds", type=int, default=5)
parser.add_argument("--out", default="", help="folder for the outputs (default: a temporary one)")
args = parser.parse_args()

out = args.out or tempfile.mkdtemp(prefix="progress_overhead_")
os.makedirs(out, exist_ok=True)
times = {"progress": [], "quiet": []}
for round in range(args.rounds):
    for mode in ("progress", "quiet"):
        command = [args.toposig, "signatures", args.mesh, "--threads", str(args.threads),
                   "-o", os.path.join(out, mode + ".csv")]
        if mode == "quiet":
            command.append("--quiet")
        with open(os.path.join(out, mode + ".stderr"), "w") as log:
            start = time.perf_counter()
            subprocess.run(command, stderr=log, check=True)
            times[mode].append(time.perf_counter() - start)
progress, quiet = statistics.median(times["progress"]), statistics.median(times["quiet"])
lines = sum(1 for _ in open(os.path.join(out, "progress.stderr")))
print(f"mesh {os.path.basename(args.mesh)}, {args.threads} threads, {args.rounds} rounds each, alternating")
print(f"median wall time: with progress {progress:.3f} s, --quiet {quiet:.3f} s, ratio {progress / quiet:.3f}")
print(f"progress lines on standard error: {lines}")
same = filecmp.cmp(os.path.join(out, "progress.csv"), os.path.join(out, "quiet.csv"), shallow=False)
print("outputs byte-identical" if same else "outputs DIFFER")
sys.exit(0 if same else 1)
