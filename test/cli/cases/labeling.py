# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Supervised labeling: toposig train, label, evaluate and features, and the model files."""
import off_mesh
from cli_case import (CLI, DATA, OUT, TOOL, Case, Step, change_byte, file_matches, lines, rewrite_lines, same_files,
                      script, tool, write)
from cases.paths import BAD, ELEPHANT, KNOT, LABELING, TETRA, TETRA_LABELS, TETRA_OUTWARD

# The fields that model versions before 6 did not record, newest first.
NEWER_FIELDS = ["feature_definitions ", "signature_radii ", "signature_values "]


def train_knn(model, *options):
    """A kNN model of the tetrahedron and its labels, the quick model of the model file cases."""
    return tool("train", "--output", f"{OUT}/{model}", "--classifier", "knn", *options, "--quiet", TETRA, TETRA_LABELS)


def label(model, labels, mesh=TETRA):
    """The arguments of `toposig label` of the mesh with the model, into the file `labels`."""
    return ["label", f"{OUT}/{model}", mesh, "--output", f"{OUT}/{labels}", "--quiet"]


def older_model_case(name, version, train_options=(), model_has=r""):
    """A model (whose text matches `model_has`) rewritten as the older `version`, without the
    fields that version did not record, labels as the model it was made from."""
    return Case(name, [TOOL, *label("v%d.model" % version, "v%d.lab" % version)], 0,
                setup=[train_knn("v6.model", *train_options), file_matches("v6.model", model_has),
                       tool(*label("v6.model", "v6.lab")),
                       rewrite_lines("v6.model", "v%d.model" % version, version=version,
                                     drop=NEWER_FIELDS[:6 - version])],
                then=[same_files("v6.lab", "v%d.lab" % version)])


def edited_model_case(name, stderr, drop=(), replace=()):
    """A kNN model with lines left out or changed: refused with the message `stderr`."""
    return Case(name, [TOOL, *label("edited.model", "never.lab")], 2, stderr=stderr,
                setup=[train_knn("edited.model"), rewrite_lines("edited.model", "edited.model", drop=drop,
                                                                replace=replace)])


def corrupt_model_case(name, stderr, corruption, mesh, *train_options):
    """A model trained on `mesh` and the tetrahedron's labels, rewritten as version 2 (no checksum)
    with the `corruption` of make_version_2_model.py, then labeled: refused with the message `stderr`."""
    return Case(name, [TOOL, *label("corrupt2.model", "never.lab", mesh=mesh)], 2, stderr=stderr,
                setup=[tool("train", "--output", f"{OUT}/corrupt.model", *train_options, "--quiet", mesh,
                            TETRA_LABELS),
                       script("make_version_2_model.py", f"{OUT}/corrupt.model", f"{OUT}/corrupt2.model", corruption)])


def face_labels_modulo(name, mesh, modulus):
    """Writes the labels `face index modulo modulus` of the faces of the OFF mesh, so that trees split."""
    def action(context):
        _, faces = off_mesh.read_off(context.expand(mesh))
        open(context.path(name), "w").write(lines(i % modulus for i in range(len(faces))))
    return Step("write %s: the face indices of %s modulo %d" % (name, mesh, modulus), action)


