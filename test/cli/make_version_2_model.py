#!/usr/bin/python3
# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""usage: make_version_2_model.py MODEL OUT nan|key-length|child-index|parent|categories|char-marker|layers

Rewrites a model of `toposig train` (version 6) as a version 2 file, which has
no checksum, with one corruption that such an old file can hold and
`toposig label` must refuse:
  nan         (a kNN model) a NaN as the first value of its training data;
  key-length  (an XGBoost model) the length of the first key of its UBJSON
              document far beyond the end of the bytes (XGBoost 1.7's loader
              copies that many bytes: a crash);
  child-index (an XGBoost model) the left child of the root of the first tree
              set to 5 (XGBoost's predictor follows it out of the tree);
  parent      (an XGBoost model) the parent of node 1 of the first tree of more
              than one node set to 2147483632 (XGBoost's loader follows it);
  categories  (an XGBoost model) the first tree's categories_nodes [] made [0]
              (XGBoost's loader then reads categories that are not there);
  char-marker (an XGBoost model) the first output group of tree_info written
              as a UBJSON char 'C' (XGBoost reads it signed, UBJSON unsigned);
  layers      (a forest model) its num_parallel_tree lowered by one, so that
              its trees are no longer whole layers of that many trees a label
              (XGBoost would group them otherwise than they were trained)."""
import sys


def main():
    if len(sys.argv) != 4 or sys.argv[3] not in ("nan", "key-length", "child-index", "parent", "categories",
                                                  "char-marker", "layers"):
        sys.exit(__doc__)
    source, target, corruption = sys.argv[1:4]
    data = open(source, "rb").read()
    head, separator, rest = data.partition(b"\npayload ")
    size_line, newline, payload = rest.partition(b"\n")
    lines = head.split(b"\n")
    classifier = {"nan": b"knn", "layers": b"forest"}.get(corruption, b"xgboost")
    if not lines[0].endswith(b" 6") or b"classifier " + classifier not in lines:
        sys.exit("not a version 6 %s model: %s" % (classifier.decode(), source))
    lines[0] = lines[0][:-1] + b"2"
    lines = [l for l in lines if not l.startswith((b"signature_values ", b"signature_radii ", b"feature_definitions ", b"checksum "))]
    if corruption == "nan":
        # The count and the columns (8 bytes each, little-endian), then the rows.
        payload = payload[:16] + bytes([0, 0, 0, 0, 0, 0, 0xF8, 0x7F]) + payload[24:]
    elif corruption == "child-index":
        # A typed array of int32 ('$l'), its count ('#L' and 8 bytes), then the values, big-endian.
        key = b"left_children[$l#L"
        at = payload.find(key)
        if at < 0:
            sys.exit("no left_children array of int32 in the payload: " + source)
        at += len(key) + 8
        payload = payload[:at] + bytes([0, 0, 0, 5]) + payload[at + 4:]
    elif corruption == "parent":
        key = b"parents[$l#L"
        at = payload.find(key)
        while at >= 0 and int.from_bytes(payload[at + len(key):at + len(key) + 8], "big") < 2:
            at = payload.find(key, at + 1)
        if at < 0:
            sys.exit("no tree of more than one node in the payload: " + source)
        at += len(key) + 8 + 4
        payload = payload[:at] + (2147483632).to_bytes(4, "big") + payload[at + 4:]
    elif corruption == "categories":
        key = b"categories_nodes[$l#L" + bytes(8)
        at = payload.find(key)
        if at < 0:
            sys.exit("no empty categories_nodes array of int32 in the payload: " + source)
        at += len(key) - 8
        payload = payload[:at] + (1).to_bytes(8, "big") + bytes(4) + payload[at + 8:]
    elif corruption == "char-marker":
        key = b"tree_info[#L"
        at = payload.find(key)
        if at < 0 or payload[at + len(key) + 8:at + len(key) + 9] != b"i":
            sys.exit("no tree_info array of int8 in the payload: " + source)
        at += len(key) + 8
        payload = payload[:at] + b"C" + payload[at + 1:]
    elif corruption == "layers":
        # A UBJSON string: 'S', 'L' and its length (8 bytes, big-endian), then the digits.
        key = b"num_parallel_treeSL"
        at = payload.find(key)
        if at < 0:
            sys.exit("no num_parallel_tree string in the payload: " + source)
        at += len(key)
        length = int.from_bytes(payload[at:at + 8], "big")
        digits = str(int(payload[at + 8:at + 8 + length]) - 1).encode()
        payload = payload[:at] + len(digits).to_bytes(8, "big") + digits + payload[at + 8 + length:]
    elif corruption == "key-length":
        # '{', then the first key: 'L' and its length, 8 bytes big-endian.
        if payload[:2] != b"{L":
            sys.exit("the payload does not start with a key of int64 length: " + source)
        payload = payload[:2] + bytes([0, 0, 0, 1, 0, 0, 0, 7]) + payload[10:]
    size_line = str(len(payload)).encode()
    open(target, "wb").write(b"\n".join(lines) + separator + size_line + newline + payload)


if __name__ == "__main__":
    main()
