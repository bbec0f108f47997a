// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_CLASSICAL_FACE_FEATURES_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_CLASSICAL_FACE_FEATURES_H

/// \file classical_face_features.h
/// Classical geometric descriptors of the faces of a triangle mesh, the
/// baseline that the topological signature is added to for supervised
/// labeling (after Kalogerakis, Hertzmann, Singh 2010): shape diameter
/// function, curvatures and PCA of neighbourhoods at several scales, and the
/// average geodesic distance.  Every feature is invariant under rigid motions
/// and uniform scaling: lengths are divided by `sqrt(area of the mesh)`.

#include <CGAL/Topological_signatures_3/geodesic_distances.h>
#include <CGAL/Topological_signatures_3/Segmentation/Face_feature_options.h>
#include <CGAL/Topological_signatures_3/internal/Kd_tree.h>
#include <CGAL/Topological_signatures_3/Segmentation/internal/vertex_mean_on_face.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/mesh_segmentation.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

namespace internal {

// Per-vertex curvatures and PCA ratios, from the vertices inside a Euclidean
// ball.  A large ball is filled from a stride subsample of the vertices (about
// `target` points inside), which keeps the cost linear in the mesh size.  Real
// meshes number their vertices locally, so a stride sample is a stratified one:
// on a mesh of each category of the Princeton benchmark, its PCA ratios are
// nearer those of the whole ball than a random sample's of the same size.  A
// mesh numbered ring by ring with a period that divides the stride would sample
// one meridian; none of the benchmark's does.
template <typename Point>
void neighbourhood_features(const std::vector<Point>& points, const std::vector<typename Kernel_traits<Point>::Kernel::Vector_3>& normals,
                            double radius, bool curvature, std::vector<double>& out, std::size_t out_stride,
                            std::size_t out_offset)
{
  typedef typename Kernel_traits<Point>::Kernel K;
  const std::size_t n = points.size();
  const std::size_t target = 200;
  // Points are scaled to a unit total area.
  const double expected = double(n) * CGAL_PI * radius * radius;
  const std::size_t stride = (std::max<std::size_t>)(1, static_cast<std::size_t>(expected / target));
  std::vector<std::size_t> sample;
  for (std::size_t i = 0; i < n; i += stride) sample.push_back(i);
  Kd_tree<3> tree;
  tree.build(sample.size(), 3, 8, [&](std::size_t i, std::size_t a) { return to_double(points[sample[i]][int(a)]); });
  std::vector<std::size_t> ball;
  std::vector<Point> local;
  for (std::size_t v = 0; v < n; ++v) {
    const double q[3] = {to_double(points[v].x()), to_double(points[v].y()), to_double(points[v].z())};
    double r = radius;
    tree.ball(q, r, ball);
    // Too few points for a fit (a coarse mesh at a small scale): widen the ball.
    for (int grow = 0; ball.size() < 12 && grow < 8; ++grow) {
      r *= 1.5;
      tree.ball(q, r, ball);
    }
    double* row = &out[v * out_stride + out_offset];
    local.clear();
    local.push_back(points[v]);
    for (std::size_t i : ball)
      if (sample[i] != v) local.push_back(points[sample[i]]);
    if (curvature) {
      double k1 = 0, k2 = 0;
      if (local.size() >= 6) {
        typedef CGAL::Monge_via_jet_fitting<K> Fitting;
        Fitting fitting;
        typename Fitting::Monge_form form = fitting(local.begin(), local.end(), 2, 2);
        // Monge's convention with the outward normal: negative on convex parts.
        if (normals[v].squared_length() > 0) form.comply_wrt_given_normal(normals[v]);
        k1 = form.principal_curvatures(0);
        k2 = form.principal_curvatures(1);
        if (!std::isfinite(k1) || !std::isfinite(k2)) k1 = k2 = 0;
      }
      // Curvature times the radius: a number without unit.
      row[0] = k1 * radius;
      row[1] = k2 * radius;
      row[2] = 0.5 * (k1 + k2) * radius;
      row[3] = k1 * k2 * radius * radius;
    } else {
      Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const Point& p : local) mean += Eigen::Vector3d(p.x(), p.y(), p.z());
      mean /= double(local.size());
      for (const Point& p : local) {
        const Eigen::Vector3d d = Eigen::Vector3d(p.x(), p.y(), p.z()) - mean;
        covariance += d * d.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance, Eigen::EigenvaluesOnly);
      const Eigen::Vector3d l = solver.eigenvalues().cwiseMax(0.); // increasing
      const double l1 = l(2), l2 = l(1), l3 = l(0), sum = l1 + l2 + l3;
      row[0] = l1 > 0 ? l2 / l1 : 0;
      row[1] = l1 > 0 ? l3 / l1 : 0;
      row[2] = sum > 0 ? l3 / sum : 0;
    }
  }
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Segmentation
/// Computes the classical features of every face of a closed or open triangle
/// mesh, in the order of `faces(mesh)`, as a row-major matrix with one row per
/// face and the columns of `classical_face_feature_names(options)`:
/// - `sdf`: the shape diameter function (`CGAL::sdf_values()`, post-processed:
///   holes filled and bilateral smoothing) divided by `sqrt(area)`;
///   `sdf_normalized`: the same, linearly mapped to [0, 1] over the mesh;
/// - for each curvature radius `r`: the principal curvatures `k1 >= k2` of a
///   degree-2 jet fitted (`CGAL::Monge_via_jet_fitting`) to the vertices within
///   `r * sqrt(area)` of each vertex, oriented by the vertex normal (negative on
///   convex parts of an outward-oriented mesh, Monge's convention), their mean and product, made
///   unitless by the radius; averaged over the face's vertices;
/// - for each PCA radius: the eigenvalue ratios `l2/l1`, `l3/l1`, `l3/(l1+l2+l3)`
///   of the covariance of the vertices in the ball; averaged over the vertices;
/// - `agd`: the mean graph-geodesic distance from the face's vertices to
///   `geodesic_sources` vertices chosen by farthest-point sampling, divided by
///   `sqrt(area)`; on a mesh of several components, each vertex averages over
///   the sources of its own component, and every component has one (more
///   sources are taken when there are more components than `geodesic_sources`:
///   one graph Dijkstra over the mesh each);
///   `agd/min`: the same divided by its minimum over the mesh.
/// Throws `std::invalid_argument` on options out of range (a radius that is
/// not a finite positive number, no ray or no geodesic source), a mesh that is
/// not triangulated or has no area, or when no ray of the shape diameter
/// function meets it (faces oriented inward: the rays go from each face against
/// its normal; or an open or flat mesh).
template <typename TriangleMesh>
std::vector<double> classical_face_features(const TriangleMesh& mesh,
                                            const Classical_face_feature_options& options = Classical_face_feature_options())
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::property_map<TriangleMesh, vertex_point_t>::const_type Vpm;
  typedef typename boost::property_traits<Vpm>::value_type Point;
  typedef typename Kernel_traits<Point>::Kernel K;
  namespace PMP = CGAL::Polygon_mesh_processing;

