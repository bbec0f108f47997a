// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_LAPLACE_BELTRAMI_BASIS_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_LAPLACE_BELTRAMI_BASIS_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Topological_signatures_3/internal/euclidean_length.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Matching
/// The discrete Laplace-Beltrami operator of a triangle mesh: the cotangent
/// stiffness matrix `S` (symmetric, positive semi-definite, rows summing to 0)
/// and the lumped mass matrix `M` (diagonal, a third of the area of the incident
/// triangles), so that `S f = lambda M f` is the eigenproblem of `-Delta`.
struct Laplace_beltrami_operator
{
  Eigen::SparseMatrix<double> stiffness;
  Eigen::SparseMatrix<double> mass;
  double area = 0;                   ///< total area of the non-degenerate triangles
  std::size_t degenerate_triangles = 0; ///< triangles left out of `stiffness`
  /// The vertices on no non-degenerate triangle (isolated ones among them), in
  /// increasing order: their rows of `stiffness` are empty and `mass` gives them
  /// a tiny floor; the eigensolver leaves them out.
  std::vector<std::size_t> massless_vertices;
};

/// The first eigenpairs of a `Laplace_beltrami_operator`, in increasing order of
/// eigenvalue; the eigenvectors (columns) are `M`-orthonormal.
struct Laplace_beltrami_basis
{
  Eigen::VectorXd eigenvalues;
  Eigen::MatrixXd eigenvectors; ///< vertices x basis size
  Eigen::SparseMatrix<double> mass;
  double area = 0;
  std::size_t size() const { return static_cast<std::size_t>(eigenvalues.size()); }
};

