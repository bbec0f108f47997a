#!/usr/bin/python3
# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""How `toposig signatures` scales past one machine.

1. A mesh of about a million vertices, MESH Loop-subdivided LEVELS times (subdivide_mesh); the
   cost of one base vertex on one thread, from K base vertices spread along the vertex list, and
   the peak memory of one process (and of each of 2 MPI ranks) on it.
2. The parallel efficiency of 2 MPI ranks of 1 thread against 1 process of 2 threads, every
   vertex of EFFICIENCY_MESH, ROUNDS alternating rounds, the outputs checked byte-identical.
3. The projected wall time of the all-vertex job of the large mesh on 1, 8 and 64 nodes of 32
   cores, from the cost per base vertex and the efficiency measured (the assumptions printed).

usage: mpi_scaling.py TOPOSIG SUBDIVIDE_MESH MESH EFFICIENCY_MESH [--levels 3] [--sample K]
                      [--rounds R] [--out DIR]
e.g. examples/benchmark/mpi_scaling.py build/src/toposig build/examples/subdivide_mesh
     mannequin-devil.off mannequin-devil.off   (CGAL's sample data)
"""
import argparse
import filecmp
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

parser = argparse.ArgumentParser()
parser.add_argument("toposig")
parser.add_argument("subdivide")
parser.add_argument("mesh")
parser.add_argument("efficiency_mesh")
parser.add_argument("--levels", type=int, default=3)
parser.add_argument("--sample", type=int, default=32)
parser.add_argument("--rounds", type=int, default=3)
parser.add_argument("--out", default="")
args = parser.parse_args()
out = args.out or tempfile.mkdtemp(prefix="mpi_scaling_")
os.makedirs(out, exist_ok=True)
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none"]


# Runs a command and writes its peak memory (kB) to the file named first: one per process, MPI ranks included.
PEAK = ("import resource, subprocess, sys; subprocess.run(sys.argv[2:], check=True); "
        "open(sys.argv[1], 'w').write(str(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss))")


def timed(command):
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def peak_memory(command, ranks=0):
    """The peak memory (MB) of the toposig process of `command`, or of each of its `ranks` MPI ranks."""
    prefix = os.path.join(out, "peak")
    wrapper = [sys.executable, "-c", PEAK]
    if ranks:
        subprocess.run(MPIRUN + ["-np", str(ranks), "bash", "-c",
                                 'exec "$0" "$1" "$2" "$3.$OMPI_COMM_WORLD_RANK" "${@:4}"', *wrapper, prefix]
                       + command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        return [int(open(f"{prefix}.{r}").read()) / 1024 for r in range(ranks)]
    subprocess.run(wrapper + [prefix] + command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return int(open(prefix).read()) / 1024


big = os.path.join(out, "subdivided.off")
if not os.path.exists(big):
    subprocess.run([args.subdivide, args.mesh, str(args.levels), big], check=True)
info = subprocess.run([args.toposig, "info", big], check=True, capture_output=True, text=True).stdout
n = int(re.search(r"vertices: (\d+)", info).group(1))
step = n // args.sample
sample = ",".join(str(i * step) for i in range(args.sample))
sample_command = [args.toposig, "signatures", big, "--vertices", sample, "--threads", "1", "--quiet", "-o"]
one = timed(sample_command + [os.path.join(out, "sample.csv")])
start = timed([args.toposig, "signatures", big, "--vertices", "0", "--threads", "1", "--quiet",
               "-o", os.path.join(out, "first.csv")])
memory_one = peak_memory(sample_command + [os.path.join(out, "sample.csv")])
memory_ranks = peak_memory(sample_command + [os.path.join(out, "sample2.csv"), "--chunk-size", "4"], ranks=2)
per_source = (one - start) / (args.sample - 1)
print(f"large mesh: {os.path.basename(args.mesh)} subdivided {args.levels} times, {n} vertices")
print(f"one base vertex on one thread: {per_source:.3f} s ({args.sample} base vertices in {one:.1f} s, less "
      f"{start:.1f} s for reading the mesh and the first one); peak memory {memory_one:.0f} MB in one process, "
      f"{memory_ranks[0]:.0f} MB on rank 0 and {memory_ranks[1]:.0f} MB on rank 1 of 2")

# The start-up (launch, reading the mesh, one base vertex) measured apart, so
# that the throughput compares the computations.
mesh_args = [args.toposig, "signatures", args.efficiency_mesh, "--quiet"]
threads, mpi, threads_start, mpi_start = [], [], [], []
for round in range(args.rounds):
    threads.append(timed(mesh_args + ["--threads", "2", "-o", os.path.join(out, "threads.csv")]))
    mpi.append(timed(MPIRUN + ["-np", "2"] + mesh_args + ["--threads", "1", "-o", os.path.join(out, "ranks.csv")]))
    threads_start.append(timed(mesh_args + ["--threads", "2", "--vertices", "0", "-o", os.path.join(out, "t0.csv")]))
    mpi_start.append(timed(MPIRUN + ["-np", "2"] + mesh_args + ["--threads", "1", "--vertices", "0",
                                                                "-o", os.path.join(out, "r0.csv")]))
same = filecmp.cmp(os.path.join(out, "threads.csv"), os.path.join(out, "ranks.csv"), shallow=False)
t, m = statistics.median(threads), statistics.median(mpi)
t0, m0 = statistics.median(threads_start), statistics.median(mpi_start)
efficiency = (t - t0) / (m - m0)
print(f"{os.path.basename(args.efficiency_mesh)}, every vertex, {args.rounds} rounds alternating: 1 process x 2 "
      f"threads {t:.2f} s (start-up {t0:.2f} s), 2 ranks x 1 thread {m:.2f} s (start-up {m0:.2f} s); "
      f"throughput ratio {efficiency:.3f} without the start-ups, {t / m:.3f} with them; outputs "
      f"{'byte-identical' if same else 'DIFFER'}")

print("\nprojected all-vertex wall time of the large mesh (n x cost per base vertex / (cores x efficiency)):")
print("| nodes of 32 cores | cores | projected wall time |")
print("|---|---|---|")
for nodes in (1, 8, 64):
    cores = 32 * nodes
    seconds = n * per_source / (cores * min(1.0, efficiency))
    print(f"| {nodes} | {cores} | {seconds / 3600:.1f} h |" if seconds > 3600 else
          f"| {nodes} | {cores} | {seconds / 60:.0f} min |")
print("assumptions: cores as fast as one core here; the efficiency of 2 ranks (without start-ups) holds at every "
      "scale; rank 0 writes the output at the end, and the start-up, not counted")
