// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Shape matching: the Laplace-Beltrami basis against closed forms (sphere,
// Neumann square), the descriptors' invariances, the separable functional map
// against the global least-squares problem, the nearest-neighbour search against
// brute force, the evaluation against direct distances, and the whole pipeline
// on a mesh and a rigidly moved, re-indexed copy, where the true map is known;
// the learned probe weights: the objective's gradient against finite
// differences, and a probe the true map does not preserve weighted down; the
// quality of a map without ground truth against closed cases and a second
// shortest-path algorithm, and the choice among candidate maps; the
// interface: the named parameters checked by name, the images in a vertex
// property map, any triangle mesh type and its maps, the concurrency tags.

#define BOOST_TEST_MODULE matching
#include <boost/test/included/unit_test.hpp>

#include <CGAL/Topological_signatures_3/Shape_matching/map_evaluation.h>
#include <CGAL/Topological_signatures_3/Shape_matching/map_quality.h>
#include <CGAL/Topological_signatures_3/Shape_matching/match_shapes.h>
#include <CGAL/Topological_signatures_3/Shape_matching/probe_weight_learning.h>
#include <CGAL/Topological_signatures_3/distance_backends.h>
#include <CGAL/Topological_signatures_3/geodesic_distances.h>

#include "test_meshes.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <CGAL/subdivision_method_3.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

const double pi = 3.14159265358979323846;

// The unit sphere: an icosahedron, Loop-subdivided `levels` times, projected.
Mesh unit_sphere(int levels)
{
  Mesh m;
  CGAL::make_icosahedron(m, Point(0, 0, 0), 1.0);
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(levels));
  for (Vertex v : m.vertices()) {
    const K::Vector_3 d = m.point(v) - CGAL::ORIGIN;
    m.point(v) = CGAL::ORIGIN + d / std::sqrt(d.squared_length());
  }
  return m;
}