namespace internal {

/// The area of a triangle from its edge lengths, by Kahan's stable form of
/// Heron's formula (exact for needles, where the naive form cancels); 0 when the
/// lengths violate the triangle inequality.
inline double triangle_area_from_lengths(double a, double b, double c)
{
  std::array<double, 3> l = {a, b, c};
  std::sort(l.begin(), l.end(), [](double x, double y) { return x > y; });
  const double p = (l[0] + (l[1] + l[2])) * (l[2] - (l[0] - l[1])) * (l[2] + (l[0] - l[1])) *
                   (l[0] + (l[1] - l[2]));
  return p > 0 ? 0.25 * std::sqrt(p) : 0.;
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Matching
/// A copy of `mesh` with every point multiplied by `factor` (a scaling about the
/// origin), for descriptors computed on the copy of unit area,
/// `factor = 1 / sqrt(area)`, so that they do not depend on the scale of the
/// mesh (`prepare_matching_shape()` scales through the vertex point map instead,
/// to the same coordinates).
template <typename TriangleMesh>
TriangleMesh scaled_copy(const TriangleMesh& mesh, double factor)
{
  typedef typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type Vpm;
  typedef typename boost::property_traits<Vpm>::value_type Point;
  TriangleMesh copy = mesh;
  Vpm vpm = get(CGAL::vertex_point, copy);
  for (auto v : vertices(copy)) {
    const Point q = get(vpm, v);
    put(vpm, v, Point(q.x() * factor, q.y() * factor, q.z() * factor));
  }
  return copy;
}

/// \ingroup PkgTopologicalSignatures3Matching
/// Builds the cotangent Laplacian of a triangle mesh from its edge lengths only
/// (the intrinsic formula: `cot` of the angle opposite edge `a` is
/// `(b^2 + c^2 - a^2) / (4 area)`), with the barycentric lumped mass.
/// A triangle whose area is below `1e-12` times its longest edge squared is
/// degenerate: it adds nothing to the stiffness and the mass (a cotangent there
/// would be infinite); such triangles are counted.  A vertex with no mass left
/// (isolated, or on degenerate triangles only) gets a tiny positive mass so that
/// `M` stays positive definite, and is listed in `massless_vertices`.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles.
/// \tparam NamedParameters a sequence of named parameters.
/// \param mesh the mesh.
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `mesh`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `mesh` a unique index between `0` and
///                           `num_vertices(mesh) - 1`: its row and column in the matrices}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument for a face that is not a triangle, a mesh
///         without a non-degenerate triangle, or one whose edge lengths or area
///         overflow a double.
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Laplace_beltrami_operator cotangent_laplacian(const TriangleMesh& mesh,
                                              const NamedParameters& np = parameters::default_values())
{
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, ::CGAL::internal_np::vertex_point),
                                                get_const_property_map(vertex_point, mesh));
  const auto vim = CGAL::get_initialized_vertex_index_map(mesh, np);
  const std::size_t n = static_cast<std::size_t>(num_vertices(mesh));
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<double> lumped(n, 0.);
  Laplace_beltrami_operator op;
  for (auto f : make_range(faces(mesh))) {
    std::array<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, 3> vd;
    std::size_t count = 0;
    for (auto h : make_range(halfedges_around_face(halfedge(f, mesh), mesh))) {
      if (count == 3) throw std::invalid_argument("the Laplace-Beltrami basis needs a triangle mesh");
      vd[count++] = target(h, mesh);
    }
    if (count != 3) throw std::invalid_argument("the Laplace-Beltrami basis needs a triangle mesh");
    std::array<std::size_t, 3> v;
    std::array<double, 3> len; // len[i]: the edge opposite v[i]
    for (int i = 0; i < 3; ++i) {
      v[i] = static_cast<std::size_t>(get(vim, vd[i]));
      len[i] = internal::euclidean_length(get(vpm, vd[(i + 1) % 3]), get(vpm, vd[(i + 2) % 3]));
    }
    // On the lengths divided by the longest, so that neither Heron's product
    // (the fourth power of the lengths) nor the cotangents overflow or underflow.
    const double longest = std::max({len[0], len[1], len[2]});
    if (!std::isfinite(longest))
      throw std::invalid_argument("an edge length overflows a double (edges beyond about 1e154): scale the mesh down");
    if (!(longest > 0)) {
      ++op.degenerate_triangles;
      continue;
    }
    for (double& l : len) l /= longest;
    const double unit_area = internal::triangle_area_from_lengths(len[0], len[1], len[2]);
    if (!(unit_area > 1e-12)) {
      ++op.degenerate_triangles;
      continue;
    }
    const double area = unit_area * longest * longest;
    if (!(area > 0)) { // below about 1e-162 the square of the longest edge underflows
      ++op.degenerate_triangles;
      continue;
    }
    op.area += area;
    for (int i = 0; i < 3; ++i) {
      lumped[v[i]] += area / 3;
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      // Half the cotangent of the angle at v[i], the weight of the opposite edge
      // (v[j], v[k]); a cotangent does not depend on the scale.
      const double w = (len[j] * len[j] + len[k] * len[k] - len[i] * len[i]) / (8 * unit_area);
      entries.emplace_back(v[j], v[k], -w);
      entries.emplace_back(v[k], v[j], -w);
      entries.emplace_back(v[j], v[j], w);
      entries.emplace_back(v[k], v[k], w);
    }
  }
  if (!(op.area > 0)) throw std::invalid_argument("the mesh has no non-degenerate triangle");
  if (!std::isfinite(op.area))
    throw std::invalid_argument("the area of the mesh overflows a double: scale the mesh down");
  const double floor_mass = 1e-9 * op.area / static_cast<double>(n);
  std::vector<Eigen::Triplet<double>> mass_entries;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(lumped[i] > 0)) op.massless_vertices.push_back(i);
    mass_entries.emplace_back(i, i, std::max(lumped[i], floor_mass));
  }
  op.stiffness.resize(n, n);
  op.stiffness.setFromTriplets(entries.begin(), entries.end());
  op.mass.resize(n, n);
  op.mass.setFromTriplets(mass_entries.begin(), mass_entries.end());
  return op;
}

