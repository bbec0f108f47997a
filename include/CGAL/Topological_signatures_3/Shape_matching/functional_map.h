// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_FUNCTIONAL_MAP_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_FUNCTIONAL_MAP_H

// Functional maps (Ovsjanikov et al. 2012) between a source S and a target T.
// Convention: a point-to-point map pi: S -> T pulls functions on T back to S,
// f -> f o pi; in the truncated bases this is the functional map C (k_S x k_T)
// with Phi_S C ~ Pi Phi_T, where Pi is the n_S x n_T matrix of pi.  Hence
// C = Phi_S^T M_S Pi Phi_T for a known pi, and, since C is close to orthogonal
// for a near-isometry, Phi_S ~ Pi Phi_T C^T: pi(x) is the nearest row of
// Phi_T C^T to the row x of Phi_S.

#include <CGAL/Topological_signatures_3/Shape_matching/Laplace_beltrami_basis.h>

#include <CGAL/tags.h>

#include <Eigen/Dense>
#include <Eigen/SVD>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Matching
/// A point-to-point map by vertex indices: entry `x` is the index of the image
/// of the source vertex of index `x` (the indices of the vertex index maps the
/// shapes were prepared with).
typedef std::vector<std::size_t> Point_to_point_map;

namespace internal {

// `k` basis functions and a function with `rows` values, checked against `basis`.
inline void check_basis_functions(const Laplace_beltrami_basis& basis, Eigen::Index k, Eigen::Index rows,
                                  const char* who)
{
  if (k < 0 || k > basis.eigenvectors.cols() || rows != basis.eigenvectors.rows())
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(k) + " functions of a basis of " +
                                std::to_string(basis.eigenvectors.cols()) + ", or not one value per vertex");
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Matching
/// The coefficients of functions (columns of `f`) on the first `k` basis
/// functions: `Phi_k^T M f`, the `M`-orthogonal projection.
/// Throws `std::invalid_argument` unless `0 <= k <=` the basis size and `f` has
/// one row per vertex.
inline Eigen::MatrixXd spectral_coefficients(const Laplace_beltrami_basis& basis, Eigen::Index k,
                                             const Eigen::MatrixXd& f)
{
  internal::check_basis_functions(basis, k, f.rows(), "spectral_coefficients");
  return basis.eigenvectors.leftCols(k).transpose() * (basis.mass * f);
}

namespace internal {

// The first k eigenvalues of source and target divided by lambda_k of the
// source, so that the commutativity weight does not depend on the scale or k.
inline void normalized_eigenvalues(const Eigen::VectorXd& source_eigenvalues, const Eigen::VectorXd& target_eigenvalues,
                                   Eigen::Index k, Eigen::VectorXd& lambda, Eigen::VectorXd& mu)
{
  const double scale = source_eigenvalues[k - 1] > 0 ? source_eigenvalues[k - 1] : 1.;
  lambda = source_eigenvalues.head(k) / scale;
  mu = target_eigenvalues.head(k) / scale;
}

// The factorized k x k systems of the rows of C in the separable energy:
// row i solves (B B^T + alpha diag((mu_j - lambda_i)^2)) c_i = B a_i.
inline std::vector<Eigen::LDLT<Eigen::MatrixXd>> separable_row_systems(const Eigen::MatrixXd& BBt,
                                                                      const Eigen::VectorXd& lambda,
                                                                      const Eigen::VectorXd& mu, double alpha)
{
  std::vector<Eigen::LDLT<Eigen::MatrixXd>> rows;
  const Eigen::Index k = BBt.rows();
  // Tikhonov floor: keeps the systems definite when the probes do not span the basis.
  const double floor = 1e-12 * std::max(1., BBt.diagonal().maxCoeff());
  for (Eigen::Index i = 0; i < k; ++i) {
    Eigen::MatrixXd system = BBt;
    system.diagonal() += alpha * (mu.array() - lambda[i]).square().matrix();
    system.diagonal().array() += floor;
    rows.emplace_back(system);
  }
  return rows;
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Matching
/// The functional map `C` (`k x k`) minimizing
/// `||C B - A||^2 + alpha sum_ij (mu_j - lambda_i)^2 C_ij^2`: descriptor
/// preservation (`A`, `B`: the coefficients of corresponding probe functions on
/// the source and the target, `k x q`) and commutativity with the Laplacians
/// (`lambda`, `mu`: the source and target eigenvalues, here divided by
/// `lambda_k` of the source so that `alpha` does not depend on the scale or `k`).
/// Both terms split over the rows of `C`: row `i` solves the `k x k` system
/// `(B B^T + alpha diag((mu_j - lambda_i)^2)) c_i = B a_i`, exactly.  With
/// `beta > 0` and the multiplication operators `X_f` (source) and `Y_f`
/// (target) of probe functions (see `multiplication_operator()`), the
/// descriptor-commutativity term `beta sum_f ||C Y_f - X_f C||^2` is added.
inline Eigen::MatrixXd estimate_functional_map(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                               const Eigen::VectorXd& source_eigenvalues,
                                               const Eigen::VectorXd& target_eigenvalues, double alpha,
                                               const std::vector<Eigen::MatrixXd>& source_operators = {},
                                               const std::vector<Eigen::MatrixXd>& target_operators = {},
                                               double beta = 0)
{
  const Eigen::Index k = A.rows();
  if (B.rows() != k || A.cols() != B.cols() || source_eigenvalues.size() < k || target_eigenvalues.size() < k ||
      source_operators.size() != target_operators.size())
    throw std::invalid_argument("estimate_functional_map: inconsistent sizes");
  for (std::size_t f = 0; f < source_operators.size(); ++f)
    if (source_operators[f].rows() != k || source_operators[f].cols() != k || target_operators[f].rows() != k ||
        target_operators[f].cols() != k)
      throw std::invalid_argument("estimate_functional_map: a multiplication operator is not k x k");
  Eigen::VectorXd lambda, mu;
  internal::normalized_eigenvalues(source_eigenvalues, target_eigenvalues, k, lambda, mu);
  const Eigen::MatrixXd BBt = B * B.transpose();
  const Eigen::MatrixXd BAt = B * A.transpose(); // column i: B a_i
  const std::vector<Eigen::LDLT<Eigen::MatrixXd>> rows = internal::separable_row_systems(BBt, lambda, mu, alpha);
  Eigen::MatrixXd C(k, k);
  for (Eigen::Index i = 0; i < k; ++i) C.row(i) = rows[static_cast<std::size_t>(i)].solve(BAt.col(i)).transpose();
  // Descriptors or a weight so large that their squares overflow give a map of
  // NaNs, whose nearest-neighbour conversion would send every point to one.
  auto check_finite = [](const Eigen::MatrixXd& M) {
    if (!M.allFinite())
      throw std::overflow_error("estimate_functional_map: the map is not finite (descriptors, probe weights or alpha "
                                "so large that their squares overflow)");
  };
  check_finite(C);
  if (beta <= 0 || source_operators.empty()) return C;

  // With the descriptor-commutativity term beta sum_f ||C Y_f - X_f C||^2
  // (Nogneng, Ovsjanikov 2017; X_f, Y_f symmetric) the rows couple: conjugate
  // gradients on the normal equations H(C) = A B^T, preconditioned by the exact
  // inverse of the separable part, from the separable solution.
  Eigen::MatrixXd W(k, k);
  for (Eigen::Index i = 0; i < k; ++i) W.row(i) = alpha * (mu.array() - lambda[i]).square().matrix().transpose();
  auto H = [&](const Eigen::MatrixXd& V) {
    Eigen::MatrixXd out = V * BBt + W.cwiseProduct(V);
    for (std::size_t f = 0; f < source_operators.size(); ++f) {
      const Eigen::MatrixXd R = V * target_operators[f] - source_operators[f] * V;
      out += beta * (R * target_operators[f] - source_operators[f] * R);
    }
    return out;
  };
  auto precondition = [&](const Eigen::MatrixXd& R) {
    Eigen::MatrixXd Z(k, k);
    for (Eigen::Index i = 0; i < k; ++i)
      Z.row(i) = rows[static_cast<std::size_t>(i)].solve(R.row(i).transpose()).transpose();
    return Z;
  };
  const Eigen::MatrixXd G = A * B.transpose();
  Eigen::MatrixXd R = G - H(C), Z = precondition(R), P = Z;
  double rz = (R.array() * Z.array()).sum();
  // A relative residual of 1e-6 in the preconditioned norm: far below what moves
  // the point-to-point map, in a few dozen iterations.
  const double target = 1e-12 * std::max(1e-300, (G.array() * precondition(G).array()).sum());
  for (int it = 0; it < 500 && rz > target; ++it) {
    const Eigen::MatrixXd HP = H(P);
    const double step = rz / (P.array() * HP.array()).sum();
    C += step * P;
    R -= step * HP;
    Z = precondition(R);
    const double rz_next = (R.array() * Z.array()).sum();
    P = Z + (rz_next / rz) * P;
    rz = rz_next;
  }
  check_finite(C);
  return C;
}

/// \ingroup PkgTopologicalSignatures3Matching
/// The multiplication operator of a function `f` in the first `k` basis
/// functions: `Phi_k^T M diag(f) Phi_k` (symmetric), for the
/// descriptor-commutativity term of `estimate_functional_map()`.
/// Throws `std::invalid_argument` unless `0 <= k <=` the basis size and `f` has
/// one entry per vertex.
inline Eigen::MatrixXd multiplication_operator(const Laplace_beltrami_basis& basis, Eigen::Index k,
                                               const Eigen::VectorXd& f)
{
  internal::check_basis_functions(basis, k, f.size(), "multiplication_operator");
  const Eigen::VectorXd weights = basis.mass.diagonal().cwiseProduct(f);
  return basis.eigenvectors.leftCols(k).transpose() * (weights.asDiagonal() * basis.eigenvectors.leftCols(k));
}

/// \ingroup PkgTopologicalSignatures3Matching
/// For each row of `query`, the index of the nearest row of `points`
/// (Euclidean), ties to the smallest index.  Brute force by blocks of matrix
/// products in single precision (`|q|^2 - 2 q.p + |p|^2`): in 30 to 200
/// dimensions a kd-tree prunes little.  A block is 256 query rows against at
/// most 16,384 rows of `points` (16 MB per thread), whatever the size of
/// `points`.
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), or
///         `CGAL::Parallel_tag` for the blocks in parallel (needs TBB); the result
///         does not depend on it.
template <typename ConcurrencyTag = CGAL::Sequential_tag>
Point_to_point_map nearest_rows(const Eigen::MatrixXd& query, const Eigen::MatrixXd& points)
{
  if (query.cols() != points.cols()) throw std::invalid_argument("nearest_rows: dimensions differ");
  if (points.rows() == 0 && query.rows() > 0) throw std::invalid_argument("nearest_rows: no point to be nearest");
  const Eigen::MatrixXf P = points.cast<float>();
  const Eigen::VectorXf p_norms = P.rowwise().squaredNorm();
  const Eigen::MatrixXf Q = query.cast<float>();
  const Eigen::Index n = Q.rows(), m = P.rows(), block = 256, chunk = 16384;
  Point_to_point_map result(static_cast<std::size_t>(n));
  auto run = [&](Eigen::Index begin, Eigen::Index end) {
    std::vector<float> best(static_cast<std::size_t>(end - begin), std::numeric_limits<float>::infinity());
    // Chunks in increasing order, replaced only by a strictly smaller distance:
    // ties stay with the smallest index.
    for (Eigen::Index first = 0; first < m; first += chunk) {
      const Eigen::Index size = std::min(chunk, m - first);
      const Eigen::MatrixXf d =
          (-2.f * (Q.middleRows(begin, end - begin) * P.middleRows(first, size).transpose())).rowwise() +
          p_norms.segment(first, size).transpose();
      for (Eigen::Index r = 0; r < d.rows(); ++r) {
        Eigen::Index at;
        const float value = d.row(r).minCoeff(&at);
        if (first == 0 || value < best[static_cast<std::size_t>(r)]) {
          best[static_cast<std::size_t>(r)] = value;
          result[static_cast<std::size_t>(begin + r)] = static_cast<std::size_t>(first + at);
        }
      }
    }
  };
  // The same blocks whatever the tag: a row's distances do not depend on it.
  const Eigen::Index blocks = (n + block - 1) / block;
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
#else
  if constexpr (std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value) {
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, blocks), [&](const tbb::blocked_range<Eigen::Index>& r) {
      for (Eigen::Index b = r.begin(); b != r.end(); ++b) run(b * block, std::min(n, (b + 1) * block));
    });
    return result;
  }
#endif
  for (Eigen::Index b = 0; b < blocks; ++b) run(b * block, std::min(n, (b + 1) * block));
  return result;
}