// The unit square [0,1]^2 on an n x n grid of squares, each cut in two, along
// alternating diagonals or all along the same one.
Mesh unit_square(int n, bool alternate = true)
{
  Mesh m;
  std::vector<Vertex> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back(m.add_vertex(Point(double(i) / n, double(j) / n, 0)));
  auto at = [&](int i, int j) { return v[static_cast<std::size_t>(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      // Alternate the diagonals so that the mesh has no preferred direction.
      if (!alternate || (i + j) % 2 == 0) {
        m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      } else {
        m.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
        m.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  return m;
}

// A rigid motion of `m` with its vertices in the order of a random permutation;
// `new_index[i]` is the index of old vertex i in the copy.
Mesh moved_reindexed_copy(const Mesh& m, std::vector<std::size_t>& new_index, unsigned seed)
{
  const std::size_t n = m.number_of_vertices();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::mt19937 random(seed);
  std::shuffle(order.begin(), order.end(), random);
  new_index.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) new_index[order[k]] = k;
  const double a = 0.7, b = -1.1; // rotation angles about z and x, then a translation
  auto move = [&](const Point& p) {
    const double x = std::cos(a) * p.x() - std::sin(a) * p.y(), y = std::sin(a) * p.x() + std::cos(a) * p.y();
    const double y2 = std::cos(b) * y - std::sin(b) * p.z(), z2 = std::sin(b) * y + std::cos(b) * p.z();
    return Point(x + 3, y2 - 1, z2 + 0.5);
  };
  Mesh copy;
  std::vector<Vertex> vertices(n);
  for (std::size_t k = 0; k < n; ++k) vertices[k] = copy.add_vertex(move(m.point(Vertex(static_cast<Mesh::size_type>(order[k])))));
  for (auto f : m.faces()) {
    std::vector<Vertex> corners;
    for (Vertex v : m.vertices_around_face(m.halfedge(f))) corners.push_back(vertices[new_index[v.idx()]]);
    BOOST_REQUIRE(copy.add_face(corners) != Mesh::null_face());
  }
  return copy;
}

BOOST_AUTO_TEST_SUITE(laplace_beltrami)

BOOST_AUTO_TEST_CASE(sphere_spectrum_is_l_l_plus_1_with_multiplicities_1_3_5_7)
{
  const Mesh sphere = unit_sphere(4); // 2562 vertices
  const TS::Laplace_beltrami_operator op = TS::cotangent_laplacian(sphere);
  BOOST_CHECK_CLOSE(op.area, 4 * pi, 0.5);
  const TS::Laplace_beltrami_basis basis = TS::laplace_beltrami_basis(op, 16);
  BOOST_CHECK_SMALL(basis.eigenvalues[0], 1e-8);
  int index = 1;
  for (int l = 1; l <= 3; ++l)
    for (int m = 0; m < 2 * l + 1; ++m, ++index)
      BOOST_CHECK_CLOSE(basis.eigenvalues[index], l * (l + 1), 1.0); // within 1 %
}

BOOST_AUTO_TEST_CASE(square_matches_the_neumann_closed_form)
{
  const Mesh square = unit_square(40);
  const TS::Laplace_beltrami_basis basis = TS::laplace_beltrami_basis(TS::cotangent_laplacian(square), 10);
  // Neumann eigenvalues of the unit square: pi^2 (a^2 + b^2), a, b >= 0.
  std::vector<double> closed;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) closed.push_back(pi * pi * (a * a + b * b));
  std::sort(closed.begin(), closed.end());
  BOOST_CHECK_SMALL(basis.eigenvalues[0], 1e-8);
  for (int i = 1; i < 10; ++i) BOOST_CHECK_CLOSE(basis.eigenvalues[i], closed[static_cast<std::size_t>(i)], 1.0);
}

BOOST_AUTO_TEST_CASE(first_eigenvector_is_constant_and_basis_is_mass_orthonormal)
{
  const Mesh m = read(data("elephant.off"));
  const TS::Laplace_beltrami_basis basis = TS::laplace_beltrami_basis(TS::cotangent_laplacian(m), 30);
  const Eigen::VectorXd first = basis.eigenvectors.col(0);
  BOOST_CHECK_SMALL(first.maxCoeff() - first.minCoeff(), 1e-6 * std::abs(first.mean()));
  BOOST_CHECK_CLOSE(std::abs(first.mean()), 1 / std::sqrt(basis.area), 1e-6);
  const Eigen::MatrixXd gram = basis.eigenvectors.transpose() * (basis.mass * basis.eigenvectors);
  BOOST_CHECK_SMALL((gram - Eigen::MatrixXd::Identity(30, 30)).cwiseAbs().maxCoeff(), 1e-8);
  for (int i = 1; i < 30; ++i) BOOST_CHECK_GE(basis.eigenvalues[i], basis.eigenvalues[i - 1]);
}

BOOST_AUTO_TEST_CASE(degenerate_triangles_are_left_out_and_counted)
{
  const Mesh m = unit_square_with_sliver();
  const TS::Laplace_beltrami_operator op = TS::cotangent_laplacian(m);
  BOOST_CHECK_EQUAL(op.degenerate_triangles, 1u);
  BOOST_CHECK_CLOSE(op.area, 1.0, 1e-9);
  BOOST_CHECK(Eigen::MatrixXd(op.stiffness).allFinite());
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(5);
  BOOST_CHECK_SMALL((op.stiffness * ones).cwiseAbs().maxCoeff(), 1e-12);
  // A needle: its area from Kahan's formula, where the naive Heron formula cancels.
  BOOST_CHECK_CLOSE(TS::internal::triangle_area_from_lengths(1, 1, 1e-9), 0.5e-9, 1e-6);
  BOOST_CHECK_EQUAL(TS::internal::triangle_area_from_lengths(1, 1, 3), 0.);
}

BOOST_AUTO_TEST_CASE(isolated_vertices_are_left_out_of_the_eigenproblem)
{
  const Mesh m = read(data("elephant.off"));
  Mesh with_isolated = m;
  with_isolated.add_vertex(Point(0.1, 0.2, 0.3));
  with_isolated.add_vertex(Point(5, 5, 5));
  const TS::Laplace_beltrami_operator op = TS::cotangent_laplacian(with_isolated);
  BOOST_CHECK_EQUAL(op.massless_vertices.size(), 2u);
  const TS::Laplace_beltrami_basis plain = TS::laplace_beltrami_basis(TS::cotangent_laplacian(m), 12);
  const TS::Laplace_beltrami_basis basis = TS::laplace_beltrami_basis(op, 12);
  // The same spectrum (no zero eigenvalue for each isolated vertex), and the
  // isolated vertices at 0 in every eigenvector.
  for (int i = 1; i < 12; ++i) BOOST_CHECK_CLOSE(basis.eigenvalues[i], plain.eigenvalues[i], 1e-6);
  const Eigen::Index n = static_cast<Eigen::Index>(m.number_of_vertices());
  BOOST_CHECK_EQUAL(basis.eigenvectors.bottomRows(2).cwiseAbs().maxCoeff(), 0.);
  BOOST_CHECK_SMALL((basis.eigenvectors.topRows(n).cwiseAbs() - plain.eigenvectors.cwiseAbs()).cwiseAbs().maxCoeff(),
                    1e-6 * plain.eigenvectors.cwiseAbs().maxCoeff());
}

BOOST_AUTO_TEST_CASE(the_operator_does_not_overflow_at_extreme_scales)
{
  // Heron's product is the fourth power of the lengths: at 1e80 it overflows
  // and below 1e-80 it underflows, unless the lengths are divided first.
  const Mesh m = read(data("elephant.off"));
  const double area = TS::cotangent_laplacian(m).area;
  for (double factor : {1e80, 1e-80}) {
    const TS::Laplace_beltrami_operator op = TS::cotangent_laplacian(TS::scaled_copy(m, factor));
    BOOST_CHECK_CLOSE(op.area, area * factor * factor, 1e-9);
    BOOST_CHECK_EQUAL(op.degenerate_triangles, 0u);
  }
  auto says_scale_down = [](const std::invalid_argument& e) {
    return std::string(e.what()).find("scale the mesh down") != std::string::npos;
  };
  // Edges beyond 1e154 (their squares overflow), and an area sum beyond a double.
  BOOST_CHECK_EXCEPTION(TS::cotangent_laplacian(TS::scaled_copy(m, 1e160)), std::invalid_argument, says_scale_down);
  BOOST_CHECK_EXCEPTION(TS::cotangent_laplacian(TS::scaled_copy(m, 2e154 / std::sqrt(area))), std::invalid_argument,
                        says_scale_down);
}

BOOST_AUTO_TEST_CASE(a_basis_larger_than_the_mesh_is_refused)
{
  const Mesh m = read(data("tetrahedron.off"));
  BOOST_CHECK_THROW(TS::laplace_beltrami_basis(TS::cotangent_laplacian(m), 4), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(descriptors)

BOOST_AUTO_TEST_CASE(hks_and_wks_are_rigid_and_permutation_invariant_and_constant_on_the_sphere)
{
  const Mesh m = read(data("bunny.off"));
  std::vector<std::size_t> new_index;
  const Mesh copy = moved_reindexed_copy(m, new_index, 3);
  const auto b1 = TS::laplace_beltrami_basis(TS::cotangent_laplacian(m), 40);
  const auto b2 = TS::laplace_beltrami_basis(TS::cotangent_laplacian(copy), 40);
  const Eigen::MatrixXd h1 = TS::heat_kernel_signatures(b1, 16), h2 = TS::heat_kernel_signatures(b2, 16);
  const Eigen::MatrixXd w1 = TS::wave_kernel_signatures(b1, 16), w2 = TS::wave_kernel_signatures(b2, 16);
  double hks_difference = 0, wks_difference = 0;
  for (std::size_t i = 0; i < new_index.size(); ++i) {
    const auto j = static_cast<Eigen::Index>(new_index[i]);
    hks_difference = std::max(hks_difference, (h1.row(static_cast<Eigen::Index>(i)) - h2.row(j)).cwiseAbs().maxCoeff());
    wks_difference = std::max(wks_difference, (w1.row(static_cast<Eigen::Index>(i)) - w2.row(j)).cwiseAbs().maxCoeff());
  }
  BOOST_CHECK_SMALL(hks_difference, 1e-6 * h1.cwiseAbs().maxCoeff());
  BOOST_CHECK_SMALL(wks_difference, 1e-6 * w1.cwiseAbs().maxCoeff());
  // With 16 energies the paper's sigma would leave no room between the first
  // and the last energy: they must still differ.
  BOOST_CHECK_GT((w1.col(0) - w1.col(15)).norm(), 0.1 * w1.col(0).norm());
  BOOST_CHECK_GT((w1.col(0) - w1.col(1)).norm(), 1e-3 * w1.col(0).norm());
  // On the sphere, whose eigenspaces are complete (the basis ends at l = 3), the
  // sum of phi_i^2 over an eigenspace is (2l + 1) / area everywhere.
  const auto sphere = TS::laplace_beltrami_basis(TS::cotangent_laplacian(unit_sphere(3)), 16);
  const Eigen::MatrixXd hs = TS::heat_kernel_signatures(sphere, 5);
  for (Eigen::Index j = 0; j < hs.cols(); ++j)
    BOOST_CHECK_SMALL(hs.col(j).maxCoeff() - hs.col(j).minCoeff(), 0.02 * hs.col(j).mean());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(functional_maps)

BOOST_AUTO_TEST_CASE(row_by_row_solution_is_the_global_least_squares_minimum)
{
  // The energy ||C B - A||^2 + alpha sum (mu_j - lambda_i)^2 C_ij^2 as one
  // least-squares problem in vec(C) (row-major), solved densely.
  const int k = 6, q = 9;
  std::mt19937 random(11);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd A(k, q), B(k, q);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < q; ++j) A(i, j) = normal(random), B(i, j) = normal(random);
  Eigen::VectorXd lambda(k), mu(k);
  for (int i = 0; i < k; ++i) lambda[i] = i + 0.3 * normal(random), mu[i] = i + 0.3 * normal(random);
  lambda = lambda.cwiseAbs(), mu = mu.cwiseAbs();
  std::sort(lambda.data(), lambda.data() + k);
  const double alpha = 0.7;
  const Eigen::MatrixXd C = TS::estimate_functional_map(A, B, lambda, mu, alpha);
  const double scale = lambda[k - 1];
  Eigen::MatrixXd design = Eigen::MatrixXd::Zero(k * q + k * k, k * k);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(k * q + k * k);
  for (int i = 0; i < k; ++i)
    for (int p = 0; p < q; ++p) {
      for (int j = 0; j < k; ++j) design(i * q + p, i * k + j) = B(j, p);
      rhs[i * q + p] = A(i, p);
    }
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) design(k * q + i * k + j, i * k + j) = std::sqrt(alpha) * (mu[j] - lambda[i]) / scale;
  const Eigen::VectorXd x = design.colPivHouseholderQr().solve(rhs);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) BOOST_CHECK_SMALL(C(i, j) - x[i * k + j], 1e-8);
}

BOOST_AUTO_TEST_CASE(overflowing_descriptors_are_refused_not_turned_into_a_map_of_nans)
{
  // Descriptors of 1e200: B B^T overflows to infinity, the row systems give NaNs,
  // whose nearest neighbours would send every point to one.
  const int k = 4, q = 6;
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(k, q), B = Eigen::MatrixXd::Random(k, q);
  Eigen::VectorXd lambda(k), mu(k);
  for (int i = 0; i < k; ++i) lambda[i] = mu[i] = i;
  BOOST_CHECK_NO_THROW(TS::estimate_functional_map(A, B, lambda, mu, 0.1));
  BOOST_CHECK_THROW(TS::estimate_functional_map(1e200 * A, 1e200 * B, lambda, mu, 0.1), std::overflow_error);
}

// A rows x columns matrix of values uniform in [-1, 1].
Eigen::MatrixXd uniform_matrix(Eigen::Index rows, Eigen::Index columns, std::mt19937& random)
{
  std::uniform_real_distribution<double> uniform(-1, 1);
  Eigen::MatrixXd m(rows, columns);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = uniform(random);
  return m;
}

// The queries whose found row is farther than the brute-force nearest one:
// single precision may swap two rows at the same distance to 1e-5, no more.
int nearest_rows_disagreements(const Eigen::MatrixXd& Q, const Eigen::MatrixXd& P, const TS::Point_to_point_map& nn)
{
  int disagreements = 0;
  for (Eigen::Index i = 0; i < Q.rows(); ++i) {
    Eigen::Index best;
    const double d_best = (P.rowwise() - Q.row(i)).rowwise().squaredNorm().minCoeff(&best);
    const double d_found = (P.row(static_cast<Eigen::Index>(nn[static_cast<std::size_t>(i)])) - Q.row(i)).squaredNorm();
    if (static_cast<std::size_t>(best) != nn[static_cast<std::size_t>(i)] && d_found > d_best + 1e-5) ++disagreements;
  }
  return disagreements;
}

BOOST_AUTO_TEST_CASE(nearest_rows_agree_with_brute_force)
{
  std::mt19937 random(5);
  const Eigen::MatrixXd Q = uniform_matrix(700, 12, random), P = uniform_matrix(600, 12, random);
  BOOST_CHECK_EQUAL(nearest_rows_disagreements(Q, P, TS::nearest_rows(Q, P)), 0);
}

BOOST_AUTO_TEST_CASE(nearest_rows_over_several_chunks_of_points)
{
  // More points than one chunk of nearest_rows (16,384): the minimum is kept
  // across chunks, and an exact tie between two chunks goes to the smaller index.
  std::mt19937 random(11);
  Eigen::MatrixXd P = uniform_matrix(40000, 3, random), Q = uniform_matrix(300, 3, random);
  // Query 0 sits on two identical rows, one in the first chunk, one in the third.
  P.row(39000) = P.row(7);
  Q.row(0) = P.row(7);
  // Query 1's nearest row is only in the last chunk.
  Q.row(1) = P.row(38123);
  const TS::Point_to_point_map nn = TS::nearest_rows(Q, P);
  BOOST_CHECK_EQUAL(nn[0], 7u);
  BOOST_CHECK_EQUAL(nn[1], 38123u);
  BOOST_CHECK_EQUAL(nearest_rows_disagreements(Q, P, nn), 0);
}

BOOST_AUTO_TEST_CASE(evaluation_agrees_with_direct_distances)
{
  const Mesh m = read(data("knot.off"));
  const std::size_t n = m.number_of_vertices();
  TS::Point_to_point_map identity(n), shifted(n);
  std::iota(identity.begin(), identity.end(), std::size_t(0));
  for (std::size_t i = 0; i < n; ++i) shifted[i] = (i * 7 + 3) % n;
  const std::vector<std::size_t> src = {0, 10, 200, 1500}, tgt = {0, 10, 200, 1500}, sym = {5, 10, 100, 1600};
  const auto errors = TS::evaluate_maps(m, {identity, shifted}, src, tgt, sym,
                                        TS::parameters::distance_backend(TS::Dijkstra_distance()));
  const auto parallel_errors = TS::evaluate_maps<CGAL::Parallel_if_available_tag>(
      m, {identity, shifted}, src, tgt, sym, TS::parameters::distance_backend(TS::Dijkstra_distance()));
  for (std::size_t i = 0; i < 2; ++i) {
    BOOST_CHECK(parallel_errors[i].strict == errors[i].strict);
    BOOST_CHECK(parallel_errors[i].symmetry_aware == errors[i].symmetry_aware);
  }
  // The default (unfolded) distances: the same errors sequentially and on 1, 2 or all threads.
  const auto sequential = TS::evaluate_maps(m, {identity, shifted}, src, tgt, sym);
  for (std::size_t threads : {1, 2, 0}) {
    const auto on_threads = TS::evaluate_maps<CGAL::Parallel_if_available_tag>(
        m, {identity, shifted}, src, tgt, sym, TS::parameters::number_of_threads(threads));
    for (std::size_t i = 0; i < 2; ++i) {
      BOOST_CHECK(on_threads[i].strict == sequential[i].strict);
      BOOST_CHECK(on_threads[i].symmetry_aware == sequential[i].symmetry_aware);
    }
  }
  const double unit = std::sqrt(TS::cotangent_laplacian(m).area);
  for (std::size_t k = 0; k < src.size(); ++k) {
    BOOST_CHECK_EQUAL(errors[0].strict[k], 0.);
    std::vector<double> d(n), e(n);
    TS::geodesic_distances(m, Vertex(static_cast<Mesh::size_type>(tgt[k])), boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, m)));
    TS::geodesic_distances(m, Vertex(static_cast<Mesh::size_type>(sym[k])), boost::make_iterator_property_map(e.begin(), get(boost::vertex_index, m)));
    BOOST_CHECK_CLOSE(errors[1].strict[k] + 1, d[shifted[src[k]]] / unit + 1, 1e-9);
    BOOST_CHECK_CLOSE(errors[1].symmetry_aware[k] + 1, std::min(d[shifted[src[k]]], e[shifted[src[k]]]) / unit + 1, 1e-9);
  }
  // The default distance, Dijkstra with unfolded diagonals, on a flat square
  // where geodesics are straight, from its centre: never shorter than
  // Euclidean, never longer than Dijkstra on the edges, and much closer on
  // average (all the diagonals go one way: the edges alone miss the other
  // direction, the unfolding adds it).
  const Mesh square = unit_square(30, false);
  const std::size_t corners = square.number_of_vertices(), centre = 15 * 31 + 15;
  std::vector<std::size_t> everything(corners), from_centre(corners, centre);
  std::iota(everything.begin(), everything.end(), std::size_t(0));
  const auto unfolded = TS::evaluate_maps(square, {everything}, everything, from_centre, {});
  BOOST_CHECK(TS::evaluate_maps<CGAL::Parallel_if_available_tag>(square, {everything}, everything, from_centre, {})[0]
                  .strict == unfolded[0].strict);
  const auto edges = TS::evaluate_maps(square, {everything}, everything, from_centre, {},
                                       TS::parameters::distance_backend(TS::Dijkstra_distance()));
  double excess_unfolded = 0, excess_edges = 0;
  for (std::size_t i = 0; i < corners; ++i) {
    if (i == centre) continue;
    const Point& q = square.point(Vertex(static_cast<Mesh::size_type>(i)));
    const double euclid = std::sqrt((q.x() - 0.5) * (q.x() - 0.5) + (q.y() - 0.5) * (q.y() - 0.5)); // area 1
    BOOST_CHECK_GE(unfolded[0].strict[i], euclid * (1 - 1e-12));
    BOOST_CHECK_LE(unfolded[0].strict[i], edges[0].strict[i] * (1 + 1e-12));
    excess_unfolded += (unfolded[0].strict[i] / euclid - 1) / double(corners - 1);
    excess_edges += (edges[0].strict[i] / euclid - 1) / double(corners - 1);
  }
  BOOST_TEST_MESSAGE("flat square, mean excess over Euclidean: unfolded " << excess_unfolded << ", edges "
                                                                          << excess_edges);
  BOOST_CHECK_LT(excess_unfolded, 0.5 * excess_edges);
  const auto curve = TS::cumulative_error_curve({0.01, 0.02, 0.2, 0.3}, {0, 0.015, 0.02, 0.25});
  BOOST_CHECK(curve == std::vector<double>({0, 0.25, 0.5, 0.75}));
}

