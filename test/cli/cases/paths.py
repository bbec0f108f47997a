# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The test files the rows name most, as placeholders that the runner expands."""
from cli_case import DATA, OUT, write

BAD = DATA + "/bad"
DIAGRAMS = DATA + "/diagrams"
LABELING = DATA + "/labeling"
ELEPHANT = DATA + "/elephant.off"
KNOT = DATA + "/knot.off"
LARGE = DATA + "/large_tetrahedron.off"
# Its faces are oriented inward; TETRA_OUTWARD is the same tetrahedron oriented outward.
TETRA = DATA + "/tetrahedron.off"
TETRA_OUTWARD = DATA + "/tetrahedron_outward.off"
TETRA_LABELS = LABELING + "/tetrahedron.labels"

# A text file that is no mesh, map, weights or labels file (a shell script), written by the step
# WRITE_SCRIPT into the case's folder.
SCRIPT = OUT + "/script.sh"
WRITE_SCRIPT = write("script.sh", "#!/bin/sh\n# a shell script\necho 'not a data file'\n")
