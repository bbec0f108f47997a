# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Shape matching: toposig match, evaluate-map and learn-weights."""
from cli_case import (DATA, EMPTY, EXAMPLES, OUT, TOOL, Case, exists, file_matches, line_count, lines,
                      replace_each_line, same_files, script, tool, write)
from cases.paths import BAD, ELEPHANT, KNOT, SCRIPT, TETRA, WRITE_SCRIPT

# The options of the learn-weights cases and of the matches that use their weights.
LW_OPTIONS = ["--basis-size", "60", "--fmap-size", "30", "--quiet"]
WEIGHTS_HEADER = "toposig-probe-weights 1 hks 25 wks 25 signature 10"


HAND = EXAMPLES + "/hand.off"
# What match prints of the chosen map, and its warning.
QUALITY = r"map quality: geodesic distortion (\S+), coverage (\S+) \(orthogonality \S+, commutativity \S+\)"
WARNING = r"^warning: the map's geodesic distortion \S+ is above \S+: it may be wrong on a part of the shape"
CANDIDATES_HEADER = "candidate,name,distortion,coverage,orthogonality,commutativity,chosen\n"
# At least 90 % of the points within 0.05 in evaluate-map's line.
MOSTLY_WITHIN = r"within 0\.05: (1|0\.9[0-9]*) symmetry-aware"


def moved_copy(prefix, mesh=ELEPHANT, *options):
    """A rigidly moved, re-indexed copy of `mesh` and its true map (see make_moved_copy.py)."""
    return script("make_moved_copy.py", mesh, f"{OUT}/{prefix}", *options)


