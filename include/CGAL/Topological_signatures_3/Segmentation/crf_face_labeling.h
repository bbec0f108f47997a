// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_CRF_FACE_LABELING_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_CRF_FACE_LABELING_H

/// \file crf_face_labeling.h
/// A conditional random field on the faces of a mesh: per-face label
/// probabilities from a classifier, smoothed by a Potts term on the face
/// adjacency graph whose weights follow the dihedral angles and the edge
/// lengths, minimised by alpha-expansion (`CGAL::alpha_expansion_graphcut`).

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/alpha_expansion_graphcut.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The face adjacency graph of a mesh with the Potts weights of its edges.
struct Face_adjacency
{
  std::vector<std::pair<std::size_t, std::size_t> > edges; ///< face index pairs sharing a mesh edge
  std::vector<double> weights;                              ///< cost of giving them different labels
  std::vector<double> face_areas;                           ///< by face index
};

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The face adjacency graph of a triangle mesh (face indices in the order of
/// `faces(g)`) with, for the edge between faces `f` and `g`, the weight
/// `(length / mean length) * -log(max(theta / pi, 0.01))` where `theta` is the
/// exterior dihedral angle (0 when flat), divided by 5 on convex edges: part
/// boundaries run along concave creases (Kalogerakis et al. 2010 use the same
/// idea), so cutting there is cheap, and cutting a flat region is expensive.
/// An edge of a zero-area face, which has no normal, counts as flat.
/// Throws `std::invalid_argument` on a face that is not a triangle (its area
/// and normal would be those of its first three corners).
template <typename TriangleMesh>
Face_adjacency face_adjacency(const TriangleMesh& mesh)
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::property_map<TriangleMesh, vertex_point_t>::const_type Vpm;
  typedef typename boost::property_traits<Vpm>::value_type Point;
  typedef typename Kernel_traits<Point>::Kernel K;
  typedef typename K::Vector_3 Vector;

  Vpm vpm = get(CGAL::vertex_point, mesh);
  auto face_index = CGAL::get_initialized_face_index_map(mesh);
  Face_adjacency result;
  result.face_areas.assign(num_faces(mesh), 0.);
  std::vector<Vector> normals(num_faces(mesh), Vector(0, 0, 0));
  for (face_descriptor f : faces(mesh)) {
    halfedge_descriptor h = halfedge(f, mesh);
    if (next(next(next(h, mesh), mesh), mesh) != h)
      throw std::invalid_argument("face_adjacency: face " + std::to_string(get(face_index, f)) +
                                  " is not a triangle");
    const Point& a = get(vpm, source(h, mesh));
    const Point& b = get(vpm, target(h, mesh));
    const Point& c = get(vpm, target(next(h, mesh), mesh));
    const Vector n = CGAL::cross_product(b - a, c - a);
    const double twice_area = std::sqrt(CGAL::to_double(n.squared_length()));
    result.face_areas[get(face_index, f)] = twice_area / 2;
    if (twice_area > 0) normals[get(face_index, f)] = n / twice_area;
  }
  std::vector<double> lengths;
  for (edge_descriptor e : edges(mesh)) {
    halfedge_descriptor h = halfedge(e, mesh), o = opposite(h, mesh);
    if (is_border(h, mesh) || is_border(o, mesh)) continue;
    const std::size_t f = get(face_index, face(h, mesh)), g = get(face_index, face(o, mesh));
    if (f == g) continue;
    const Point& p = get(vpm, source(h, mesh));
    const Point& q = get(vpm, target(h, mesh));
    lengths.push_back(std::sqrt(CGAL::to_double((q - p).squared_length())));
    // A zero-area face has no normal: its edges count as flat (the dearest to
    // cut), not as right angles, so that boundaries are not drawn through slivers.
    const bool has_normals = result.face_areas[f] > 0 && result.face_areas[g] > 0;
    const double cosine =
        has_normals ? (std::max)(-1., (std::min)(1., CGAL::to_double(normals[f] * normals[g]))) : 1.;
    double theta = std::acos(cosine);
    // Convex when the far vertex of g lies behind the plane of f.
    const Point& far_g = get(vpm, target(next(o, mesh), mesh));
    const bool convex = CGAL::to_double((far_g - p) * normals[f]) < 0;
    double w = -std::log((std::max)(theta / CGAL_PI, 0.01));
    if (convex) w = -std::log((std::max)(theta / 5 / CGAL_PI, 0.01));
    result.edges.emplace_back(f, g);
    result.weights.push_back(w);
  }
  double mean_length = 0;
  for (double l : lengths) mean_length += l;
  mean_length = lengths.empty() ? 1. : mean_length / double(lengths.size());
  for (std::size_t i = 0; i < lengths.size(); ++i)
    result.weights[i] *= mean_length > 0 ? lengths[i] / mean_length : 1.;
  return result;
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The labels that minimise
/// `sum_f (area_f / mean area) * -log(max(p_f(label_f), 1e-6)) + smoothness * sum_{f~g, label_f != label_g} w_fg`
/// by alpha-expansion with CGAL's default (Boost.Graph) max-flow; starting from
/// the most probable label of each face.  `probabilities` is row-major, one row
/// of `labels` values per face.  `smoothness` 0 gives the most probable labels.
/// Throws `std::invalid_argument` when the sizes do not match (the faces are
/// those of `adjacency.face_areas`; one weight per edge, edges between faces),
/// on a probability that is NaN or outside [0, 1], on a negative or
/// non-finite area or weight, and on a negative or non-finite `smoothness`.
inline std::vector<std::size_t> crf_face_labeling(const std::vector<double>& probabilities, std::size_t labels,
                                                  const Face_adjacency& adjacency, double smoothness)
{
  const std::size_t nf = adjacency.face_areas.size();
  if (labels == 0 || probabilities.size() != nf * labels)
    throw std::invalid_argument("crf_face_labeling: probabilities do not match the faces and labels");
  if (adjacency.weights.size() != adjacency.edges.size())
    throw std::invalid_argument("crf_face_labeling: " + std::to_string(adjacency.weights.size()) + " weights for " +
                                std::to_string(adjacency.edges.size()) + " edges");
  for (const auto& e : adjacency.edges)
    if (e.first >= nf || e.second >= nf || e.first == e.second)
      throw std::invalid_argument("crf_face_labeling: an edge (" + std::to_string(e.first) + ", " +
                                  std::to_string(e.second) + ") that does not join two of the " +
                                  std::to_string(nf) + " faces");
  for (double p : probabilities)
    if (!(p >= 0 && p <= 1)) throw std::invalid_argument("crf_face_labeling: a probability is NaN or outside [0, 1]");
  for (double a : adjacency.face_areas)
    if (!(a >= 0) || !std::isfinite(a)) throw std::invalid_argument("crf_face_labeling: a negative or non-finite face area");
  for (double w : adjacency.weights)
    if (!(w >= 0) || !std::isfinite(w)) throw std::invalid_argument("crf_face_labeling: a negative or non-finite edge weight");
  if (!(smoothness >= 0) || !std::isfinite(smoothness))
    throw std::invalid_argument("crf_face_labeling: the smoothness must be finite and >= 0");
  double mean_area = 0;
  for (double a : adjacency.face_areas) mean_area += a;
  mean_area = nf ? mean_area / double(nf) : 1.;
  std::vector<std::size_t> result(nf, 0);
  std::vector<std::vector<double> > costs(labels, std::vector<double>(nf));
  for (std::size_t f = 0; f < nf; ++f) {
    const double weight = mean_area > 0 ? adjacency.face_areas[f] / mean_area : 1.;
    for (std::size_t l = 0; l < labels; ++l) {
      costs[l][f] = weight * -std::log((std::max)(probabilities[f * labels + l], 1e-6));
      if (probabilities[f * labels + l] > probabilities[f * labels + result[f]]) result[f] = l;
    }
  }
  if (!(smoothness > 0) || labels == 1 || adjacency.edges.empty()) return result;
  std::vector<double> edge_costs(adjacency.weights);
  for (double& w : edge_costs) w *= smoothness;
  CGAL::alpha_expansion_graphcut(adjacency.edges, edge_costs, costs, result);
  return result;
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_CRF_FACE_LABELING_H