BOOST_AUTO_TEST_CASE(pipeline_recovers_the_map_of_a_moved_reindexed_copy)
{
  const Mesh m = read(data("elephant.off"));
  std::vector<std::size_t> truth;
  const Mesh copy = moved_reindexed_copy(m, truth, 7);
  const auto np = TS::parameters::basis_size(60).functional_map_size(30).zoomout_start(20).icp_iterations(5);
  const TS::Matching_shape s = TS::prepare_matching_shape(m, np);
  const TS::Matching_shape t = TS::prepare_matching_shape(copy, np);
  BOOST_CHECK_CLOSE(s.original_area, t.original_area, 1e-9);
  BOOST_CHECK_CLOSE(s.basis.area, 1.0, 1e-9);
  const TS::Matching_result r = TS::match_prepared_shapes(s, t, np);
  auto exact_fraction = [&](const TS::Point_to_point_map& map) {
    std::size_t exact = 0;
    for (std::size_t i = 0; i < map.size(); ++i) exact += map[i] == truth[i];
    return double(exact) / double(map.size());
  };
  BOOST_TEST_MESSAGE("exact: initial " << exact_fraction(r.initial) << ", icp " << exact_fraction(r.icp)
                                       << ", zoomout " << exact_fraction(r.refined));
  BOOST_CHECK_GE(exact_fraction(r.refined), 0.99);
  std::vector<std::size_t> all(m.number_of_vertices());
  std::iota(all.begin(), all.end(), std::size_t(0));
  const auto errors = TS::evaluate_maps(copy, {r.refined, truth}, all, truth, {});
  BOOST_CHECK_EQUAL(*std::max_element(errors[1].strict.begin(), errors[1].strict.end()), 0.);
  const double mean = std::accumulate(errors[0].strict.begin(), errors[0].strict.end(), 0.) / double(all.size());
  BOOST_TEST_MESSAGE("mean error of the recovered map: " << mean);
  BOOST_CHECK_LT(mean, 1e-3);

  // The one-call form: the same final map, as vertex descriptors in a vertex
  // property map, whatever the concurrency tag.
  std::vector<Vertex> images(m.number_of_vertices()), parallel_images(m.number_of_vertices());
  TS::match_shapes(m, copy, boost::make_iterator_property_map(images.begin(), get(boost::vertex_index, m)), np);
  TS::match_shapes<CGAL::Parallel_if_available_tag>(
      m, copy, boost::make_iterator_property_map(parallel_images.begin(), get(boost::vertex_index, m)), np);
  std::size_t same = 0;
  for (Vertex v : m.vertices()) same += images[v.idx()] == Vertex(static_cast<Mesh::size_type>(r.refined[v.idx()]));
  BOOST_CHECK_EQUAL(same, m.number_of_vertices());
  BOOST_CHECK(parallel_images == images);

  // Threads and progress of the preparation: the same signatures on one
  // thread; a callback told of every base vertex, and one that stops leaves a
  // shape without signatures, which matching refuses.
  const TS::Matching_shape one_thread =
      TS::prepare_matching_shape<CGAL::Parallel_if_available_tag>(m, np.number_of_threads(1));
  BOOST_CHECK(one_thread.signatures == s.signatures);
  std::size_t last_done = 0, calls = 0;
  const TS::Matching_shape watched = TS::prepare_matching_shape(
      m, np.progress_callback([&](std::size_t done, std::size_t total) {
        BOOST_CHECK_EQUAL(total, m.number_of_vertices());
        last_done = done;
        ++calls;
        return true;
      }));
  BOOST_CHECK_EQUAL(last_done, m.number_of_vertices());
  BOOST_CHECK_GT(calls, 1u);
  BOOST_CHECK(watched.signatures == s.signatures);
  const TS::Matching_shape stopped =
      TS::prepare_matching_shape(m, np.progress_callback([](std::size_t, std::size_t) { return false; }));
  BOOST_CHECK_EQUAL(stopped.signatures.size(), 0);
  BOOST_CHECK_THROW(TS::match_prepared_shapes(stopped, t, np), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(match_shapes_takes_any_triangle_mesh_and_its_vertex_maps)
{
  const Mesh m = read(data("elephant.off"));
  std::vector<std::size_t> truth;
  const Mesh copy = moved_reindexed_copy(m, truth, 5);
  const auto np = TS::parameters::basis_size(60).use_signature(false);

  // Polyhedron_3, with its default (automatically indexed) vertex index map.
  typedef CGAL::Polyhedron_3<K> Polyhedron;
  typedef boost::graph_traits<Polyhedron>::vertex_descriptor Polyhedron_vertex;
  Polyhedron source, target;
  std::vector<std::pair<Vertex, Polyhedron_vertex>> source_copy, target_copy;
  CGAL::copy_face_graph(m, source, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(source_copy)));
  CGAL::copy_face_graph(copy, target, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(target_copy)));
  auto image = get(CGAL::dynamic_vertex_property_t<Polyhedron_vertex>(), source);
  TS::match_shapes(source, target, image, np);
  auto index_in_copy = get(CGAL::dynamic_vertex_property_t<std::size_t>(), target);
  for (const auto& [v, w] : target_copy) put(index_in_copy, w, v.idx());
  std::size_t exact = 0;
  for (const auto& [v, w] : source_copy) exact += get(index_in_copy, get(image, w)) == truth[v.idx()];
  BOOST_TEST_MESSAGE("Polyhedron_3: " << exact << " of " << source_copy.size() << " vertices sent to their copy");
  BOOST_CHECK_GE(double(exact), 0.99 * double(source_copy.size()));

  // Surface_mesh with the target's points and indices from the named parameters:
  // the copy scaled by 3 (the unit-area scaling removes it) and its indices reversed.
  const std::size_t n = copy.number_of_vertices();
  std::vector<Point> scaled(n);
  for (Vertex v : copy.vertices()) scaled[v.idx()] = CGAL::ORIGIN + 3 * (copy.point(v) - CGAL::ORIGIN);
  std::vector<std::size_t> reversed(n);
  for (std::size_t i = 0; i < n; ++i) reversed[i] = n - 1 - i;
  const auto identity = get(boost::vertex_index, copy);
  std::vector<Vertex> images(m.number_of_vertices());
  TS::match_shapes(m, copy, boost::make_iterator_property_map(images.begin(), get(boost::vertex_index, m)), np,
                   TS::parameters::vertex_point_map(boost::make_iterator_property_map(scaled.begin(), identity))
                       .vertex_index_map(boost::make_iterator_property_map(reversed.begin(), identity)));
  exact = 0;
  for (Vertex v : m.vertices()) exact += images[v.idx()].idx() == truth[v.idx()];
  BOOST_TEST_MESSAGE("given point and index maps: " << exact << " of " << m.number_of_vertices());
  BOOST_CHECK_GE(double(exact), 0.99 * double(m.number_of_vertices()));
}

