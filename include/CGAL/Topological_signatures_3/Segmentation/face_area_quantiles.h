// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_AREA_QUANTILES_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_AREA_QUANTILES_H

/// \file face_area_quantiles.h
/// Per-mesh quantiles of face vectors, weighted by area: what a supervised
/// labeler compares across shapes when the raw values do not carry over from
/// one shape to another (the signature of a bird's head relative to its
/// body differs more between birds than between the parts of one bird).

#include <CGAL/Topological_signatures_3/parameters.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Segmentation
/// Replaces each component of the vector of every face by its area quantile
/// on the mesh: the area of the faces where that component is smaller, plus
/// half the area of those where it is equal, divided by the area of the mesh
/// (a value in [0, 1]; a constant component becomes 0.5 everywhere).  Equal
/// means bit-identical: two face values that differ in their last bit (the
/// means of the same vertex values summed in another order) are ordered.
///
/// The result does not change under any increasing transformation of a
/// component (scaling of the mesh, the `log(1 + t)` scaling of a signature)
/// nor under a refinement of the faces that keeps the values on the surface:
/// it weighs the surface, not the face count.  It is not a Lipschitz function
/// of the diagrams: the stability bound of the signature does not carry over.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles.
/// \tparam FaceVectorMap a model of `ReadWritePropertyMap` with
///         `boost::graph_traits<TriangleMesh>::face_descriptor` as key type and
///         `std::vector<double>` as value type, all vectors of the same length
///         (e.g. filled by `face_signatures()`).
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param tm the mesh.
/// \param face_vector_map the vectors of the faces, replaced by their quantiles.
/// \param np an optional sequence of named parameters among the ones listed below
///        (passed to `CGAL::Polygon_mesh_processing::face_area()`).
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///     \cgalParamExtra{If this parameter is omitted, an internal property map for `CGAL::vertex_point_t`
///                     must be available in `TriangleMesh`.}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class}
///     \cgalParamType{a class model of `Kernel`}
///     \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
///     \cgalParamExtra{The geometric traits class must be compatible with the vertex point type.}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument when the vectors differ in length, a value is
///         not finite, or the mesh has faces but no area (a mesh without faces
///         is left as it is).
template <typename TriangleMesh, typename FaceVectorMap, typename NamedParameters = parameters::Default_named_parameters>
void face_area_quantiles(const TriangleMesh& tm, FaceVectorMap face_vector_map,
                         const NamedParameters& np = parameters::default_values())
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  std::vector<face_descriptor> face_list;
  std::vector<std::vector<double> > values;
  std::vector<double> areas;
  double total = 0;
  for (face_descriptor f : faces(tm)) {
    face_list.push_back(f);
    values.push_back(get(face_vector_map, f));
    if (values.back().size() != values.front().size())
      throw std::invalid_argument("face_area_quantiles: face vectors of different lengths");
    for (double x : values.back())
      if (!std::isfinite(x)) throw std::invalid_argument("face_area_quantiles: a face value is not finite");
    areas.push_back(CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, tm, np)));
    total += areas.back();
  }
  if (face_list.empty()) return;
  if (!(total > 0) || !std::isfinite(total)) throw std::invalid_argument("face_area_quantiles: the mesh has no area");

  const std::size_t n = face_list.size(), dimension = values.front().size();
  std::vector<std::size_t> order(n);
  std::vector<std::vector<double> > quantiles(n, std::vector<double>(dimension));
  for (std::size_t c = 0; c < dimension; ++c) {
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a][c] < values[b][c]; });
    double below = 0;
    for (std::size_t first = 0; first < n;) {
      std::size_t last = first;
      double tied = 0;
      while (last < n && values[order[last]][c] == values[order[first]][c]) tied += areas[order[last++]];
      for (std::size_t k = first; k < last; ++k) quantiles[order[k]][c] = (below + tied / 2) / total;
      below += tied;
      first = last;
    }
  }
  for (std::size_t i = 0; i < n; ++i) put(face_vector_map, face_list[i], quantiles[i]);
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_FACE_AREA_QUANTILES_H
