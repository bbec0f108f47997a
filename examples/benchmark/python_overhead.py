# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The cost of the Python module against the tool, in the same run: the signatures of every
vertex, all threads, by `toposig signatures MESH -o X.npy --quiet` (the process's wall time)
and by a Python process that reads the mesh with toposig.read_mesh, calls toposig.signatures and
saves the array (the time of those three calls: the interpreter's start and the imports are not
the module's cost); rounds alternate, medians compared, outputs checked identical.

usage: PYTHONPATH=build/python python3 python_overhead.py TOPOSIG MESH [--rounds N]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("toposig")
parser.add_argument("mesh")
parser.add_argument("--rounds", type=int, default=5)
args = parser.parse_args()

folder = tempfile.mkdtemp()
tool_out, python_out = os.path.join(folder, "tool.npy"), os.path.join(folder, "python.npy")
script = ("import sys, time, numpy as np, toposig\n"
          "start = time.perf_counter()\n"
          "np.save(sys.argv[2], toposig.signatures(*toposig.read_mesh(sys.argv[1])))\n"
          "print(time.perf_counter() - start)\n")


def timed(command):
    start = time.perf_counter()
    subprocess.run(command, check=True)
    return time.perf_counter() - start


tool_times, python_times = [], []
for _ in range(args.rounds):
    tool_times.append(timed([args.toposig, "signatures", args.mesh, "-o", tool_out, "--quiet"]))
    run = subprocess.run([sys.executable, "-c", script, args.mesh, python_out], check=True, capture_output=True,
                         text=True)
    python_times.append(float(run.stdout))
same = np.array_equal(np.load(tool_out), np.load(python_out))
tool, python = statistics.median(tool_times), statistics.median(python_times)
print(f"mesh {os.path.basename(args.mesh)}, all threads, {args.rounds} rounds each, alternating")
print(f"median wall time: toposig {tool:.3f} s, Python {python:.3f} s, ratio {python / tool:.3f}")
print("outputs byte-identical" if same else "OUTPUTS DIFFER")
sys.exit(0 if same else 1)