  for (const std::vector<double>* radii : {&options.curvature_radii, &options.pca_radii})
    for (double r : *radii)
      if (!(r > 0) || !std::isfinite(r))
        throw std::invalid_argument("classical face features: a neighbourhood radius of " + std::to_string(r) +
                                    " (radii are finite positive fractions of sqrt(area))");
  if (options.sdf_rays < 1) throw std::invalid_argument("classical face features: the shape diameter function needs a ray");
  if (options.geodesic_sources < 1)
    throw std::invalid_argument("classical face features: the average geodesic distance needs a source");
  if (!CGAL::is_triangle_mesh(mesh))
    throw std::invalid_argument("classical face features need a triangle mesh");
  const double area = CGAL::to_double(PMP::area(mesh));
  if (!(area > 0) || !std::isfinite(area))
    throw std::invalid_argument("classical face features need a mesh with a positive finite area");
  const double scale = std::sqrt(area);

  auto vertex_index = CGAL::get_initialized_vertex_index_map(mesh);
  auto face_index = CGAL::get_initialized_face_index_map(mesh);
  Vpm vpm = get(CGAL::vertex_point, mesh);
  const std::size_t nv = num_vertices(mesh), nf = num_faces(mesh);

  // Positions divided by sqrt(area): the radii are then plain fractions.
  std::vector<Point> points(nv);
  std::vector<typename K::Vector_3> normals(nv);
  for (vertex_descriptor v : vertices(mesh)) {
    const Point& p = get(vpm, v);
    points[get(vertex_index, v)] = Point(p.x() / scale, p.y() / scale, p.z() / scale);
    normals[get(vertex_index, v)] = PMP::compute_vertex_normal(v, mesh);
  }

