# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The table `sanitized`: the hostile corpus and a few good runs through a toposig built with
AddressSanitizer and UndefinedBehaviorSanitizer (test/CMakeLists.txt builds it and sets the
sanitizers' options).  Every bad file must give a clear message and a failure with no sanitizer
report: a report aborts, which the runner counts as a death by a signal.  (The ctest names are
sanitized_NAME.)"""
from cli_case import DATA, TOOL, Case
from cases.mesh_files import BAD_FILES, REFUSED_BY_EXACT
from cases.paths import BAD, ELEPHANT

# A sanitized build runs several times slower.
TIMEOUT = 300

CASES = []
for name, file in BAD_FILES.items():
    CASES.append(Case("bad_" + name, [TOOL, "signatures", f"{BAD}/{file}", "--distance", "exact"],
                      REFUSED_BY_EXACT.get(name, 2), stderr=r"toposig signatures: ", timeout=TIMEOUT))
    if name != "zero_area_face":  # a valid mesh: info reports its defect
        CASES.append(Case("info_bad_" + name, [TOOL, "info", f"{BAD}/{file}"], 2, stderr=r"toposig info: ",
                          timeout=TIMEOUT))
CASES += [
    Case("signatures", [TOOL, "signatures", "--vertices", "0-99"], 0, stdout=r"^vertex,s0", timeout=TIMEOUT),
    Case("exact", [TOOL, "diagrams", f"{DATA}/sphere.off", "--distance", "exact", "--vertices", "0-3"], 0,
         stdout=r" inf\n$", timeout=TIMEOUT),
    Case("heat", [TOOL, "diagrams", f"{DATA}/sphere.off", "--distance", "heat", "--vertices", "0-3"], 0,
         stdout=r" inf\n$", timeout=TIMEOUT),
    Case("stability", [TOOL, "stability", "--vertices", "0-49"], 0, stdout=r"both ratios <= 1", timeout=TIMEOUT),
    Case("info", [TOOL, "info", ELEPHANT], 0, stdout=r"genus: 3", timeout=TIMEOUT),
    Case("one_vertex_info", [TOOL, "info", f"{DATA}/one_vertex.off"], 0, stdout=r"vertices: 1", timeout=TIMEOUT),
    Case("info_zero_area", [TOOL, "info", f"{BAD}/zero_area_face.off"], 0,
         stdout=r"degenerate faces: 1 \(zero-area triangles\)", timeout=TIMEOUT),
    Case("quads", [TOOL, "diagrams", f"{DATA}/torus_quad.off", "--vertices", "0-3"], 0, stdout=r" inf\n$",
         timeout=TIMEOUT),
]