/// \ingroup PkgTopologicalSignatures3Matching
/// The point-to-point map `S -> T` of a functional map `C` (`k_S x k_T`):
/// `pi(x)` is the target vertex whose row of `Phi_T C^T` is nearest to the row `x`
/// of `Phi_S`.  Throws `std::invalid_argument` when `C` is larger than the bases.
/// \tparam ConcurrencyTag as for `nearest_rows()`.
template <typename ConcurrencyTag = CGAL::Sequential_tag>
Point_to_point_map point_to_point_map(const Laplace_beltrami_basis& source, const Laplace_beltrami_basis& target,
                                      const Eigen::MatrixXd& C)
{
  if (C.rows() > source.eigenvectors.cols() || C.cols() > target.eigenvectors.cols())
    throw std::invalid_argument("point_to_point_map: a " + std::to_string(C.rows()) + " x " + std::to_string(C.cols()) +
                                " functional map for bases of " + std::to_string(source.eigenvectors.cols()) + " and " +
                                std::to_string(target.eigenvectors.cols()) + " functions");
  return nearest_rows<ConcurrencyTag>(source.eigenvectors.leftCols(C.rows()),
                                      target.eigenvectors.leftCols(C.cols()) * C.transpose());
}

/// \ingroup PkgTopologicalSignatures3Matching
/// The functional map (`k x k`) of a point-to-point map: `Phi_S^T M_S Pi Phi_T`.
/// Throws `std::invalid_argument` unless `map` has one target vertex per source
/// vertex and `1 <= k <=` the size of both bases.
inline Eigen::MatrixXd functional_map_of(const Laplace_beltrami_basis& source, const Laplace_beltrami_basis& target,
                                         const Point_to_point_map& map, Eigen::Index k)
{
  if (map.size() != static_cast<std::size_t>(source.eigenvectors.rows()))
    throw std::invalid_argument("functional_map_of: the map does not have one entry per source vertex");
  if (k < 1 || k > std::min(source.eigenvectors.cols(), target.eigenvectors.cols()))
    throw std::invalid_argument("functional_map_of: the size " + std::to_string(k) + " is not that of both bases");
  for (std::size_t x = 0; x < map.size(); ++x)
    if (map[x] >= static_cast<std::size_t>(target.eigenvectors.rows()))
      throw std::invalid_argument("functional_map_of: source vertex " + std::to_string(x) + " is sent to " +
                                  std::to_string(map[x]) + ", not a target vertex");
  Eigen::MatrixXd pulled(static_cast<Eigen::Index>(map.size()), k);
  for (std::size_t x = 0; x < map.size(); ++x) pulled.row(static_cast<Eigen::Index>(x)) = target.eigenvectors.row(
      static_cast<Eigen::Index>(map[x])).head(k);
  return spectral_coefficients(source, k, pulled);
}