/// \ingroup PkgTopologicalSignatures3Matching
/// The `k` smallest eigenpairs of `S f = lambda M f`, by Spectra's shift-and-invert
/// Lanczos solver with a small negative shift (the matrix `S - sigma M` is then
/// positive definite, and the zero eigenvalue of each component is found).
/// The massless vertices of `op` are left out of the eigenproblem and get 0 in
/// every eigenvector: each would otherwise add a zero eigenvalue whose
/// eigenvector is a spike on that vertex alone.
/// \throws std::invalid_argument when `k` is not in [1, n - 1], `n` the number of
///         vertices with mass, or std::runtime_error when the solver does not converge.
inline Laplace_beltrami_basis laplace_beltrami_basis(const Laplace_beltrami_operator& op, std::size_t k)
{
  const Eigen::Index all = op.stiffness.rows();
  // The index of each vertex in the eigenproblem, -1 for the massless ones.
  std::vector<Eigen::Index> reduced(static_cast<std::size_t>(all), 0);
  for (std::size_t i : op.massless_vertices) {
    if (i >= reduced.size()) throw std::invalid_argument("a massless vertex index beyond the operator's size");
    reduced[i] = -1;
  }
  Eigen::Index n = 0;
  for (Eigen::Index& r : reduced) r = r < 0 ? -1 : n++;
  if (k < 1 || static_cast<Eigen::Index>(k) >= n)
    throw std::invalid_argument(
        "the basis size " + std::to_string(k) + " must be between 1 and the number of vertices - 1 (" +
        std::to_string(n - 1) +
        (op.massless_vertices.empty()
             ? ""
             : ", not counting the " + std::to_string(op.massless_vertices.size()) + " on no non-degenerate triangle") +
        ")");
  // The matrices without the massless vertices (built only when there are some).
  Eigen::SparseMatrix<double> reduced_stiffness, reduced_mass;
  if (!op.massless_vertices.empty()) {
    std::vector<Eigen::Triplet<double>> s, m;
    for (Eigen::Index column = 0; column < op.stiffness.outerSize(); ++column)
      for (Eigen::SparseMatrix<double>::InnerIterator it(op.stiffness, column); it; ++it)
        s.emplace_back(reduced[static_cast<std::size_t>(it.row())], reduced[static_cast<std::size_t>(it.col())],
                       it.value());
    for (Eigen::Index i = 0; i < all; ++i)
      if (reduced[static_cast<std::size_t>(i)] >= 0)
        m.emplace_back(reduced[static_cast<std::size_t>(i)], reduced[static_cast<std::size_t>(i)], op.mass.coeff(i, i));
    reduced_stiffness.resize(n, n);
    reduced_stiffness.setFromTriplets(s.begin(), s.end());
    reduced_mass.resize(n, n);
    reduced_mass.setFromTriplets(m.begin(), m.end());
  }
  const Eigen::SparseMatrix<double>& stiffness = op.massless_vertices.empty() ? op.stiffness : reduced_stiffness;
  const Eigen::SparseMatrix<double>& mass = op.massless_vertices.empty() ? op.mass : reduced_mass;
  typedef Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse> Shift_invert;
  typedef Spectra::SparseSymMatProd<double> Mass_product;
  Shift_invert op_a(stiffness, mass);
  Mass_product op_b(mass);
  // The shift: a small fraction of the scale of the spectrum (lambda_1 is of the
  // order of 1/area), so that S - sigma M is well conditioned.
  const double sigma = -1e-3 / op.area;
  // Krylov methods find a multiple eigenvalue's copies only through rounding:
  // asking for a margin of extra eigenpairs (kept out of the result) keeps a
  // copy from being missed and replaced by the next eigenvalue.
  const Eigen::Index wanted = static_cast<Eigen::Index>(k);
  const Eigen::Index nev = std::min<Eigen::Index>(n - 1, wanted + std::max<Eigen::Index>(10, wanted / 5));
  const Eigen::Index ncv = std::min<Eigen::Index>(n, 2 * nev + 1);
  Spectra::SymGEigsShiftSolver<Shift_invert, Mass_product, Spectra::GEigsMode::ShiftInvert> solver(
      op_a, op_b, nev, ncv, sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw std::runtime_error("the Laplace-Beltrami eigensolver did not converge");
  const Eigen::VectorXd values = solver.eigenvalues();
  const Eigen::MatrixXd vectors = solver.eigenvectors();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(values.size()));
  std::iota(order.begin(), order.end(), Eigen::Index(0));
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return values[a] < values[b]; });
  Laplace_beltrami_basis basis;
  basis.eigenvalues.resize(wanted);
  basis.eigenvectors = Eigen::MatrixXd::Zero(all, wanted);
  for (Eigen::Index i = 0; i < wanted; ++i) {
    basis.eigenvalues[i] = std::max(0., values[order[static_cast<std::size_t>(i)]]);
    for (Eigen::Index v = 0; v < all; ++v)
      if (reduced[static_cast<std::size_t>(v)] >= 0)
        basis.eigenvectors(v, i) = vectors(reduced[static_cast<std::size_t>(v)], order[static_cast<std::size_t>(i)]);
    // A sign convention, so that the basis does not depend on the solver's start:
    // the largest-magnitude entry positive.
    Eigen::Index at;
    basis.eigenvectors.col(i).cwiseAbs().maxCoeff(&at);
    if (basis.eigenvectors(at, i) < 0) basis.eigenvectors.col(i) *= -1;
  }
  basis.mass = op.mass;
  basis.area = op.area;
  return basis;
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_LAPLACE_BELTRAMI_BASIS_H
