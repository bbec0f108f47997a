#!/usr/bin/python3
# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""usage: make_version_2_model.py MODEL OUT nan|key-length|child-index

Rewrites a model of `toposig train` (version 4) as a version 2 file, which has
no checksum, with one corruption that such an old file can hold and
`toposig label` must refuse:
  nan         (a kNN model) a NaN as the first value of its training data;
  key-length  (an XGBoost model) the length of the first key of its UBJSON
              document far beyond the end of the bytes (XGBoost 1.7's loader
              copies that many bytes: a crash);
  child-index (an XGBoost model) the left child of the root of the first tree
              set to 5 (XGBoost's predictor follows it out of the tree)."""
import sys


def main():
    source, target, corruption = sys.argv[1:4]
    data = open(source, "rb").read()
    head, separator, rest = data.partition(b"\npayload ")
    size_line, newline, payload = rest.partition(b"\n")
    lines = head.split(b"\n")
    classifier = {"nan": b"knn", "key-length": b"xgboost", "child-index": b"xgboost"}[corruption]
    if not lines[0].endswith(b" 4") or b"classifier " + classifier not in lines:
        sys.exit("not a version 4 %s model: %s" % (classifier.decode(), source))
    lines[0] = lines[0][:-1] + b"2"
    lines = [l for l in lines if not l.startswith((b"signature_values ", b"checksum "))]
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
    else:
        # '{', then the first key: 'L' and its length, 8 bytes big-endian.
        if payload[:2] != b"{L":
            sys.exit("the payload does not start with a key of int64 length: " + source)
        payload = payload[:2] + bytes([0, 0, 0, 1, 0, 0, 0, 7]) + payload[10:]
    open(target, "wb").write(b"\n".join(lines) + separator + size_line + newline + payload)


if __name__ == "__main__":
    main()
