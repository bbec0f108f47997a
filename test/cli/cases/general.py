# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The command line as a whole: help, unknown commands, exit statuses, output files and streams,
progress lines, Ctrl-C."""
from cli_case import (DATA, EMPTY, OUT, TOOL, Case, Interrupt, copy_fifo_in_background, count_files, file_matches,
                      is_fifo, is_symlink, make_fifo, make_symlink, same_files, tool, wait_background, write)
from cases.paths import ELEPHANT, TETRA

CASES = [
    # One command per run: a later word named like a command is an argument (here, a mesh file).
    Case("command_name_as_argument", [TOOL, "info", "label"], 2, stderr=r"cannot open mesh file label"),
    Case("help", [TOOL, "--help"], 0, stdout=r"commands:"),
    Case("no_command", [TOOL], 2, stderr=r"usage: toposig"),
    Case("unknown_command", [TOOL, "frobnicate"], 2, stderr=r"unknown command"),
    # The two kinds of failure of the README's "Errors": a file that cannot be read (2), a
    # computation that refuses its input (1).
    Case("exit_status_missing_file", [TOOL, "signatures", f"{DATA}/no_such_mesh.off"],
         2, stderr=r"cannot open mesh file .*no_such_mesh.off"),
    Case("exit_status_backend_refuses",
         [TOOL, "signatures", f"{DATA}/torus_quad.off", "--distance", "exact", "--vertices", "0"],
         1, stderr=r"invalid input: .*triangle mesh"),
    Case("output_file", [TOOL, "signatures", "--vertices", "1-3", "-o", f"{OUT}/out.csv"], 0, writes=["out.csv"],
         then=[file_matches("out.csv", r"^vertex,s0,s1,s2,s3,s4,s5,s6,s7,s8,s9\n1,.*\n2,.*\n3,.*\n$")]),
    Case("unwritable_output", [TOOL, "signatures", "--vertices", "0", "-o", "/nonexistent/folder/out.csv"],
         2, stderr=r"cannot write"),
    Case("empty_option_value", [TOOL, "features", TETRA, "-o", ""],
         2, stderr=r"--output must not be empty"),
    # Standard output and -o: a full disk is an error; a device or a link is written through,
    # never replaced.
    Case("stdout_full", [TOOL, "info", TETRA], 2, stdout_to="/dev/full",
         stderr=r"cannot write to standard output", requires="/dev/full"),
    Case("output_to_fifo", [TOOL, "signatures", "--vertices", "0", "-o", "out.fifo"], 0,
         setup=[make_fifo("out.fifo"), copy_fifo_in_background("out.fifo", "fifo.csv")],
         then=[wait_background(), is_fifo("out.fifo"), file_matches("fifo.csv", r"^vertex,s0")]),
    Case("output_through_link", [TOOL, "signatures", "--vertices", "0", "-o", "link.csv"], 0,
         setup=[make_symlink("link.csv", "link_target.csv"),
                tool("signatures", "--vertices", "0", "-o", "link.csv"), is_symlink("link.csv"),
                file_matches("link_target.csv", r"^vertex,s0[^\n]*\n0,")],
         then=[is_symlink("link.csv"), file_matches("link_target.csv", r"^vertex,s0[^\n]*\n0,[^\n]*\n$")]),
    Case("output_to_standard_output_name", [TOOL, "signatures", "--vertices", "0", "-o", "/dev/stdout"], 0,
         setup=[write("appended.txt", "previous\n")], stdout_to="appended.txt",
         then=[file_matches("appended.txt", r"^previous\nvertex,s0")]),
    # Progress on standard error: plain lines when it is not a terminal, nothing with --quiet,
    # never on standard output.
    Case("progress_plain_lines", [TOOL, "signatures", "--vertices", "0-199", "-o", f"{OUT}/pg.csv"], 0,
         stdout=EMPTY,
         stderr=r"^(toposig signatures: [0-9]+/200 vertices \([0-9]+ %\), [0-9]+ vertices/s, [^\n]* left\n)+"
                r"toposig signatures: 200/200 vertices \(100 %\), [0-9]+ vertices/s, done in [^\n]*\n$"),
    Case("progress_quiet", [TOOL, "diagrams", "--vertices", "0-199", "--quiet", "-o", f"{OUT}/pq.txt"], 0,
         stderr=EMPTY, writes=["pq.txt"]),
    Case("progress_not_on_stdout", [TOOL, "signatures", "--vertices", "0-199"], 0,
         stdout=r"^vertex,s0[^\n]*\n([0-9]+,[^\n]*\n){200}$", stderr=r"toposig signatures: 200/200 vertices"),
    Case("progress_same_output", [TOOL, "diagrams", "--vertices", "0-499", "--distance", "heat", "--quiet",
                                  "-o", f"{OUT}/ph2.txt"], 0,
         setup=[tool("diagrams", "--vertices", "0-499", "--distance", "heat", "-o", f"{OUT}/ph1.txt")],
         then=[same_files("ph1.txt", "ph2.txt")]),
    # Ctrl-C: the temporary output file is removed and the exit status is 130.
    Case("interrupt_removes_temporary",
         [TOOL, "signatures", ELEPHANT, "--distance", "exact", "--quiet", "-o", f"{OUT}/int.csv"], 130,
         interrupt=Interrupt(after=2, checks=[count_files("int.csv.part*", 1)]),
         stderr=r"^toposig: interrupted\n$", leaves_no=["int.csv*"]),
]