BOOST_AUTO_TEST_CASE(bad_named_parameters_are_refused_by_name_before_any_work)
{
  // The tetrahedron is too small for the default basis: a parameter refused
  // with its own name shows that the parameters are checked first.
  const Mesh tetrahedron = read(data("tetrahedron.off"));
  std::vector<Vertex> images(tetrahedron.number_of_vertices());
  const auto image_map = boost::make_iterator_property_map(images.begin(), get(boost::vertex_index, tetrahedron));
  auto refused = [&](const auto& np, const std::string& name) {
    for (int form = 0; form < 3; ++form) {
      try {
        if (form == 0) TS::match_shapes(tetrahedron, tetrahedron, image_map, np);
        if (form == 1) TS::prepare_matching_shape(tetrahedron, np);
        if (form == 2) TS::probe_function_counts(np);
        BOOST_ERROR(name << " accepted");
      } catch (const std::invalid_argument& e) {
        BOOST_CHECK_MESSAGE(std::string(e.what()).find(name) != std::string::npos, "\"" << e.what() << "\" does not name " << name);
      }
    }
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  refused(TS::parameters::basis_size(0), "basis_size");
  refused(TS::parameters::basis_size(std::size_t(1) << 40), "basis_size");
  refused(TS::parameters::hks_times(0), "hks_times");
  refused(TS::parameters::wks_energies(-3), "wks_energies");
  refused(TS::parameters::descriptor_stride(0), "descriptor_stride");
  refused(TS::parameters::signature_dimension(0), "signature_dimension");
  refused(TS::parameters::signature_weight(nan), "signature_weight");
  refused(TS::parameters::functional_map_size(1), "functional_map_size");
  refused(TS::parameters::basis_size(20).functional_map_size(21), "functional_map_size");
  refused(TS::parameters::commutativity_weight(-1), "commutativity_weight");
  refused(TS::parameters::commutativity_weight(nan), "commutativity_weight");
  refused(TS::parameters::descriptor_commutativity_weight(inf), "descriptor_commutativity_weight");
  refused(TS::parameters::operator_stride(0), "operator_stride");
  refused(TS::parameters::icp_iterations(-1), "icp_iterations");
  refused(TS::parameters::zoomout_start(0), "zoomout_start");
  refused(TS::parameters::zoomout_step(0), "zoomout_step");
  refused(TS::parameters::quality_samples(1), "quality_samples");
  refused(TS::parameters::candidate_basis_size(-1), "candidate_basis_size");
  refused(TS::parameters::candidate_basis_size(19), "candidate_basis_size"); // below the ZoomOut start
  refused(TS::parameters::candidate_basis_size(121), "candidate_basis_size"); // above basis_size
  refused(TS::parameters::probe_weights(std::vector<double>(59, 1.)), "probe_weights");
  std::vector<double> weights(60, 1.);
  weights[3] = -2;
  refused(TS::parameters::probe_weights(weights), "probe_weights[3]");
  weights[3] = nan;
  refused(TS::parameters::probe_weights(std::cref(weights)), "probe_weights[3]");
  // Without the signature there are 50 probe functions, and its parameters
  // matter only for the candidate that switches it on.
  BOOST_CHECK_NO_THROW(TS::probe_function_counts(TS::parameters::use_signature(false)
                                                     .compare_candidates(false)
                                                     .signature_dimension(0)
                                                     .probe_weights(std::vector<double>(50, 1.))));
  refused(TS::parameters::use_signature(false).signature_dimension(0), "signature_dimension");
  const std::array<std::size_t, 3> defaults = TS::probe_function_counts();
  BOOST_CHECK(defaults == (std::array<std::size_t, 3>{25, 25, 10}));
  // The default map size is cut to a smaller basis.
  BOOST_CHECK_NO_THROW(TS::probe_function_counts(TS::parameters::basis_size(20)));
  // The learning's own parameters.
  BOOST_CHECK_EXCEPTION(TS::learn_probe_weights({}, TS::parameters::probe_weight_regularization(-1)),
                        std::invalid_argument, [](const std::invalid_argument& e) {
                          return std::string(e.what()).find("probe_weight_regularization") != std::string::npos;
                        });
  BOOST_CHECK_EXCEPTION(TS::learn_probe_weights({}, TS::parameters::number_of_iterations(-1)), std::invalid_argument,
                        [](const std::invalid_argument& e) {
                          return std::string(e.what()).find("number_of_iterations") != std::string::npos;
                        });
}

BOOST_AUTO_TEST_CASE(probe_learning_gradient_matches_finite_differences)
{
  std::mt19937 random(3);
  std::normal_distribution<double> normal;
  // More probes than basis functions, and fewer (the systems then rest on the Laplacian term).
  for (const int q : {7, 3}) {
    std::vector<TS::internal::Probe_learning_pair_data> data(2);
    const int k = 5;
    for (auto& d : data) {
      d.A.resize(k, q), d.B.resize(k, q), d.truth.resize(k, k), d.lambda.resize(k), d.mu.resize(k);
      for (Eigen::Index i = 0; i < d.A.size(); ++i) d.A.data()[i] = normal(random), d.B.data()[i] = normal(random);
      for (Eigen::Index i = 0; i < d.truth.size(); ++i) d.truth.data()[i] = normal(random);
      for (int i = 0; i < k; ++i) d.lambda[i] = i / 4. + 0.05 * std::abs(normal(random)), d.mu[i] = i / 4.;
    }
    Eigen::VectorXd theta(q), gradient, unused;
    for (int j = 0; j < q; ++j) theta[j] = 0.5 * normal(random);
    const double value = TS::internal::probe_learning_objective(data, 0.3, 0.05, theta, gradient);
    for (int j = 0; j < q; ++j) {
      const double h = 1e-6;
      Eigen::VectorXd plus = theta, minus = theta;
      plus[j] += h, minus[j] -= h;
      const double numeric = (TS::internal::probe_learning_objective(data, 0.3, 0.05, plus, unused) -
                              TS::internal::probe_learning_objective(data, 0.3, 0.05, minus, unused)) / (2 * h);
      BOOST_CHECK_SMALL(gradient[j] - numeric, 1e-6 * (1 + std::abs(value)));
    }
  }
}

BOOST_AUTO_TEST_CASE(learned_weights_turn_down_a_probe_the_true_map_does_not_preserve)
{
  const Mesh m = read(data("elephant.off"));
  std::vector<std::size_t> truth;
  const Mesh copy = moved_reindexed_copy(m, truth, 9);
  const int basis_size = 40, k = 20;
  const auto np = TS::parameters::basis_size(basis_size).functional_map_size(k);
  const TS::Matching_shape s = TS::prepare_matching_shape(m, np);
  TS::Matching_shape t = TS::prepare_matching_shape(copy, np);
  // The least-squares map of the whole correspondence is the map's own
  // functional map (the copy is isometric: both are the same orthogonal matrix).
  std::vector<std::size_t> all(m.number_of_vertices());
  std::iota(all.begin(), all.end(), std::size_t(0));
  const Eigen::MatrixXd C = TS::functional_map_of_correspondence(s.basis, t.basis, all, truth, k);
  BOOST_CHECK_SMALL((C - TS::functional_map_of(s.basis, t.basis, truth, k)).norm(), 1e-6);
  BOOST_CHECK_SMALL((C.transpose() * C - Eigen::MatrixXd::Identity(k, k)).norm(), 1e-6);
  BOOST_CHECK_THROW(TS::functional_map_of_correspondence(s.basis, t.basis, {0, 1, 2}, {0, 1, 2}, k),
                    std::invalid_argument);
  // A map to a vertex the target does not have, or a size beyond the bases: refused, not read out of bounds.
  std::vector<std::size_t> outside = truth;
  outside[7] = copy.number_of_vertices();
  BOOST_CHECK_THROW(TS::functional_map_of(s.basis, t.basis, outside, k), std::invalid_argument);
  BOOST_CHECK_THROW(TS::functional_map_of(s.basis, t.basis, truth, basis_size + 1), std::invalid_argument);
  BOOST_CHECK_THROW(TS::functional_map_of(s.basis, t.basis, truth, 0), std::invalid_argument);

  // Signature component 3 of the target replaced by noise.
  std::mt19937 random(1);
  std::uniform_real_distribution<double> uniform(0, 1);
  for (Eigen::Index i = 0; i < t.signatures.rows(); ++i) t.signatures(i, 3) = uniform(random);
  TS::Matching_training_pair pair;
  pair.source = &s;
  pair.target = &t;
  for (std::size_t i = 0; i < all.size(); i += 3) pair.source_points.push_back(i), pair.target_points.push_back(truth[i]);
  const TS::Probe_weight_learning_result r = TS::learn_probe_weights({pair}, np);
  const std::size_t corrupted = 25 + 25 + 3;
  BOOST_REQUIRE_EQUAL(r.weights.size(), corrupted + 7);
  double lowest_other = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < r.weights.size(); ++j)
    if (j != corrupted) lowest_other = std::min(lowest_other, r.weights[j]);
  BOOST_TEST_MESSAGE("objective " << r.initial_loss << " -> " << r.final_loss << " in " << r.iterations
                                  << " iterations; corrupted probe's weight " << r.weights[corrupted]
                                  << ", lowest of the others " << lowest_other);
  BOOST_CHECK_LT(r.final_loss, r.initial_loss);
  BOOST_CHECK_LT(r.weights[corrupted], 0.8 * lowest_other);
  double mean_square = 0;
  for (double w : r.weights) mean_square += w * w / double(r.weights.size());
  BOOST_CHECK_CLOSE(mean_square, 1.0, 1e-9);

  // The weights are used as they come, and must be one per probe.
  BOOST_CHECK_NO_THROW(TS::match_prepared_shapes(s, t, np.probe_weights(r.weights)));
  std::vector<double> fewer = r.weights;
  fewer.pop_back();
  BOOST_CHECK_THROW(TS::match_prepared_shapes(s, t, np.probe_weights(fewer)), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(map_quality)

// All-pairs shortest paths of a surface graph by Floyd-Warshall: another
// algorithm than the library's Dijkstra.
std::vector<std::vector<double>> all_pairs(const TS::internal::Compact_graph& g)
{
  const std::size_t n = g.number_of_vertices();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, std::numeric_limits<double>::infinity()));
  for (std::size_t i = 0; i < n; ++i) {
    d[i][i] = 0;
    for (std::size_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e)
      d[i][g.targets[e]] = std::min(d[i][g.targets[e]], g.weights[e]);
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  return d;
}

BOOST_AUTO_TEST_CASE(quality_of_the_identity_of_a_collapse_and_of_a_scramble)
{
  const Mesh m = unit_sphere(1); // 42 vertices
  const std::size_t n = m.number_of_vertices();
  const auto np = TS::parameters::basis_size(20).functional_map_size(12).use_signature(false);
  const TS::Matching_shape s = TS::prepare_matching_shape(m, np);
  BOOST_REQUIRE(s.surface_graph);
  BOOST_CHECK_EQUAL(s.surface_graph->number_of_vertices(), n);
  TS::Point_to_point_map identity(n), collapse(n, 5), scramble(n);
  std::iota(identity.begin(), identity.end(), std::size_t(0));
  for (std::size_t i = 0; i < n; ++i) scramble[i] = (i * 11 + 4) % n; // a permutation: 11 and 42 are coprime
  const auto every_vertex = TS::parameters::quality_samples(static_cast<int>(n)).functional_map_size(12);
  const TS::Map_quality same = TS::map_quality(s, s, identity, every_vertex);
  BOOST_CHECK_SMALL(same.distortion, 1e-12); // d(x, y) and d(y, x) from two runs
  BOOST_CHECK_EQUAL(same.coverage, 1.);
  BOOST_CHECK_SMALL(same.orthogonality, 1e-9); // C = Phi^T M Phi = I
  BOOST_CHECK_SMALL(same.commutativity, 1e-9);

  // The distortion over every pair of vertices, from Floyd-Warshall.
  const std::vector<std::vector<double>> d = all_pairs(*s.surface_graph);
  auto brute_distortion = [&](const TS::Point_to_point_map& map) {
    double sum = 0;
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j, ++pairs) sum += std::abs(d[i][j] - d[map[i]][map[j]]);
    return sum / double(pairs);
  };
  for (const TS::Point_to_point_map& map : {collapse, scramble}) {
    const TS::Map_quality q = TS::map_quality(s, s, map, every_vertex);
    BOOST_CHECK_CLOSE(q.distortion, brute_distortion(map), 1e-9);
    BOOST_CHECK(TS::map_quality<CGAL::Parallel_if_available_tag>(s, s, map, every_vertex).distortion == q.distortion);
  }
  const TS::Map_quality collapsed = TS::map_quality(s, s, collapse, every_vertex);
  BOOST_CHECK_CLOSE(collapsed.coverage, 1. / double(n), 1e-12);
  BOOST_CHECK_GT(collapsed.orthogonality, 0.5); // C^T C is of rank 1
  // A permutation covers the whole target but keeps no distance.
  const TS::Map_quality scrambled = TS::map_quality(s, s, scramble, every_vertex);
  BOOST_CHECK_EQUAL(scrambled.coverage, 1.);
  BOOST_CHECK_GT(scrambled.distortion, 0.1);

  // Fewer samples: farthest-point samples, spread over the sphere, so the mean
  // stays near that over all the pairs.
  const TS::Map_quality sampled = TS::map_quality(s, s, scramble, TS::parameters::quality_samples(20));
  BOOST_CHECK_CLOSE(sampled.distortion, scrambled.distortion, 25.);

  // Refused: a shape without its graph, maps of the wrong size or out of the
  // target, too few samples, a functional map larger than the bases.
  TS::Matching_shape bare = s;
  bare.surface_graph.reset();
  BOOST_CHECK_THROW(TS::map_quality(bare, s, identity), std::invalid_argument);
  BOOST_CHECK_THROW(TS::map_quality(s, bare, identity), std::invalid_argument);
  BOOST_CHECK_THROW(TS::map_quality(s, s, TS::Point_to_point_map(n - 1, 0)), std::invalid_argument);
  BOOST_CHECK_THROW(TS::map_quality(s, s, TS::Point_to_point_map(n, n)), std::invalid_argument);
  BOOST_CHECK_THROW(TS::map_quality(s, s, identity, TS::parameters::quality_samples(1)), std::invalid_argument);
  BOOST_CHECK_THROW(TS::map_quality(s, s, identity, TS::parameters::functional_map_size(21)), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(two_components_count_the_source_distance_of_a_pair_sent_apart)
{
  // Two tetrahedra far apart: a map that swaps the components of half the
  // samples is distorted by the source distances of the pairs it separates.
  const Mesh m = read(data("two_tetrahedra.off"));
  const std::size_t n = m.number_of_vertices();
  const TS::Matching_shape s = TS::prepare_matching_shape(m, TS::parameters::basis_size(4).functional_map_size(2)
                                                                  .use_signature(false));
  const std::vector<std::vector<double>> d = all_pairs(*s.surface_graph);
  TS::Point_to_point_map map(n);
  for (std::size_t i = 0; i < n; ++i) map[i] = i < 4 ? i : 0; // the second tetrahedron onto vertex 0
  double sum = 0;
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!std::isfinite(d[i][j])) continue; // across the source's components: not compared
      ++pairs;
      sum += std::isfinite(d[map[i]][map[j]]) ? std::abs(d[i][j] - d[map[i]][map[j]]) : d[i][j];
    }
  const TS::Map_quality q =
      TS::map_quality(s, s, map, TS::parameters::quality_samples(static_cast<int>(n)).functional_map_size(2));
  BOOST_CHECK_CLOSE(q.distortion, sum / double(pairs), 1e-9);
  BOOST_CHECK_CLOSE(q.coverage, 4. / double(n), 1e-12);
}

