# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
#
# usage: check_arrays.py npy FILE.npy FILE.csv ROWS COLUMNS [FILE.vertices.txt]
#        check_arrays.py ply FILE.ply FILE.csv VERTICES
# Checks toposig's NPY or PLY output against its CSV output of the same run:
# numpy reads the NPY with the announced shape and the CSV's values; the PLY
# header is parsed by hand and the base vertices' s columns equal the CSV's,
# every other vertex has NaN.  Prints "consistent" when all holds.
import sys

import numpy

mode, path, csv = sys.argv[1], sys.argv[2], sys.argv[3]
table = numpy.loadtxt(csv, skiprows=1, delimiter=',', ndmin=2)
ids, values = table[:, 0].astype(int), table[:, 1:]

if mode == 'npy':
    a = numpy.load(path)
    assert a.dtype == numpy.dtype('<f8'), a.dtype
    assert a.shape == (int(sys.argv[4]), int(sys.argv[5])), a.shape
    assert numpy.array_equal(a, values), abs(a - values).max()
    if len(sys.argv) > 6:
        assert numpy.array_equal(numpy.loadtxt(sys.argv[6], dtype=int, ndmin=1), ids)
else:
    data = open(path, 'rb').read()
    end = data.index(b'end_header\n') + len(b'end_header\n')
    header = data[:end].decode('ascii').split('\n')
    assert header[1] == 'format binary_little_endian 1.0', header[1]
    vertex_count, fields = None, []
    for line in header:
        words = line.split()
        if words[:2] == ['element', 'vertex']:
            vertex_count = int(words[2])
        elif words[:1] == ['element']:
            break
        elif words[:1] == ['property'] and vertex_count is not None:
            fields.append((words[2], {'double': '<f8', 'uchar': 'u1'}[words[1]]))
    assert vertex_count == int(sys.argv[4]), vertex_count
    vertices = numpy.frombuffer(data, dtype=numpy.dtype(fields), count=vertex_count, offset=end)
    columns = [name for name, _ in fields if name.startswith('s')]
    assert len(columns) == values.shape[1], columns
    s = numpy.stack([vertices[c] for c in columns], axis=1)
    assert numpy.array_equal(s[ids], values), abs(s[ids] - values).max()
    others = numpy.setdiff1d(numpy.arange(vertex_count), ids)
    assert numpy.isnan(s[others]).all()
    assert (vertices['red'][others] == 128).all()
print('consistent')
