# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The tables of CLI cases, by name: `cli` (the ctest tests cli_NAME), split by command into the
modules of this folder, and `sanitized` (sanitized_NAME).  A case is one row: see cli_case.Case."""
from cases import checkpoint, diagrams, general, labeling, matching, mesh_files, render, sanitized, signatures, view

TABLES = {
    "cli": (general.CASES + signatures.CASES + diagrams.CASES + mesh_files.CASES + labeling.CASES + matching.CASES
            + render.CASES + view.CASES + checkpoint.CASES),
    "sanitized": sanitized.CASES,
}

for table, cases in TABLES.items():
    names = [case.name for case in cases]
    duplicates = sorted({name for name in names if names.count(name) > 1})
    assert not duplicates, "table %s: names used twice: %s" % (table, duplicates)