CASES = [
    Case("match_help", [TOOL, "match", "--help"], 0, stdout=r"usage: toposig match \[OPTIONS\] SOURCE TARGET"),
    Case("evaluate_map_help", [TOOL, "evaluate-map", "-h"], 0, stdout=r"usage: toposig evaluate-map"),
    Case("match_one_mesh", [TOOL, "match", ELEPHANT, "--output", "x.txt"],
         2, stderr=r"TARGET is required"),
    Case("match_signature_dim_without_signature", [TOOL, "match", ELEPHANT, ELEPHANT, "--output", "x.txt",
                                                   "--without-signature", "--signature-dim", "5"],
         2, stderr=r"--without-signature excludes --signature-dim"),
    Case("match_no_output", [TOOL, "match", ELEPHANT, ELEPHANT], 2, stderr=r"--output is required"),
    Case("match_overflowing_weight", [TOOL, "match", ELEPHANT, ELEPHANT, "-o", f"{OUT}/never.map", "--basis-size", "10",
                                      "--fmap-size", "5", "--zoomout-start", "5", "--signature-weight", "1e200",
                                      "--quiet"], 1, stderr=r"the map is not finite"),
    Case("match_zoomout_start_above_fmap_size", [TOOL, "match", ELEPHANT, ELEPHANT, "-o", "x.map", "--fmap-size", "10",
                                                 "--zoomout-start", "20"],
         2, stderr=r"--zoomout-start 20 is above --fmap-size 10"),
    Case("match_zoomout_options_without_zoomout", [TOOL, "match", ELEPHANT, ELEPHANT, "-o", "x.map", "--no-zoomout",
                                                   "--zoomout-start", "5"],
         2, stderr=r"--no-zoomout excludes --zoomout-start"),
    # A basis below the default map size of 30: the map size follows it.
    Case("match_small_basis_default_map_size", [TOOL, "match", ELEPHANT, ELEPHANT, "-o", f"{OUT}/small_basis.map",
                                                "--basis-size", "20", "--without-signature"],
         0, stdout=r"functional map and refinement in"),
    # A basis smaller than the ZoomOut defaults (start 20, step 5): the defaults are cut to it.
    Case("match_basis_below_zoomout_defaults", [TOOL, "match", ELEPHANT, ELEPHANT, "-o", f"{OUT}/tiny_basis.map",
                                                "--basis-size", "10", "--fmap-size", "5", "--without-signature",
                                                "--quiet"],
         0, writes=["tiny_basis.map"]),
    Case("match_zoomout_start_above_basis", [TOOL, "match", ELEPHANT, ELEPHANT, "-o", "x.map", "--basis-size", "10",
                                             "--fmap-size", "5", "--zoomout-step", "12"],
         2, stderr=r"--zoomout-step must be at most --basis-size 10"),
    Case("match_refine_with_signature_dim", [TOOL, "match", ELEPHANT, ELEPHANT, "-o", "x.map", "--refine-map", "m.map",
                                             "--signature-dim", "5"],
         2, stderr=r"--signature-dim excludes --refine-map"),
    Case("match_refine_with_alpha", [TOOL, "match", ELEPHANT, ELEPHANT, "-o", "x.map", "--refine-map", "m.map",
                                     "--alpha", "2"],
         2, stderr=r"--alpha excludes --refine-map"),
    Case("evaluate_map_truth_twice", [TOOL, "evaluate-map", TETRA, TETRA, "m.map", "--truth", "a.vts", "b.vts",
                                      "--truth", "c.vts", "d.vts"], 2, stderr=r"option --truth takes 2 values, not 4"),
    Case("match_quads", [TOOL, "match", f"{DATA}/torus_quad.off", ELEPHANT, "-o", "x.txt"],
         1, stderr=r"invalid input: .*not a triangle"),
    Case("match_small_mesh", [TOOL, "match", TETRA, ELEPHANT, "-o", "x.txt"],
         2, stderr=r"--basis-size 120 needs meshes of more vertices \(4\)"),
    Case("match_bad_alpha", [TOOL, "match", ELEPHANT, ELEPHANT, "-o", "x.txt", "--alpha", "-1"],
         2, stderr=r"--alpha must be a finite number >= 0"),
    Case("learn_weights_help", [TOOL, "learn-weights", "--help"], 0, stdout=r"usage: toposig learn-weights \[OPTIONS\]"),
    Case("learn_weights_three_files", [TOOL, "learn-weights", "-o", "x.w", ELEPHANT, ELEPHANT, "a.vts"],
         2, stderr=r"four files each \(3 given"),
    Case("learn_weights_no_output", [TOOL, "learn-weights", ELEPHANT], 2, stderr=r"--output is required"),
    Case("match_weights_not_a_weights_file",
         [TOOL, "match", ELEPHANT, ELEPHANT, "-o", "x.txt", "--basis-size", "40", "--probe-weights", SCRIPT], 2,
         setup=[WRITE_SCRIPT], stderr=r"script.sh is not a weights file of toposig learn-weights"),
    Case("match_weights_and_signature_weight", [TOOL, "match", ELEPHANT, ELEPHANT, "-o", "x.txt", "--signature-weight",
                                                "2", "--probe-weights", "x.w"],
         2, stderr=r"--signature-weight excludes --probe-weights"),
    Case("evaluate_no_truth", [TOOL, "evaluate-map", KNOT, KNOT, SCRIPT], 2, setup=[WRITE_SCRIPT],
         stderr=r"--truth is required"),
    Case("evaluate_truth_with_value", [TOOL, "evaluate-map", KNOT, KNOT, SCRIPT, "--truth=a.vts", "b.vts"], 2,
         setup=[WRITE_SCRIPT], stderr=r"script.sh line [0-9]+: .*: one value per line expected"),
    Case("evaluate_truth_one_file", [TOOL, "evaluate-map", KNOT, KNOT, "x.txt", "--truth", "a.vts"],
         2, stderr=r"option --truth needs 2 values, not 1"),
    Case("evaluate_bad_map", [TOOL, "evaluate-map", KNOT, KNOT, SCRIPT, "--truth", "a.vts", "b.vts"], 2,
         setup=[WRITE_SCRIPT], stderr=r'script.sh line [0-9]+: ".*": one value per line expected'),
    # Shape matching: a mesh and a rigidly moved, re-indexed copy, whose true map
    # is known; the pipeline must find it (every vertex, so the mean error is 0),
    # and evaluate-map must give 0 for the true map.
    Case("match_moved_copy",
         [TOOL, "evaluate-map", ELEPHANT, f"{OUT}/moved.off", f"{OUT}/moved.map", f"{OUT}/moved.truth.txt",
          "--truth", f"{OUT}/moved.src.vts", f"{OUT}/moved.tgt.vts"], 0,
         setup=[moved_copy("moved"),
                tool("match", ELEPHANT, f"{OUT}/moved.off", "--output", f"{OUT}/moved.map", "--basis-size", "60",
                     "--fmap-size", "30", "--icp", "5", "--quiet")],
         stdout=r"map [^ ]*moved.map: mean 0 symmetry-aware 0. within 0.05: 1 .*\nmap [^ ]*truth.txt: mean 0 "),
    # Refining a map needs the bases only: no signatures computed.
    Case("match_refine_without_signatures",
         [TOOL, "match", ELEPHANT, ELEPHANT, "-o", f"{OUT}/refined.map", "--refine-map", f"{OUT}/identity.map"], 0,
         setup=[write("identity.map", lines(range(2775)))],
         stdout=r"^source: 2775 vertices, basis and descriptors in [^\n]* s\n"
                r"target: 2775 vertices, basis and descriptors in "),
    Case("evaluate_map_curve_checked_first",
         [TOOL, "evaluate-map", TETRA, TETRA, f"{OUT}/identity.map", "--truth", f"{OUT}/two.vts", f"{OUT}/two.vts",
          "--curve", f"{OUT}/no_such_folder/c.csv"], 2,
         setup=[write("identity.map", lines(range(4))), write("two.vts", lines([1, 2]))],
         stderr=r"^toposig evaluate-map: cannot write " + OUT + r"/no_such_folder/c.csv: its folder " + OUT
                + r"/no_such_folder does not exist\n$"),
    Case("match_bad_mesh", [TOOL, "match", f"{BAD}/nan_coordinate.off", ELEPHANT, "-o", "x.txt"],
         2, stderr=r"cannot read .*nan_coordinate"),
    # learn-weights on the moved copy, then match with the weights; a weights file for
    # other probes, or malformed, is refused.
    Case("learn_weights_then_match",
         [TOOL, "evaluate-map", ELEPHANT, f"{OUT}/lw.off", f"{OUT}/lw.map", "--truth", f"{OUT}/lw.src.vts",
          f"{OUT}/lw.tgt.vts"], 0,
         setup=[moved_copy("lw"),
                tool("learn-weights", "-o", f"{OUT}/lw.w", *LW_OPTIONS, ELEPHANT, f"{OUT}/lw.off", f"{OUT}/lw.src.vts",
                     f"{OUT}/lw.tgt.vts"),
                file_matches("lw.w", "^" + WEIGHTS_HEADER + r"\n"), line_count("lw.w", 60, skip=1),
                tool("match", ELEPHANT, f"{OUT}/lw.off", "-o", f"{OUT}/lw.map", *LW_OPTIONS, "--without-signature",
                     "--probe-weights", f"{OUT}/lw.w", status=2,
                     stderr=r'is for probe functions "hks 25 wks 25 signature 10", this match has '
                            r'"hks 25 wks 25 signature 0"'),
                tool("match", ELEPHANT, f"{OUT}/lw.off", "-o", f"{OUT}/lw.map", "--icp", "5", *LW_OPTIONS,
                     "--probe-weights", f"{OUT}/lw.w")],
         stdout=r"^points: 2775\nmap [^ ]*lw.map: mean 0 symmetry-aware 0. within 0.05: 1 "),
    # Every source point sent to one target vertex: the map is undetermined.
    Case("learn_weights_one_target_vertex",
         [TOOL, "learn-weights", "-o", f"{OUT}/never.w", *LW_OPTIONS, ELEPHANT, f"{OUT}/lw1.off", f"{OUT}/lw1.src.vts",
          f"{OUT}/lw1.same.vts"], 2,
         setup=[moved_copy("lw1"), replace_each_line("lw1.tgt.vts", "lw1.same.vts", "7")],
         stderr=r"lw1.same.vts gives 1 distinct vertex, fewer than --fmap-size 30"),
    Case("match_weights_malformed",
         [TOOL, "match", ELEPHANT, ELEPHANT, "-o", "x.txt", "--basis-size", "40", "--probe-weights", f"{OUT}/bad.w"], 2,
         setup=[write("bad.w", lines([WEIGHTS_HEADER, 1, -2]))],
         stderr=r'bad.w line 3: "-2" is not one positive weight'),
    Case("match_weights_truncated",
         [TOOL, "match", ELEPHANT, ELEPHANT, "-o", "x.txt", "--basis-size", "40", "--probe-weights", f"{OUT}/short.w"],
         2, setup=[write("short.w", lines([WEIGHTS_HEADER, 1, 2]))],
         stderr=r"short.w has 2 weights for 60 probe functions \(truncated\?\)"),
    Case("evaluate_short_map", [TOOL, "evaluate-map", KNOT, KNOT, f"{OUT}/short.map", "--truth", "a.vts", "b.vts"], 2,
         setup=[write("short.map", lines(range(5)))], stderr=r"has 5 lines for the 2080 source vertices"),
    Case("evaluate_vts_out_of_range",
         [TOOL, "evaluate-map", KNOT, KNOT, f"{OUT}/id.map", "--truth", f"{OUT}/bad.vts", f"{OUT}/bad.vts"], 2,
         setup=[write("id.map", lines(range(2080))), write("bad.vts", lines([1, 9999]))],
         stderr=r'bad.vts line 2: "9999" is not a vertex id \(a whole number from 1 to 2080\)'),
    Case("evaluate_vts_counts_differ",
         [TOOL, "evaluate-map", KNOT, KNOT, f"{OUT}/id.map", "--truth", f"{OUT}/two.vts", f"{OUT}/three.vts"], 2,
         setup=[write("id.map", lines(range(2080))), write("two.vts", lines([1, 2])),
                write("three.vts", lines([1, 2, 3]))],
         stderr=r"different numbers of points \(2, 3\)"),
    # The quality of the map and the choice among candidates, end to end: a mirror
    # image of the hand, re-indexed (an intrinsic isometry: the exact map, every
    # target vertex covered, no warning), and a jittered copy (near the exact map).
    Case("match_reflected_copy",
         [TOOL, "evaluate-map", HAND, f"{OUT}/mirror.off", f"{OUT}/mirror.map", "--truth", f"{OUT}/mirror.src.vts",
          f"{OUT}/mirror.tgt.vts"], 0,
         setup=[moved_copy("mirror", HAND, "--reflect"),
                tool("match", HAND, f"{OUT}/mirror.off", "-o", f"{OUT}/mirror.map", "--candidates",
                     f"{OUT}/mirror.csv", "--candidate-maps", f"{OUT}/mirror.cand", "--quiet",
                     stdout=r"^map quality: geodesic distortion [0-9.e-]+, coverage 1 .*, chosen among [0-9] "
                            r"candidates: signature\n$", stderr=EMPTY),
                file_matches("mirror.csv", "^" + CANDIDATES_HEADER + r'0,"signature",[^\n]*,1\n1,"no signature",'),
                same_files("mirror.cand0.txt", "mirror.map"), exists("mirror.cand1.txt")],
         stdout=r"map [^ ]*mirror.map: mean 0 symmetry-aware 0. within 0.05: 1 "),
    Case("match_jittered_copy",
         [TOOL, "evaluate-map", HAND, f"{OUT}/jitter.off", f"{OUT}/jitter.map", "--truth", f"{OUT}/jitter.src.vts",
          f"{OUT}/jitter.tgt.vts"], 0,
         setup=[moved_copy("jitter", HAND, "--jitter", "0.3"),
                tool("match", HAND, f"{OUT}/jitter.off", "-o", f"{OUT}/jitter.map", "--quiet",
                     stdout="^" + QUALITY + ", chosen among [0-9] candidates: [a-z ,]+\n$", stderr=EMPTY)],
         stdout=MOSTLY_WITHIN),
    # The candidates compared on 30 functions, the chosen one refined on to 120: still near the exact map.
    Case("match_candidate_basis_size",
         [TOOL, "evaluate-map", HAND, f"{OUT}/screen.off", f"{OUT}/screen.map", "--truth", f"{OUT}/screen.src.vts",
          f"{OUT}/screen.tgt.vts"], 0,
         setup=[moved_copy("screen", HAND, "--jitter", "0.3"),
                tool("match", HAND, f"{OUT}/screen.off", "-o", f"{OUT}/screen.map", "--quiet",
                     "--candidate-basis-size", "30", "--candidates", f"{OUT}/screen.csv",
                     stdout="^" + QUALITY + ", chosen among [0-9] candidates: [a-z ,]+\n$", stderr=EMPTY),
                file_matches("screen.csv", "^" + CANDIDATES_HEADER + r'0,"signature",')],
         stdout=MOSTLY_WITHIN),
    Case("match_bad_candidate_basis_size", [TOOL, "match", HAND, HAND, "-o", "x.map", "--candidate-basis-size", "10"],
         2, stderr=r"--candidate-basis-size 10 must be 0 or between the ZoomOut start \(20\) and --basis-size \(120\)"),
    Case("match_candidate_basis_size_without_zoomout",
         [TOOL, "match", HAND, HAND, "-o", "x.map", "--candidate-basis-size", "40", "--no-zoomout"], 2,
         stderr=r"--candidate-basis-size stops the candidates' ZoomOut: it needs ZoomOut"),
    # Two different shapes: no good map exists, and match says so (and still writes its map).
    Case("match_warns_of_a_failed_map", [TOOL, "match", HAND, ELEPHANT, "-o", f"{OUT}/wrong.map", "--quiet"], 0,
         stdout="^" + QUALITY, stderr=WARNING, writes=["wrong.map"]),
    Case("match_warning_threshold", [TOOL, "match", HAND, ELEPHANT, "-o", f"{OUT}/wrong.map", "--quiet",
                                     "--warn-distortion", "10"], 0, stderr=EMPTY),
    # One candidate with --single; the cache gives the same map and quality.
    Case("match_single_candidate",
         [TOOL, "match", HAND, f"{OUT}/single.off", "-o", f"{OUT}/again.map", "--single", "--cache", f"{OUT}/cache",
          "--candidates", f"{OUT}/again.csv"], 0,
         setup=[moved_copy("single", HAND),
                tool("match", HAND, f"{OUT}/single.off", "-o", f"{OUT}/single.map", "--single", "--cache",
                     f"{OUT}/cache", "--candidates", f"{OUT}/single.csv",
                     stdout=r"source: 1197 vertices, basis and descriptors and signatures in ")],
         stdout=r"source: 1197 vertices, from the cache in [^\n]*\n[\s\S]*" + QUALITY + r"\n",
         then=[line_count("single.csv", 1, skip=1), file_matches("single.csv", r'\n0,"as given",[^\n]*,1\n$'),
               same_files("single.map", "again.map"), same_files("single.csv", "again.csv")]),
    Case("match_candidates_unwritable",
         [TOOL, "match", HAND, HAND, "-o", f"{OUT}/never.map", "--candidates", f"{OUT}/no_such_folder/c.csv"], 2,
         stderr=r"cannot write .*no_such_folder/c.csv: its folder .* does not exist", leaves_no=["never.map"]),
    # A candidate map that cannot be written: found before the matching (no quality printed), no output left.
    Case("match_candidate_maps_unwritable",
         [TOOL, "match", HAND, HAND, "-o", f"{OUT}/never.map", "--candidates", f"{OUT}/never.csv", "--quiet",
          "--candidate-maps", f"{OUT}/no_such_folder/c", "--basis-size", "20", "--without-signature"], 2,
         stdout=EMPTY, stderr=r"cannot write .*no_such_folder/c0.txt", leaves_no=["never.map", "never.csv", "*.part*"]),
    Case("match_bad_warning_threshold", [TOOL, "match", HAND, HAND, "-o", "x.map", "--warn-distortion", "nan"], 2,
         stderr=r"--warn-distortion must be a finite number >= 0"),
]
