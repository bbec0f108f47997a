// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Face_features.h"

#include "Text_input.h"

#include <CGAL/Topological_signatures_3/Shape_matching/Laplace_beltrami_basis.h>
#include <CGAL/Topological_signatures_3/Shape_matching/spectral_descriptors.h>
#include <CGAL/Topological_signatures_3/Segmentation/internal/vertex_mean_on_face.h>

#include <algorithm>
#include <cmath>
#include <exception>

#include <stdexcept>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

std::vector<double> face_heat_kernel_signatures(const Mesh& mesh, const std::string& path, double area)
{
  const std::size_t nf = mesh.number_of_faces(), nv = mesh.number_of_vertices();
  const std::size_t columns = static_cast<std::size_t>(hks_times);
  // Scaled to unit area: the descriptor is then scale-invariant (its times are
  // set by the spectrum, as in the matching module).
  const Mesh scaled = TS::scaled_copy(mesh, 1 / std::sqrt(area));
  Eigen::MatrixXd hks;
  try {
    // The basis is at most the vertices with mass, less one.
    const TS::Laplace_beltrami_operator op = TS::cotangent_laplacian(scaled);
    const std::size_t with_mass = nv - op.massless_vertices.size();
    const TS::Laplace_beltrami_basis basis =
        TS::laplace_beltrami_basis(op, std::min(hks_basis_size, with_mass > 0 ? with_mass - 1 : 0));
    hks = TS::heat_kernel_signatures(basis, hks_times);
  } catch (const std::invalid_argument& e) {
    // The mesh refused (exit status 1, as every computation that refuses its
    // input); a solver failure stays an error; out of memory passes through.
    throw std::invalid_argument(path + ": no heat kernel signature (" + e.what() +
                                "): a degenerate mesh? (--without-hks leaves it out)");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": no heat kernel signature (" + e.what() + "; --without-hks leaves it out)");
  }
  std::vector<double> result(nf * columns, 0.);
  for (auto f : scaled.faces())
    TS::internal::vertex_mean_on_face(
        scaled, f, columns, [&](Mesh::Vertex_index v) { return hks.row(static_cast<Eigen::Index>(v)); },
        &result[static_cast<std::size_t>(f) * columns]);
  return result;
}

} // namespace toposig
