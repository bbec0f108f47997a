#!/usr/bin/python3
# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Writes the hand-made XGBoost models of the tests, next to this script:

  other_features.model           version 1, features "sdf,foo": a model of other
                                 features than toposig computes (its payload a
                                 one-leaf gbtree model of 2 features, which the
                                 payload check accepts);
  xgboost_typed_version_v2.model version 2, the 43 classical features: a
                                 payload the check accepts and XGBoost 1.7
                                 refuses (its "version" a typed array, where
                                 XGBoost writes an untyped one);
  truncated_xgboost_v2.model     the same model's first 300 bytes (a version 2
                                 file has no checksum to tell).

UBJSON as XGBoost writes it: big-endian, keys and strings with int64 lengths."""
import os
import struct

CLASSICAL = ("sdf,sdf_normalized," + ",".join("%s@%s" % (n, r) for r in ("0.010", "0.020", "0.050", "0.100")
             for n in ("k1", "k2", "mean_curvature", "gaussian_curvature")) + "," +
             ",".join("%s@%s" % (n, r) for r in ("0.020", "0.050", "0.100", "0.200", "0.400")
                      for n in ("pca_l2/l1", "pca_l3/l1", "pca_l3/sum")) + ",agd,agd/min," +
             ",".join("hks_%d" % i for i in range(8)))


def key(text):
    return b"L" + struct.pack(">q", len(text)) + text.encode()


def string(text):
    return b"S" + key(text)


def typed(marker, fmt, values):
    return b"[$" + marker + b"#L" + struct.pack(">q", len(values)) + b"".join(struct.pack(">" + fmt, v) for v in values)


def one_leaf_model(features, labels, typed_version):
    """A gbtree model of one tree, one leaf, with every key XGBoost 1.7 writes."""
    tree = (b"{" + key("base_weights") + typed(b"d", "f", [0.5]) +
            key("categories") + typed(b"l", "l", []) + key("categories_nodes") + typed(b"l", "l", []) +
            key("categories_segments") + typed(b"L", "q", []) + key("categories_sizes") + typed(b"L", "q", []) +
            key("default_left") + typed(b"U", "B", [0]) +
            key("id") + b"i\x00" + key("left_children") + typed(b"l", "l", [-1]) +
            key("loss_changes") + typed(b"d", "f", [0.0]) +
            key("parents") + typed(b"l", "l", [2147483647]) + key("right_children") + typed(b"l", "l", [-1]) +
            key("split_conditions") + typed(b"d", "f", [0.5]) + key("split_indices") + typed(b"l", "l", [0]) +
            key("split_type") + typed(b"U", "B", [0]) + key("sum_hessian") + typed(b"d", "f", [1.0]) +
            key("tree_param") + b"{" + key("num_feature") + string(str(features)) + key("num_nodes") + string("1") +
            b"}}")
    return (b"{" + key("learner") + b"{" + key("attributes") + b"{}" + key("feature_names") + b"[#L" +
            struct.pack(">q", 0) + key("gradient_booster") + b"{" + key("model") + b"{" +
            key("gbtree_model_param") + b"{" + key("num_parallel_tree") + string("1") + key("num_trees") +
            string("1") + b"}" + key("tree_info") + b"[#L" + struct.pack(">q", 1) + b"i\x00" +
            key("trees") + b"[" + tree + b"]}" + key("name") + string("gbtree") + b"}" +
            key("learner_model_param") + b"{" + key("base_score") + string("5E-1") + key("num_class") +
            string(str(labels)) + key("num_feature") + string(str(features)) + b"}" +
            key("objective") + b"{" + key("name") + string("multi:softprob") + key("softmax_multiclass_param") +
            b"{" + key("num_class") + string(str(labels)) + b"}}}" + key("version") +
            (typed(b"L", "q", [1, 7, 4]) if typed_version else b"[#L" + struct.pack(">q", 3) + b"i\x01i\x07i\x04") +
            b"}")


def write(name, header, payload):
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), name), "wb") as f:
        f.write(header.encode() + b"payload %d\n" % len(payload) + payload)


def main():
    write("other_features.model",
          "toposig-labeling-model 1\nclassifier xgboost\nlabels 2\nwith_signature 1\nwith_classical 1\n"
          "signature_dim 10\nfeatures 2 sdf,foo\nsmoothness 0\nneighbours 100\n",
          one_leaf_model(2, 2, False))
    version_2 = ("toposig-labeling-model 2\nclassifier xgboost\nlabels 2\nwith_signature 0\nwith_classical 1\n"
                 "with_hks 1\nsignature_dim 10\nfeatures 43 %s\nsmoothness 0\nneighbours 100\nknn_metric euclidean\n"
                 % CLASSICAL)
    write("xgboost_typed_version_v2.model", version_2, one_leaf_model(43, 2, True))
    write("truncated_xgboost_v2.model", version_2, one_leaf_model(43, 2, True)[:300])


if __name__ == "__main__":
    main()