/// \ingroup PkgTopologicalSignatures3Matching
/// Iterative closest point in the spectral domain (Ovsjanikov et al. 2012,
/// Section 6.1): alternates the point-to-point map of `C` and the orthogonal `C`
/// nearest to it (Procrustes: `C^T = U V^T` for `Phi_T[pi]^T M_S Phi_S = U S V^T`),
/// `iterations` times or until the map stops changing.  `C` is square.
/// \tparam ConcurrencyTag as for `nearest_rows()`.
template <typename ConcurrencyTag = CGAL::Sequential_tag>
Eigen::MatrixXd icp_refine(const Laplace_beltrami_basis& source, const Laplace_beltrami_basis& target,
                           Eigen::MatrixXd C, int iterations)
{
  const Eigen::Index k = C.rows();
  Point_to_point_map previous;
  for (int it = 0; it < iterations; ++it) {
    const Point_to_point_map map = point_to_point_map<ConcurrencyTag>(source, target, C);
    if (map == previous) break;
    const Eigen::MatrixXd cross = functional_map_of(source, target, map, k).transpose(); // Phi_T[pi]^T M_S Phi_S
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
    C = (svd.matrixU() * svd.matrixV().transpose()).transpose();
    previous = map;
  }
  return C;
}

/// \ingroup PkgTopologicalSignatures3Matching
/// ZoomOut (Melzi et al. 2019): from a square functional map of size `k0`
/// (the top-left block of `C`), alternately takes the point-to-point map and the
/// functional map of that map one `step` larger, up to `k_max`; returns the
/// point-to-point map of the last, `k_max x k_max`, functional map.
/// \tparam ConcurrencyTag as for `nearest_rows()`.
template <typename ConcurrencyTag = CGAL::Sequential_tag>
Point_to_point_map zoomout_refine(const Laplace_beltrami_basis& source, const Laplace_beltrami_basis& target,
                                  const Eigen::MatrixXd& C, Eigen::Index k0, Eigen::Index k_max, Eigen::Index step)
{
  if (k0 < 1 || k0 > std::min(C.rows(), C.cols()) || step < 1 ||
      k_max > std::min<Eigen::Index>(source.eigenvectors.cols(), target.eigenvectors.cols()))
    throw std::invalid_argument("zoomout_refine: sizes out of range");
  Eigen::MatrixXd current = C.topLeftCorner(k0, k0);
  for (Eigen::Index k = k0; k < k_max;) {
    const Point_to_point_map map = point_to_point_map<ConcurrencyTag>(source, target, current);
    k = std::min(k_max, k + step);
    current = functional_map_of(source, target, map, k);
  }
  return point_to_point_map<ConcurrencyTag>(source, target, current);
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_FUNCTIONAL_MAP_H