  const std::size_t nc = options.curvature_radii.size(), np = options.pca_radii.size();
  const std::size_t vertex_columns = 4 * nc + 3 * np + 1;
  std::vector<double> per_vertex(nv * vertex_columns, 0.);
  for (std::size_t i = 0; i < nc; ++i)
    internal::neighbourhood_features(points, normals, options.curvature_radii[i], true, per_vertex, vertex_columns,
                                     4 * i);
  for (std::size_t i = 0; i < np; ++i)
    internal::neighbourhood_features(points, normals, options.pca_radii[i], false, per_vertex, vertex_columns,
                                     4 * nc + 3 * i);

  // Average geodesic distance from farthest-point samples (graph distance;
  // the farthest point from the sources chosen so far is the next source).
  // A vertex averages over the sources of its own component: those of other
  // components are at infinity, so each component gets a source before any
  // gets a second, and sampling goes on until every component has one.
  {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> sum(nv, 0.), nearest(nv, inf), d(nv);
    std::vector<std::size_t> reached(nv, 0);
    auto distance_map = boost::make_iterator_property_map(d.begin(), vertex_index);
    std::vector<vertex_descriptor> by_index(nv);
    std::size_t source = nv;
    for (vertex_descriptor v : vertices(mesh)) {
      const std::size_t i = get(vertex_index, v);
      by_index[i] = v;
      if (halfedge(v, mesh) == boost::graph_traits<TriangleMesh>::null_halfedge())
        nearest[i] = 0; // on no face: never a source
      else if (source == nv)
        source = i;
    }
    const std::size_t sources = (std::min)(options.geodesic_sources, nv);
    for (std::size_t runs = 1; source < nv; ++runs) {
      geodesic_distances(mesh, by_index[source], distance_map);
      std::size_t farthest = 0; // compared only once updated: the loop updates vertex 0 first
      for (std::size_t v = 0; v < nv; ++v) {
        if (std::isfinite(d[v])) {
          sum[v] += d[v] / scale;
          ++reached[v];
          nearest[v] = (std::min)(nearest[v], d[v] / scale);
        }
        if (nearest[v] > nearest[farthest]) farthest = v;
      }
      const bool every_component = nearest[farthest] < inf;
      source = (runs >= sources && every_component) || nearest[farthest] == 0 ? nv : farthest;
    }
    for (std::size_t v = 0; v < nv; ++v)
      per_vertex[v * vertex_columns + vertex_columns - 1] = reached[v] > 0 ? sum[v] / double(reached[v]) : 0.;
  }

  // Shape diameter function, post-processed by CGAL, which returns the range
  // it normalized from: that gives back the smoothed raw values.
  std::vector<double> sdf(nf, 0.);
  {
    auto sdf_map = boost::make_iterator_property_map(sdf.begin(), face_index);
    const std::pair<double, double> range =
        CGAL::sdf_values(mesh, sdf_map, 2.0 / 3.0 * CGAL_PI, options.sdf_rays, true);
    // CGAL gives a face no ray hit its neighbours' value, or the smallest one;
    // when no ray hit anything that smallest value is DBL_MAX.
    if (!(range.first < (std::numeric_limits<double>::max)()))
      throw std::invalid_argument("no ray of the shape diameter function met the mesh: faces oriented inward "
                                  "(CGAL::Polygon_mesh_processing::reverse_face_orientations()), or an open or "
                                  "flat mesh?");
    for (double& x : sdf) x = (range.first + x * (range.second - range.first)) / scale;
  }

  const std::vector<std::string> names = classical_face_feature_names(options);
  const std::size_t columns = names.size();
  std::vector<double> features(nf * columns, 0.);
  double sdf_low = std::numeric_limits<double>::infinity(), sdf_high = -sdf_low;
  for (double x : sdf) {
    sdf_low = (std::min)(sdf_low, x);
    sdf_high = (std::max)(sdf_high, x);
  }
  double agd_low = std::numeric_limits<double>::infinity();
  for (face_descriptor f : faces(mesh)) {
    const std::size_t fi = get(face_index, f);
    double* row = &features[fi * columns];
    row[0] = sdf[fi];
    row[1] = sdf_high > sdf_low ? (sdf[fi] - sdf_low) / (sdf_high - sdf_low) : 0.;
    internal::vertex_mean_on_face(
        mesh, f, vertex_columns,
        [&](vertex_descriptor v) { return &per_vertex[get(vertex_index, v) * vertex_columns]; }, row + 2);
    agd_low = (std::min)(agd_low, row[columns - 2]);
  }
  for (std::size_t fi = 0; fi < nf; ++fi)
    features[fi * columns + columns - 1] = agd_low > 0 ? features[fi * columns + columns - 2] / agd_low : 1.;
  return features;
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_CLASSICAL_FACE_FEATURES_H
