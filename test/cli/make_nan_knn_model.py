#!/usr/bin/python3
# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""usage: make_nan_knn_model.py MODEL OUT

Rewrites a kNN model of `toposig train` (version 4) as a version 2 file, which
has no checksum, with a NaN as the first value of its training data: what a
corrupt old model can hold, and `toposig label` must refuse."""
import sys


def main():
    source, target = sys.argv[1], sys.argv[2]
    data = open(source, "rb").read()
    head, separator, rest = data.partition(b"\npayload ")
    size_line, newline, payload = rest.partition(b"\n")
    lines = head.split(b"\n")
    if not lines[0].endswith(b" 4") or b"classifier knn" not in lines:
        sys.exit("not a version 4 kNN model: " + source)
    lines[0] = lines[0][:-1] + b"2"
    lines = [l for l in lines if not l.startswith((b"signature_values ", b"checksum "))]
    # The payload: the count and the columns (8 bytes each, little-endian), then the rows.
    payload = payload[:16] + bytes([0, 0, 0, 0, 0, 0, 0xF8, 0x7F]) + payload[24:]
    open(target, "wb").write(b"\n".join(lines) + separator + size_line + newline + payload)


if __name__ == "__main__":
    main()