CASES = [
    Case("features_output_folder_checked_first", [TOOL, "features", TETRA, "-o", f"{OUT}/no_such_folder/f.npy"],
         2, stderr=r"cannot write " + OUT + r"/no_such_folder/f.npy: its folder " + OUT
                   + r"/no_such_folder does not exist\n$"),
    Case("label_model_directory", [TOOL, "label", DATA, TETRA, "--output", "x.lab"],
         2, stderr=r"cannot open model file " + DATA + r": it is a directory"),
    Case("train_help", [TOOL, "train", "--help"], 0, stdout=r"usage: toposig train"),
    Case("label_help", [TOOL, "label", "--help"], 0, stdout=r"usage: toposig label"),
    Case("evaluate_help", [TOOL, "evaluate", "--help"], 0, stdout=r"usage: toposig evaluate"),
    Case("features_help", [TOOL, "features", "--help"], 0, stdout=r"usage: toposig features"),
    Case("evaluate_itself", [TOOL, "evaluate", TETRA, TETRA_LABELS, "--truth", TETRA_LABELS],
         0, stdout=r"^faces 4\nsegments 2\naccuracy 1\nrand_index_error 0\n$"),
    Case("evaluate_seg", [TOOL, "evaluate", TETRA, TETRA_LABELS, "--seg", TETRA_LABELS, TETRA_LABELS],
         0, stdout=r"rand_index_error 0\nsegmentations 2\n$"),
    # A file before --seg is not a segmentation; the accuracy needs triangles.
    Case("evaluate_stray_argument", [TOOL, "evaluate", TETRA, TETRA_LABELS, TETRA_LABELS, "--seg", TETRA_LABELS],
         2, stderr=r'unexpected argument .*tetrahedron.labels" \(see --help\)'),
    Case("evaluate_seg_with_value", [TOOL, "evaluate", TETRA, TETRA_LABELS, f"--seg={LABELING}/tetrahedron.labels",
                                     TETRA_LABELS], 0, stdout=r"rand_index_error 0\nsegmentations 2\n$"),
    Case("evaluate_seg_empty", [TOOL, "evaluate", TETRA, TETRA_LABELS, "--seg", "--truth", TETRA_LABELS],
         2, stderr=r"--seg needs at least one segmentation file before --truth"),
    # Options a kNN model cannot use are refused before the features are computed.
    Case("label_knn_no_crf", [TOOL, "label", f"{LABELING}/tetrahedron_knn.model", TETRA, "--output", f"{OUT}/never.lab",
                              "--no-crf"],
         2, stderr=r"^toposig label: --no-crf is for the forest and xgboost classifiers: a knn model has no "
                   r"probabilities and no CRF\n$"),
    Case("features_signature_dim_without_signature", [TOOL, "features", TETRA, "--without-signature", "--signature-dim",
                                                      "5", "-o", f"{OUT}/never.npy"],
         2, stderr=r"--without-signature excludes --signature-dim"),
    Case("feature_names", [TOOL, "features", "--names"],
         0, stdout=r"^sdf\nsdf_normalized\nk1@0.010\n(.*\n)*sig_ecc_q\nsig_0_q\n(.*\n)*sig_9_q\n$"),
    Case("feature_names_hks", [TOOL, "features", "--names"],
         0, stdout=r"(.*\n)*agd/min\nhks_0\n(.*\n)*hks_7\nsig_ecc_q\n"),
    Case("feature_names_without_hks", [TOOL, "features", "--without-hks", "--names"],
         0, stdout=r"(.*\n)*agd/min\nsig_ecc_q\n"),
    Case("feature_names_raw", [TOOL, "features", "--signature-values", "raw", "--names"],
         0, stdout=r"(.*\n)*hks_7\nsig_ecc\nsig_0\n(.*\n)*sig_9\n$"),
    Case("feature_names_local", [TOOL, "features", "--signature-radii", "0.25,global", "--signature-dim", "4",
                                 "--names"],
         0, stdout=r"(.*\n)*hks_7\nsig@0.25_0_q\n(.*\n)*sig@0.25_3_q\nsig_ecc_q\nsig_0_q\n(.*\n)*sig_3_q\n$"),
    Case("features_local_radius_twice", [TOOL, "features", "--signature-radii", "0.5,global,.5", "--names"],
         2, stderr=r"--signature-radii .*: 0.5 is given twice"),
    Case("features_local_radius_zero", [TOOL, "features", "--signature-radii", "0", "--names"],
         2, stderr=r'--signature-radii \(global, or ball radii in \(0, 1000\] .*\): "0" is not global nor a number '
                   r"in that range"),
    Case("features_local_radius_huge", [TOOL, "features", "--signature-radii", "1.6e308", "--names"],
         2, stderr=r'--signature-radii .*: "1.6e308" is not global nor a number in that range'),
    Case("features_local_radius_blank", [TOOL, "features", "--signature-radii= 0.5", "--names"],
         2, stderr=r'--signature-radii .*: " 0.5" is not global nor a number in that range'),
    Case("features_local_radius_empty", [TOOL, "features", "--signature-radii", "0.5,", "--names"],
         2, stderr=r'--signature-radii .*: an empty item in "0.5,"'),
    Case("features_local_radius_empty_first", [TOOL, "features", "--signature-radii", ",0.5", "--names"],
         2, stderr=r'--signature-radii .*: an empty item in ",0.5"'),
    Case("features_local_without_signature", [TOOL, "features", "--signature-radii", "0.5", "--without-signature",
                                              "--names"],
         2, stderr=r"--without-signature excludes --signature-radii"),
    Case("features_bad_signature_values", [TOOL, "features", "--signature-values", "log", "--names"],
         2, stderr=r'--signature-values must be quantiles or raw, not "log"'),
    Case("train_signature_values_without_signature", [TOOL, "train", "--output", "x.model", "--without-signature",
                                                      "--signature-values", "raw", TETRA, TETRA_LABELS],
         2, stderr=r"--without-signature excludes --signature-values"),
    Case("features_hks_small_mesh", [TOOL, "features", TETRA_OUTWARD, "-o", f"{OUT}/tetrahedron_features.npy"],
         0, stderr=r"4 faces, 54 features"),
    Case("features_hks_degenerate", [TOOL, "features", f"{BAD}/zero_area_face.off", "-o", f"{OUT}/never.npy"],
         1, stderr=r"zero_area_face.off: no heat kernel signature \(.*\): a degenerate mesh\? \(--without-hks leaves "
                   r"it out\)"),
    # tetrahedron.off has its faces oriented inward: the shape diameter function's
    # rays, cast against the normals, meet nothing (CGAL then gives DBL_MAX).
    Case("features_inward_mesh", [TOOL, "features", TETRA, "-o", f"{OUT}/never.npy"],
         1, stderr=r"tetrahedron.off: no ray of the shape diameter function met the mesh: faces oriented inward"),
    Case("evaluate_nothing_to_compare", [TOOL, "evaluate", TETRA, TETRA_LABELS],
         2, stderr=r"give --truth LABELS or --seg"),
    Case("labels_too_few", [TOOL, "evaluate", TETRA, f"{LABELING}/too_few.labels", "--truth", TETRA_LABELS],
         2, stderr=r"too_few.labels: 2 labels for a mesh of 4 faces"),
    Case("labels_not_a_number", [TOOL, "evaluate", TETRA, f"{LABELING}/not_a_number.labels", "--truth", TETRA_LABELS],
         2, stderr=r'not_a_number.labels line 3: "x" is not a label \(a whole number from 0 to'),
    Case("labels_negative", [TOOL, "train", "--output", f"{OUT}/never.model", TETRA, f"{LABELING}/negative.labels"],
         2, stderr=r'line 2: "-1" is not a label'),
    Case("train_odd_arguments", [TOOL, "train", "--output", "x.model", TETRA], 2, stderr=r"give pairs of MESH LABELS"),
    Case("train_no_output", [TOOL, "train", TETRA, TETRA_LABELS], 2, stderr=r"--output is required"),
    Case("train_output_twice", [TOOL, "train", "--output", "x.model", "-o", "y.model", TETRA, TETRA_LABELS],
         2, stderr=r"option --output given more than once"),
    Case("train_bad_classifier", [TOOL, "train", "--output", "x.model", "--classifier", "svm", TETRA, TETRA_LABELS],
         2, stderr=r'--classifier must be forest, xgboost or knn, not "svm"'),
    Case("train_bad_knn_metric", [TOOL, "train", "--output", "x.model", "--classifier", "knn", "--knn-metric",
                                  "manhattan", TETRA, TETRA_LABELS],
         2, stderr=r'--knn-metric must be chebyshev or euclidean, not "manhattan"'),
    Case("train_knn_metric_without_knn", [TOOL, "train", "--output", "x.model", "--knn-metric", "euclidean", TETRA,
                                          TETRA_LABELS], 2, stderr=r"--knn-metric is for --classifier knn"),
    Case("train_knn--rounds", [TOOL, "train", "--output", "x.model", "--classifier", "knn", "--rounds", "5", TETRA,
                               TETRA_LABELS], 2, stderr=r"--rounds is for --classifier xgboost"),
    Case("train_knn--without-hks", [TOOL, "train", "--output", "x.model", "--classifier", "knn", "--without-hks", TETRA,
                                    TETRA_LABELS], 2, stderr=r"--without-hks is for --classifier forest or xgboost"),
    Case("train_forest_rounds", [TOOL, "train", "--output", "x.model", "--classifier", "forest", "--rounds", "5", TETRA,
                                 TETRA_LABELS],
         2, stderr=r"--rounds is for --classifier xgboost \(boosting rounds: the default forest takes --trees\)"),
    # The forest is the default classifier: --rounds alone is refused as with it.
    Case("train_default_rounds", [TOOL, "train", "--output", "x.model", "--rounds", "5", TETRA, TETRA_LABELS],
         2, stderr=r"--rounds is for --classifier xgboost \(boosting rounds: the default forest takes --trees\)"),
    Case("train_trees_without_forest", [TOOL, "train", "--output", "x.model", "--classifier", "xgboost", "--trees", "5",
                                        TETRA, TETRA_LABELS],
         2, stderr=r"--trees is for --classifier forest \(the default\)"),
    Case("train_forest_no_trees", [TOOL, "train", "--output", "x.model", "--classifier", "forest", "--trees", "0",
                                   TETRA, TETRA_LABELS],
         2, stderr=r'--trees must be between 1 and 10000, not "0"'),
    Case("label_not_a_model", [TOOL, "label", f"{LABELING}/not_a_model.model", TETRA, "--output", f"{OUT}/never.lab"],
         2, stderr=r"not a toposig labeling model"),
    Case("label_unknown_classifier", [TOOL, "label", f"{LABELING}/unknown_classifier.model", TETRA, "--output",
                                      f"{OUT}/never.lab"], 2, stderr=r'unknown classifier "svm"'),
    Case("label_model_mismatch", [TOOL, "label", f"{LABELING}/other_features.model", TETRA, "--output",
                                  f"{OUT}/never.lab"], 2, stderr=r"the model was trained on other features"),
    Case("label_truncated_model", [TOOL, "label", f"{LABELING}/truncated.model", TETRA, "--output", f"{OUT}/never.lab"],
         2, stderr=r"model file truncated"),
    Case("label_no_output", [TOOL, "label", f"{LABELING}/other_features.model", TETRA],
         2, stderr=r"--output is required"),
    Case("label_output_twice", [TOOL, "label", f"{LABELING}/other_features.model", TETRA, "--output", "x.lab", "-o",
                                "y.lab"], 2, stderr=r"option --output given more than once"),
    Case("train_smoothness_list", [TOOL, "train", "--output", "x.model", "--smoothness", "1,2", TETRA, TETRA_LABELS],
         2, stderr=r'--smoothness must be a finite number >= 0, not "1,2"'),
    Case("train_grid_one_shape", [TOOL, "train", "--output", "x.model", "--smoothness-grid", "0,1", TETRA,
                                  TETRA_LABELS], 2, stderr=r"--smoothness-grid needs two training shapes or more"),
    Case("train_segmentations_missing", [TOOL, "train", "--output", "x.model", "--segmentations", LABELING, TETRA,
                                         TETRA_LABELS, TETRA, TETRA_LABELS],
         2, stderr=r"--segmentations [^ ]*labeling: no tetrahedron.seg nor tetrahedron_\*.seg for "),
    Case("train_segmentations_not_a_folder", [TOOL, "train", "--output", "x.model", "--segmentations", TETRA_LABELS,
                                              TETRA, TETRA_LABELS, TETRA, TETRA_LABELS],
         2, stderr=r"--segmentations [^ ]*tetrahedron.labels: not a folder"),
    Case("train_segmentations_with_smoothness", [TOOL, "train", "--output", "x.model", "--smoothness", "1",
                                                 "--segmentations", LABELING, TETRA, TETRA_LABELS, TETRA, TETRA_LABELS],
         2, stderr=r"--smoothness excludes --segmentations"),
    Case("train_segmentations_knn", [TOOL, "train", "--output", "x.model", "--classifier", "knn", "--segmentations",
                                     LABELING, TETRA, TETRA_LABELS],
         2, stderr=r"the knn classifier has no CRF smoothness"),
    # A model that passes these checks but that XGBoost refuses (its version a typed
    # array, XGBoost wants an untyped one): XGBoost's own message, without its stack trace.
    Case("label_ubjson_not_xgboost", [TOOL, "label", f"{LABELING}/xgboost_typed_version_v2.model", TETRA_OUTWARD,
                                      "--output", f"{OUT}/never.lab", "--quiet"],
         2, stderr=r"XGBoost loading the model: (?![\s\S]*Stack trace)"),
    Case("label_truncated_ubjson", [TOOL, "label", f"{LABELING}/truncated_xgboost_v2.model", TETRA_OUTWARD, "--output",
                                    f"{OUT}/never.lab", "--quiet"],
         2, stderr=r"corrupt model file \(its XGBoost payload is not well-formed UBJSON: the bytes end inside a key "
                   r"length at byte 294\)"),
    Case("features_signature_dim", [TOOL, "features", TETRA, "--signature-dim", "21"],
         2, stderr=r"--signature-dim must be between 1 and 20"),
    Case("train_smoothness_grid_twice", [TOOL, "train", "--output", "x.model", "--smoothness-grid", "0,0.0", TETRA,
                                         TETRA_LABELS], 2, stderr=r"--smoothness-grid lists 0.0 twice"),
    # End to end on a small carried mesh (see the script): train, label, evaluate, for each classifier.
    Case("labeling_end_to_end", ["bash", f"{CLI}/labeling_end_to_end.sh", TOOL, ELEPHANT, f"{OUT}/labeling"], 0,
         stdout=r"accuracy 0\.9[0-9]* rand_index_error 0\.[0-9e-]+\nwithout hks accuracy 0\.9[0-9]*\n"
                r"segmentations accuracy 0\.9[0-9]*\nknn accuracy [0-9.]+\nboosting accuracy 0\.9[0-9]*\n"
                r"local accuracy 0\.9[0-9]*\nlocal model checks passed\n$",
         timeout=300),
    Case("evaluate_seg_too_short", [TOOL, "evaluate", TETRA, TETRA_LABELS, "--seg", f"{OUT}/short.seg"], 2,
         setup=[write("short.seg", "0\n1\n")],
         stderr=r"short.seg: 2 segment ids for a mesh of 4 faces \(one segment id per face"),
    Case("evaluate_quad_mesh",
         [TOOL, "evaluate", f"{DATA}/torus_quad.off", f"{OUT}/quad.labels", "--truth", f"{OUT}/quad.labels"], 1,
         setup=[write("quad.labels", lines(range(1, 26)))],
         stderr=r"invalid input: .*torus_quad.off: evaluate needs a triangle mesh"),
    # The default signature columns against their definition, recomputed by numpy
    # from the raw ones and the face areas (the other columns must not change).
    Case("features_signature_quantiles", [TOOL, "features", ELEPHANT, "--without-hks", "--signature-values", "raw",
                                          "--cache", f"{OUT}/q.cache", "--quiet", "-o", f"{OUT}/q.raw.npy"], 0,
         setup=[tool("features", ELEPHANT, "--without-hks", "--cache", f"{OUT}/q.cache", "--quiet", "-o",
                     f"{OUT}/q.npy")],
         then=[script("check_signature_quantiles.py", ELEPHANT, f"{OUT}/q.npy", f"{OUT}/q.raw.npy", "11",
                       prints=r"^quantiles as defined\n$")]),
    # Local signatures: the columns by definition (brute force from toposig
    # diagrams), their names, and the refused lists of radii.
    # The second features run reads the radius 0.5 from the cache of the first and
    # computes 0.25 alone: the check covers the cache and a partial miss.
    Case("features_local_signatures", [TOOL, "features", ELEPHANT, "--without-hks", "--signature-values", "raw",
                                       "--signature-radii", "0.25,global,0.5", "--cache", f"{OUT}/local_cache",
                                       "-o", f"{OUT}/elephant_local.npy"], 0,
         setup=[tool("diagrams", ELEPHANT, "--quiet", "-o", f"{OUT}/elephant_diagrams.txt"),
                tool("features", ELEPHANT, "--without-hks", "--signature-values", "raw", "--signature-radii", "0.5",
                     "--cache", f"{OUT}/local_cache", "--quiet")],
         stderr=r"^(?![\s\S]*r = 0\.5\))[\s\S]*local vertex signatures \(r = 0\.25\)",
         then=[script("check_face_signatures.py", ELEPHANT, f"{OUT}/elephant_diagrams.txt",
                       f"{OUT}/elephant_local.npy", "0.25,global,0.5", "10", prints=r"^consistent\n$")]),
    Case("features_local_signature_quantiles",
         [TOOL, "features", ELEPHANT, "--without-hks", "--signature-radii", "0.5,global", "--signature-values", "raw",
          "--cache", f"{OUT}/lq.cache", "--quiet", "-o", f"{OUT}/lq.raw.npy"], 0,
         setup=[tool("features", ELEPHANT, "--without-hks", "--signature-radii", "0.5,global", "--cache",
                     f"{OUT}/lq.cache", "--quiet", "-o", f"{OUT}/lq.npy")],
         then=[script("check_signature_quantiles.py", ELEPHANT, f"{OUT}/lq.npy", f"{OUT}/lq.raw.npy", "21",
                       prints=r"^quantiles as defined\n$")]),
    # Control bytes quoted from a file are escaped: a NUL would end the message.
    Case("labels_control_bytes_escaped", [TOOL, "evaluate", TETRA, f"{OUT}/nul.labels", "--truth", TETRA_LABELS], 2,
         setup=[write("nul.labels", b"0\n1\x002\n0\n0\n")],
         stderr=r'nul.labels line 2: "1\\x002" is not a label \(a whole number'),
    Case("labels_one_label_message", [TOOL, "evaluate", TETRA, f"{OUT}/one.labels", "--truth", TETRA_LABELS], 2,
         setup=[write("one.labels", "0\n")], stderr=r"one.labels: 1 label for a mesh of 4 faces \("),
    Case("train_quads", [TOOL, "train", "--output", f"{OUT}/never.model", f"{DATA}/torus_quad.off", f"{OUT}/quads.lab"],
         1, setup=[write("quads.lab", lines([0] * 25))], stderr=r"invalid input: .*the face features need a triangle mesh"),
    # --vertex-signatures: signatures of another shape, other options or another backend are refused.
    Case("features_bad_vertex_signatures",
         [TOOL, "features", TETRA_OUTWARD, "--vertex-signatures", f"{OUT}/tetra2.npy"], 2,
         setup=[tool("signatures", TETRA, "--dim", "2", "-o", f"{OUT}/tetra2.npy")],
         stderr=r"shape \(4, 2\) where the vertex signatures .* have \(4, 21\)"),
    Case("features_vertex_signatures_without_ecc",
         [TOOL, "features", KNOT, "--without-hks", "--quiet", "--vertex-signatures", f"{OUT}/knot_noecc.npy"], 2,
         setup=[tool("signatures", KNOT, "--dim", "21", "--no-log", "--quiet", "-o", f"{OUT}/knot_noecc.npy")],
         stderr=r"a pair term is above half the eccentricity"),
    Case("features_vertex_signatures_log",
         [TOOL, "features", f"{DATA}/bunny.off", "--without-hks", "--quiet", "--vertex-signatures",
          f"{OUT}/bunny_log.npy"], 2,
         setup=[tool("signatures", f"{DATA}/bunny.off", "--dim", "21", "--ecc", "--quiet", "-o",
                     f"{OUT}/bunny_log.npy")],
         stderr=r"at vertex 0, column 0 is [0-9.e+-]+ where its Dijkstra signature has [0-9.e+-]+: of other distances "
                r"\(--distance\), log-scaled, or not of"),
    Case("features_vertex_signatures_heat",
         [TOOL, "features", f"{DATA}/bunny.off", "--without-hks", "--quiet", "--vertex-signatures",
          f"{OUT}/bunny_heat.npy"], 2,
         setup=[tool("signatures", f"{DATA}/bunny.off", "--dim", "21", "--ecc", "--no-log", "--distance", "heat",
                     "--quiet", "-o", f"{OUT}/bunny_heat.npy")],
         stderr=r"at vertex 0, column [0-9]+ is [0-9.e+-]+ where its Dijkstra signature has"),
    Case("features_vertex_signatures_two_components",
         [TOOL, "features", f"{DATA}/two_tetrahedra.off", "--without-hks", "--vertex-signatures", f"{OUT}/two.npy",
          "-o", f"{OUT}/two_features.npy"], 0,
         setup=[tool("signatures", f"{DATA}/two_tetrahedra.off", "--dim", "21", "--ecc", "--no-log", "-o",
                     f"{OUT}/two.npy")],
         stderr=r"8 faces, 46 features", writes=["two_features.npy"]),
    Case("train_label_too_large", [TOOL, "train", "--output", f"{OUT}/never.model", TETRA, f"{OUT}/big.labels"], 2,
         setup=[write("big.labels", "0\n1\n0\n5000\n")],
         stderr=r'big.labels line 4: "5000" is not a label \(a whole number from 0 to 1023\)'),
    # One byte of a model's payload changed: refused by its checksum, before the classifier reads it.
    Case("label_corrupt_model", [TOOL, *label("corrupt.model", "never.lab")], 2,
         setup=[train_knn("corrupt.model"), change_byte("corrupt.model", from_end=9)],
         stderr=r"corrupt model file \(its payload does not match its checksum\)"),
    # kNN data holding a NaN: refused, not a silently wrong neighbour.
    corrupt_model_case("label_version_2_model_nan",
                       r"the model's kNN data has a non-finite value \(training face 0, feature 0\)",
                       "nan", TETRA, "--classifier", "knn", "--signature-values", "raw"),
    # UBJSON announcing a key longer than the bytes: refused before XGBoost's
    # loader, which would read past them.
    corrupt_model_case("label_version_2_model_key_length",
                       r"corrupt model file \(its XGBoost payload is not well-formed UBJSON: a key length of "
                       r"4294967303 with [0-9]+ bytes left at byte 10\)",
                       "key-length", TETRA_OUTWARD, "--classifier", "xgboost", "--without-signature"),
    # The first tree with a child out of range: refused before XGBoost's
    # predictor, which would follow it.
    corrupt_model_case("label_version_2_model_child_index",
                       r"corrupt model file \(its XGBoost payload is not a model XGBoost can use: tree 0, node 0: "
                       r"a child index of 5 for 1 nodes\)",
                       "child-index", TETRA_OUTWARD, "--classifier", "xgboost", "--without-signature"),
    # A forest whose trees are not whole layers of num_parallel_tree trees a label.
    corrupt_model_case("label_version_2_model_layers",
                       r"corrupt model file \(its XGBoost payload is not a model XGBoost can use: 60 trees are not "
                       r"whole layers of num_parallel_tree \(29\) trees for each of 2 labels\)",
                       "layers", TETRA_OUTWARD, "--trees", "30", "--without-signature"),
    # Version 2 copies of a boosted model of elephant.off (labels: face index modulo 3, so that
    # the trees split), corrupted where XGBoost 1.7 trusts the model (a parent, the categories,
    # a char marker read signed): each refused by name (XGBoost would crash on the first two,
    # write out of its output on the third).
    Case("label_version_2_models_corrupt_trees", [TOOL, *label("parent.model", "never.lab", mesh=ELEPHANT)], 2,
         setup=[face_labels_modulo("modulo.lab", ELEPHANT, 3),
                tool("train", "--output", f"{OUT}/xgboost.model", "--classifier", "xgboost", "--without-signature",
                     "--rounds", "2", "--samples-per-shape", "1000", "--quiet", ELEPHANT, f"{OUT}/modulo.lab")]
               + [script("make_version_2_model.py", f"{OUT}/xgboost.model", f"{OUT}/{corruption}.model", corruption)
                  for corruption in ("parent", "categories", "char-marker")],
         stderr=r"tree 0, node 1: its parent is 2147483632, not the node 0 whose child it is\)\n",
         then=[tool(*label("categories.model", "never.lab", mesh=ELEPHANT), status=2,
                    stderr=r"tree 0: categories_nodes is not empty"),
               tool(*label("char-marker.model", "never.lab", mesh=ELEPHANT), status=2,
                    stderr=r"not well-formed UBJSON: a marker XGBoost does not read \('C'\) at byte [0-9]+\)\n")]),
    # A model of version 3 (before the signature values were recorded: raw ones) is
    # read as raw: its feature names then match those `label` computes.
    older_model_case("label_version_3_model", 3, ["--signature-values", "raw"]),
    # A model of version 4 (before the signature radii were recorded: the global
    # signature alone) labels as the same model of version 6.
    older_model_case("label_version_4_model", 4, model_has=r"(?m)^signature_radii global$"),
    # Version 6 records the definitions of the features: a model of features
    # defined otherwise is refused; a version 5 file, which does not record them, is read.
    edited_model_case("label_model_of_other_feature_definitions",
                      r"a model of features defined otherwise \(old-vertex-signatures-v1:[^)]*\) than this toposig "
                      r"computes \(vertex-signatures-v1:[^)]*\): train it again",
                      replace=[("feature_definitions ", "feature_definitions old-")]),
    older_model_case("label_version_5_model", 5),
    edited_model_case("label_model_without_signature_radii",
                      r'malformed model file \(expected the field "signature_radii"\)', drop=["signature_radii "]),
    edited_model_case("label_model_without_signature_values",
                      r'malformed model file \(expected the field "signature_values"\)', drop=["signature_values "]),
    edited_model_case("label_bad_signature_values",
                      r'malformed model file \(signature_values "linear", not quantiles or raw\)',
                      replace=[("signature_values quantiles", "signature_values linear")]),
    # Without the signature the model says so ("none"), and labels with it.
    Case("train_without_signature_values_none",
         [TOOL, "train", "--output", f"{OUT}/none.model", "--without-signature", "--quiet", TETRA_OUTWARD,
          TETRA_LABELS], 0, then=[file_matches("none.model", r"(?m)^signature_values none$"),
                  tool(*label("none.model", "none.lab", mesh=TETRA_OUTWARD))]),
]
