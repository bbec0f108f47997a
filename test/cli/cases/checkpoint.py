# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""signatures and diagrams in chunks: --checkpoint DIR (resumable), --chunks I/N shares and merge,
under MPI with 1, 2 and 3 ranks; outputs byte-identical to one plain run whatever the chunks, the
ranks and the interruptions.  A kill -9 part way and a rank killed: test/cli/checkpoint_kill.py."""
import dataclasses

from cli_case import CLI, DATA, EXAMPLES, OUT, TOOL, Case, change_byte, count_files, run, same_files, script, tool, \
    write

HAND = f"{EXAMPLES}/hand.off"
KNOT = f"{DATA}/knot.off"
CHUNKED = ("--checkpoint", "dir", "--chunk-size", "100", "--quiet")


def plain(*arguments):
    return tool(*arguments, "--quiet")


CASES = [
    Case("checkpoint_signatures", [TOOL, "signatures", HAND, "-o", "chunked.csv", "--checkpoint", "dir",
                                   "--chunk-size", "100"], 0,
         setup=[plain("signatures", HAND, "-o", "plain.csv")],
         stderr=r"toposig signatures: 12 chunks of about 100 base vertices, 0 from the checkpoint, 12 to compute",
         then=[same_files("plain.csv", "chunked.csv"), count_files("dir/chunk-*.bin", 12),
               tool("signatures", HAND, "-o", "again.csv", "--checkpoint", "dir", "--chunk-size", "100",
                    stderr=r"12 chunks of about 100 base vertices, 12 from the checkpoint, 0 to compute"),
               same_files("plain.csv", "again.csv")]),
    Case("checkpoint_formats", [TOOL, "signatures", HAND, "-o", "chunked.npy", *CHUNKED], 0,
         setup=[plain("signatures", HAND, "-o", "plain.npy"), plain("signatures", HAND, "-o", "plain.ply"),
                plain("signatures", HAND, "--vertices", "5,3,3,900-1000", "-o", "some.csv")],
         then=[same_files("plain.npy", "chunked.npy"),
               tool("signatures", HAND, "-o", "chunked.ply", *CHUNKED), same_files("plain.ply", "chunked.ply"),
               tool("signatures", HAND, "--vertices", "5,3,3,900-1000", "-o", "some_chunked.csv", "--checkpoint",
                    "some", "--chunk-size", "7", "--threads", "1", "--quiet"),
               same_files("some.csv", "some_chunked.csv")]),
    Case("checkpoint_diagrams", [TOOL, "diagrams", HAND, "-o", "chunked.txt", *CHUNKED], 0,
         setup=[plain("diagrams", HAND, "-o", "plain.txt")],
         then=[same_files("plain.txt", "chunked.txt")]),
    Case("checkpoint_shares_and_merge", [TOOL, "merge", "dir", "-o", "merged.csv"], 0,
         setup=[plain("signatures", HAND, "--sample", "300", "-o", "plain.csv"),
                tool("signatures", HAND, "--sample", "300", "--chunks", "2/3", "--checkpoint", "dir",
                     "--chunk-size", "100", stderr=r"1 chunks in share 2/3 of about 100 base vertices, 0 from the checkpoint, 1 to compute"),
                tool("merge", "dir", "-o", "never.csv", status=2,
                     stderr=r"2 of the 3 chunks are missing or damaged \(0, 2\)"),
                tool("signatures", HAND, "--sample", "300", "--chunks", "1/3", *CHUNKED),
                tool("signatures", HAND, "--sample", "300", "--chunks", "3/3", *CHUNKED)],
         then=[same_files("plain.csv", "merged.csv"),
               same_files("plain.csv.vertices.txt", "merged.csv.vertices.txt"),
               tool("merge", "dir", "-o", "merged.npy"),
               plain("signatures", HAND, "--sample", "300", "-o", "plain.npy"), same_files("plain.npy", "merged.npy")],
         leaves_no=["never.csv*"]),
    Case("checkpoint_merge_diagrams", [TOOL, "merge", "dir", "-o", "merged.txt"], 0,
         setup=[plain("diagrams", HAND, "-o", "plain.txt"),
                tool("diagrams", HAND, "--chunks", "1/2", *CHUNKED),
                tool("diagrams", HAND, "--chunks", "2/2", *CHUNKED)],
         then=[same_files("plain.txt", "merged.txt")]),
    # A damaged chunk is computed again, not merged.
    Case("checkpoint_damaged_chunk", [TOOL, "signatures", HAND, "-o", "again.csv", "--checkpoint", "dir",
                                      "--chunk-size", "100"], 0,
         setup=[plain("signatures", HAND, "-o", "plain.csv"), tool("signatures", HAND, "-o", "first.csv", *CHUNKED),
                change_byte("dir/chunk-4.bin", 20), write("dir/chunk-7.bin", "truncated"),
                tool("merge", "dir", "-o", "never.csv", status=2, stderr=r"2 of the 12 chunks .* \(4, 7\)")],
         stderr=r"12 chunks of about 100 base vertices, 10 from the checkpoint, 2 to compute",
         then=[same_files("plain.csv", "again.csv")], leaves_no=["never.csv*"]),
    # A chunk of another run put in the folder: its key differs, so it is computed again.
    Case("checkpoint_foreign_chunk", [TOOL, "signatures", HAND, "-o", "again.csv", "--checkpoint", "dir",
                                      "--chunk-size", "100"], 0,
         setup=[plain("signatures", HAND, "-o", "plain.csv"), tool("signatures", HAND, "-o", "first.csv", *CHUNKED),
                tool("signatures", KNOT, "-o", "knot.csv", "--checkpoint", "knot", "--chunk-size", "100", "--quiet"),
                run("cp", "knot/chunk-3.bin", "dir/chunk-3.bin")],
         stderr=r"12 chunks of about 100 base vertices, 11 from the checkpoint, 1 to compute",
         then=[same_files("plain.csv", "again.csv")]),
    Case("checkpoint_other_mesh", [TOOL, "signatures", KNOT, "-o", "never.csv", *CHUNKED], 2,
         setup=[tool("signatures", HAND, "-o", "hand.csv", *CHUNKED)],
         stderr=r"dir is the checkpoint of a run with another mesh \(.*hand.off\): give another folder",
         leaves_no=["never.csv*"]),
    Case("checkpoint_other_options", [TOOL, "signatures", HAND, "--dim", "4", "-o", "never.csv", *CHUNKED], 2,
         setup=[tool("signatures", HAND, "-o", "hand.csv", *CHUNKED)],
         stderr=r"dir is the checkpoint of a run with other options \(dim=10 ", leaves_no=["never.csv*"]),
    Case("checkpoint_other_command", [TOOL, "diagrams", HAND, "-o", "never.txt", *CHUNKED], 2,
         setup=[tool("signatures", HAND, "-o", "hand.csv", *CHUNKED)],
         stderr=r"dir is the checkpoint of a run with toposig signatures", leaves_no=["never.txt*"]),
    Case("checkpoint_merge_changed_mesh", [TOOL, "merge", "dir", "-o", "never.csv"], 2,
         setup=[run("cp", KNOT, "mesh.off"), tool("signatures", "mesh.off", *CHUNKED, "-o", "first.csv"),
                run("cp", HAND, "mesh.off")],
         stderr=r"mesh.off changed since the checkpoint was made", leaves_no=["never.csv*"]),
    Case("checkpoint_merge_not_a_checkpoint", [TOOL, "merge", "empty"], 2,
         setup=[run("mkdir", "empty")], stderr=r"empty is not a checkpoint folder: it has no manifest"),
    Case("checkpoint_merge_damaged_manifest", [TOOL, "merge", "dir"], 2,
         setup=[tool("signatures", HAND, *CHUNKED, "-o", "first.csv"), write("dir/manifest", "toposig checkpoint 1\n")],
         stderr=r"dir/manifest is damaged: no line key"),
    Case("checkpoint_merge_wrong_options", [TOOL, "merge", "dir", "--npy", "d"], 2,
         setup=[tool("signatures", HAND, *CHUNKED, "-o", "first.csv")],
         stderr=r"--npy applies to a checkpoint of toposig diagrams"),
    Case("checkpoint_chunks_needs_checkpoint", [TOOL, "signatures", "--chunks", "1/2"], 2,
         stderr=r"--chunks requires --checkpoint"),
    Case("checkpoint_chunks_no_output", [TOOL, "signatures", "--chunks", "1/2", "--checkpoint", "dir", "-o", "x.csv"],
         2, stderr=r"--chunks computes a share of the chunks into --checkpoint: no -o \(toposig merge writes it\)"),
    Case("checkpoint_bad_share", [TOOL, "signatures", "--chunks", "4/3", "--checkpoint", "dir"], 2,
         stderr=r'--chunks takes I/N, share I of N with 1 <= I <= N, not "4/3"'),
    Case("checkpoint_bad_share_text", [TOOL, "signatures", "--chunks", "1/ 2", "--checkpoint", "dir"], 2,
         stderr=r'--chunks takes I/N', leaves_no=["dir"]),
    Case("checkpoint_huge_share", [TOOL, "signatures", "--chunks", "2/9999999999999999999", "--checkpoint", "dir"],
         0, stderr=r"1 chunks in share 2/9999999999999999999 of about 256 base vertices, 0 from the checkpoint"),
    Case("checkpoint_relative_radius", [TOOL, "signatures", "--relative-ball-radius", "0.5", "--checkpoint", "dir"], 2,
         stderr=r"--relative-ball-radius needs every diagram before any signature: not with --checkpoint"),
    Case("checkpoint_unwritable", [TOOL, "signatures", "--checkpoint", "file/dir"], 2,
         setup=[write("file", "x")], stderr=r"cannot create the checkpoint folder file/dir"),
    Case("checkpoint_kill_and_resume", ["/usr/bin/python3", "-B", f"{CLI}/checkpoint_kill.py", TOOL, OUT], 0,
         stdout=r"killed after \d+ of \d+ chunks; the rerun computed the \d+ others; outputs identical",
         timeout=300),
]

MPI_CASES = [
    Case("mpi_ranks_signatures", ["bash", f"{CLI}/mpi_runs.sh", TOOL, HAND, "signatures", "csv"], 0,
         stdout=r"ranks 1 2 3: identical", timeout=300),
    Case("mpi_ranks_npy", ["bash", f"{CLI}/mpi_runs.sh", TOOL, HAND, "signatures", "npy"], 0,
         stdout=r"ranks 1 2 3: identical", timeout=300),
    Case("mpi_ranks_diagrams", ["bash", f"{CLI}/mpi_runs.sh", TOOL, HAND, "diagrams", "txt"], 0,
         stdout=r"ranks 1 2 3: identical", timeout=300),
    Case("mpi_rank_killed_and_resume", ["/usr/bin/python3", "-B", f"{CLI}/checkpoint_kill.py", TOOL, OUT, "--mpi"], 0,
         stdout=r"rank 1 killed after \d+ of \d+ chunks: the job failed; the rerun computed the \d+ others; "
                r"outputs identical", timeout=300),
    Case("mpi_other_command", ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2", TOOL, "info", HAND], 2,
         stderr=r"toposig info does not run on several MPI ranks: only signatures and diagrams do"),
]

CASES += [dataclasses.replace(case, requires="mpi") for case in MPI_CASES]
