// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// libFuzzer target for toposig's readers of everything that is not a mesh:
// labeling models (the checks of the XGBoost payload, the kNN training set),
// per-face label and segmentation files, vertex index files, persistence
// diagrams (then their signature vector and a bottleneck distance) and NPY
// arrays (the feature cache, imported vertex signatures).  Any input must give
// a value or a Usage_error; never a crash, a sanitizer report or a hang.  The
// first byte picks the reader, the rest is the file.  XGBoost itself is not
// run (it is not built with the sanitizers): what reaches it is what
// `internal::xgboost_model_problem()` accepts.

#include "Array_io.h"
#include "Text_input.h"
#include "Diagram_io.h"
#include "Label_files.h"
#include "fuzz_input_file.h"

#include <CGAL/Topological_signatures_3/bottleneck_distance.h>
#include <CGAL/Topological_signatures_3/parameters.h>
#include <CGAL/Topological_signatures_3/signature_vector.h>

#include <cstdint>
#include <cstdio>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

void read_as(int reader, const std::string& path)
{
  namespace TS = CGAL::Topological_signatures_3;
  switch (reader) {
  case 0: // a kNN payload is unpacked and checked by read_model() itself
    toposig::read_model(path);
    break;
  case 1:
    toposig::read_face_labels(path, 4);
    break;
  case 2:
    toposig::read_index_file(path, 1000);
    break;
  case 3: {
    const TS::Persistence_diagram diagram = toposig::read_diagram(path);
    // Without the log scaling: its domain (coordinates above -1) is a
    // documented precondition, not something the reader checks.
    std::vector<double> signature;
    TS::signature_vector(diagram, std::back_inserter(signature), TS::parameters::use_log_scaling(false));
    const TS::Persistence_diagram rest(diagram.begin() + (diagram.empty() ? 0 : 1), diagram.end());
    TS::bottleneck_distance(diagram, rest);
    break;
  }
  default: {
    std::size_t rows = 0, columns = 0;
    toposig::read_npy_matrix(path, rows, columns);
  }
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0) return 0;
  const std::string path = write_fuzz_input("toposig_fuzz_text", "", data + 1, size - 1);
  if (path.empty()) return 0;
  try {
    read_as(data[0] % 5, path);
  } catch (const toposig::Usage_error&) {
  }
  std::remove(path.c_str());
  return 0;
}