BOOST_AUTO_TEST_CASE(the_candidate_of_widest_coverage_among_the_least_distorted_is_chosen)
{
  const Mesh m = read(data("elephant.off"));
  std::vector<std::size_t> truth;
  const Mesh copy = moved_reindexed_copy(m, truth, 11);
  const auto np = TS::parameters::basis_size(40).functional_map_size(20);
  const TS::Matching_shape s = TS::prepare_matching_shape(m, np), t = TS::prepare_matching_shape(copy, np);
  auto check_choice = [&](const TS::Matching_result& r, const TS::Matching_shape& target, bool screened = false) {
    BOOST_REQUIRE(r.chosen < r.candidates.size());
    double least = r.candidates[0].quality.distortion;
    for (const auto& c : r.candidates) least = std::min(least, c.quality.distortion);
    // The rule, from the candidates' own scores: the widest coverage among the least distorted.
    std::size_t expected = r.candidates.size();
    for (std::size_t i = 0; i < r.candidates.size(); ++i)
      if (r.candidates[i].quality.distortion <= 1.5 * least &&
          (expected == r.candidates.size() ||
           r.candidates[i].quality.coverage > r.candidates[expected].quality.coverage))
        expected = i;
    BOOST_CHECK_EQUAL(r.chosen, expected);
    if (!screened) BOOST_CHECK(r.final_map() == r.candidates[r.chosen].map);
    // Each candidate's quality is that of its map, as map_quality() gives it.
    for (const auto& c : r.candidates)
      BOOST_CHECK_EQUAL(c.quality.coverage, TS::map_quality(s, target, c.map).coverage);
  };
  const TS::Matching_result r = TS::match_prepared_shapes(s, t, np);
  std::vector<std::string> names;
  for (const auto& c : r.candidates) names.push_back(c.name);
  BOOST_TEST_MESSAGE("candidates: " << names.size() << ", chosen " << names[r.chosen]);
  BOOST_REQUIRE_GE(names.size(), 2u);
  BOOST_CHECK_EQUAL(names[0], "signature");
  BOOST_CHECK_EQUAL(names[1], "no signature");
  check_choice(r, t);
  std::size_t exact = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) exact += r.final_map()[i] == truth[i];
  BOOST_CHECK_GE(double(exact), 0.99 * double(truth.size()));
  BOOST_CHECK_GT(r.quality.coverage, 0.98);
  BOOST_CHECK_LT(r.quality.distortion, 1e-3);

  // The same choice whatever the concurrency tag; one candidate without the
  // comparison, the first one of the comparison.
  const TS::Matching_result parallel = TS::match_prepared_shapes<CGAL::Parallel_if_available_tag>(s, t, np);
  BOOST_CHECK(parallel.final_map() == r.final_map());
  BOOST_CHECK_EQUAL(parallel.chosen, r.chosen);
  const TS::Matching_result single = TS::match_prepared_shapes(s, t, np.compare_candidates(false));
  BOOST_REQUIRE_EQUAL(single.candidates.size(), 1u);
  BOOST_CHECK(single.final_map() == r.candidates[0].map);
  BOOST_CHECK_EQUAL(single.quality.coverage, r.candidates[0].quality.coverage);

  // With probe weights, each setting also with unit weights; without the
  // signature, the other candidate has it (the shapes carry it).
  const std::array<std::size_t, 3> counts = TS::probe_function_counts(np);
  const std::vector<double> weights(counts[0] + counts[1] + counts[2], 1.5);
  const TS::Matching_result weighted = TS::match_prepared_shapes(s, t, np.probe_weights(weights));
  BOOST_REQUIRE_GE(weighted.candidates.size(), 4u);
  BOOST_CHECK_EQUAL(weighted.candidates[0].name, "signature, given weights");
  BOOST_CHECK_EQUAL(weighted.candidates[1].name, "no signature, given weights");
  BOOST_CHECK_EQUAL(weighted.candidates[2].name, "signature, unit weights");
  BOOST_CHECK_EQUAL(weighted.candidates[3].name, "no signature, unit weights");
  check_choice(weighted, t);
  const TS::Matching_result without = TS::match_prepared_shapes(s, t, np.use_signature(false));
  BOOST_REQUIRE_GE(without.candidates.size(), 2u);
  BOOST_CHECK_EQUAL(without.candidates[1].name, "signature");
  // That candidate has the signature_dimension given: it is the map of the
  // signature of that dimension.  On a stretched copy, where the probes decide
  // the map (a rigid copy is matched exactly by any of them).
  Mesh stretched = copy;
  for (const Vertex v : vertices(stretched)) {
    const Point p = stretched.point(v);
    stretched.point(v) = Point(1.6 * p.x(), p.y(), 0.8 * p.z());
  }
  const TS::Matching_shape u = TS::prepare_matching_shape(stretched, np);
  const auto unrefined = np.use_zoomout(false);
  const TS::Matching_result switched =
      TS::match_prepared_shapes(s, u, unrefined.use_signature(false).signature_dimension(4));
  BOOST_REQUIRE_GE(switched.candidates.size(), 2u);
  const TS::Matching_result four =
      TS::match_prepared_shapes(s, u, unrefined.signature_dimension(4).compare_candidates(false));
  const TS::Matching_result ten = TS::match_prepared_shapes(s, u, unrefined.compare_candidates(false));
  BOOST_CHECK(switched.candidates[1].map == four.final_map());
  BOOST_CHECK(four.final_map() != ten.final_map());

  // Candidates refined and compared on 25 functions (on the stretched copy,
  // where the basis size changes the maps): each is the map of a basis of 25,
  // and the chosen one's ZoomOut goes on to 40 from its map.
  const TS::Matching_result screened = TS::match_prepared_shapes(s, u, np.candidate_basis_size(25));
  const TS::Matching_result whole = TS::match_prepared_shapes(s, u, np);
  BOOST_REQUIRE_EQUAL(screened.candidates.size(), whole.candidates.size());
  check_choice(screened, u, true);
  const TS::Point_to_point_map first_of_25 =
      TS::match_prepared_shapes(s, u, np.basis_size(25).compare_candidates(false)).final_map();
  BOOST_CHECK(screened.candidates[0].map == first_of_25);
  BOOST_CHECK(first_of_25 != whole.candidates[0].map);
  const TS::Point_to_point_map& start = screened.candidates[screened.chosen].map;
  BOOST_CHECK(screened.final_map() ==
              TS::zoomout_refine(s.basis, u.basis, TS::functional_map_of(s.basis, u.basis, start, 25), 25, 40, 5));
  BOOST_CHECK_EQUAL(screened.quality.distortion, TS::map_quality(s, u, screened.final_map()).distortion);
  BOOST_CHECK_EQUAL(screened.quality.coverage, TS::map_quality(s, u, screened.final_map()).coverage);

  // A refined given map carries its quality; a shape without its graph is refused.
  const TS::Matching_result refined = TS::refine_point_to_point_map(s, t, truth, np);
  BOOST_CHECK_EQUAL(refined.candidates.size(), 1u);
  BOOST_CHECK_GT(refined.quality.coverage, 0.98);
  TS::Matching_shape bare = t;
  bare.surface_graph.reset();
  BOOST_CHECK_THROW(TS::match_prepared_shapes(s, bare, np), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(a_symmetric_target_gets_a_flipped_candidate)
{
  // An elongated, bent ellipsoid with one mirror symmetry (y -> -y), intrinsic:
  // the probes have no energy on the eigenfunctions it negates (fewer than half
  // of the first ones, as on an animal), and the flip of the first candidate is
  // another near-isometry, which covers the target as well.
  Mesh m = unit_sphere(3);
  for (Vertex v : m.vertices()) {
    const Point& p = m.point(v);
    m.point(v) = Point(p.x() + 0.2 * p.x() * p.x(), 0.35 * p.y(), 0.3 * p.z() + 0.3 * p.x() * p.x());
  }
  std::vector<std::size_t> truth;
  const Mesh copy = moved_reindexed_copy(m, truth, 3);
  const auto np = TS::parameters::basis_size(30).functional_map_size(12).zoomout_start(12).use_signature(false);
  const TS::Matching_shape s = TS::prepare_matching_shape(m, np), t = TS::prepare_matching_shape(copy, np);
  const TS::Matching_result r = TS::match_prepared_shapes(s, t, np);
  BOOST_REQUIRE_GE(r.candidates.size(), 2u);
  const TS::Matching_candidate& flipped = r.candidates.back();
  BOOST_CHECK_EQUAL(flipped.name, "no signature, flipped");
  BOOST_CHECK_GT(flipped.quality.coverage, 0.9);
  BOOST_CHECK_LT(flipped.quality.distortion, 0.02);

  // The signs found are those of the mirror: phi_j(mirror(x)) = sign_j phi_j(x).
  const std::size_t n = m.number_of_vertices();
  std::vector<std::size_t> mirror(n);
  for (Vertex v : m.vertices()) {
    const Point& p = m.point(v);
    double best = std::numeric_limits<double>::infinity();
    for (Vertex w : m.vertices()) {
      const Point& q = m.point(w);
      const double d = CGAL::squared_distance(q, Point(p.x(), -p.y(), p.z()));
      if (d < best) {
        best = d;
        mirror[v.idx()] = w.idx();
      }
    }
    BOOST_REQUIRE_SMALL(best, 1e-20); // the subdivided icosahedron is mirror symmetric
  }
  const TS::internal::Matching_parameters p = TS::internal::matching_parameters(np);
  const Eigen::MatrixXd B = TS::spectral_coefficients(s.basis, 12, TS::internal::probe_functions(s, p));
  const Eigen::VectorXd signs = TS::internal::symmetry_signs(B);
  BOOST_REQUIRE_EQUAL(signs.size(), 12);
  std::size_t antisymmetric = 0;
  for (Eigen::Index j = 0; j < 12; ++j) {
    double same = 0, norm = 0;
    for (std::size_t x = 0; x < n; ++x) {
      const double here = s.basis.eigenvectors(static_cast<Eigen::Index>(x), j);
      same += here * s.basis.eigenvectors(static_cast<Eigen::Index>(mirror[x]), j);
      norm += here * here;
    }
    BOOST_CHECK_CLOSE(std::abs(same / norm), 1., 1e-3); // simple eigenvalues: each function is (anti)symmetric
    BOOST_CHECK_EQUAL(signs[j], same > 0 ? 1. : -1.);
    antisymmetric += same < 0;
  }
  BOOST_CHECK_GT(antisymmetric, 0u);
  BOOST_TEST_MESSAGE("ellipsoid: first distortion " << r.candidates[0].quality.distortion << ", flipped "
                                                      << flipped.quality.distortion);
}

BOOST_AUTO_TEST_SUITE_END()
