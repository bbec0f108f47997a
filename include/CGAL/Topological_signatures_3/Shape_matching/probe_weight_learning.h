// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_PROBE_WEIGHT_LEARNING_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_PROBE_WEIGHT_LEARNING_H

// Weights of the probe functions learned on training pairs with a known
// correspondence, in the spirit of Corman, Ovsjanikov, Chambolle (2014): the
// weights for which the functional maps estimated from the weighted probes come
// closest to the true functional maps of the training pairs.

#include <CGAL/Topological_signatures_3/Shape_matching/functional_map.h>
#include <CGAL/Topological_signatures_3/Shape_matching/internal/matching_parameters.h>
#include <CGAL/Topological_signatures_3/Shape_matching/match_shapes.h>
#include <CGAL/Topological_signatures_3/parameters.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <deque>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Matching
/// The functional map (`k x k`, the convention of `functional_map.h`) of a
/// correspondence known at some points: `source_points[i]` corresponds to
/// `target_points[i]`; the least-squares solution of
/// `Phi_S[source_points] C = Phi_T[target_points]` (unweighted: every point
/// counts the same, whatever its area; with all the vertices of a near-isometric
/// pair it is close to `functional_map_of()` of the map).  Needs at least `k`
/// points whose basis rows span the first `k` functions.
inline Eigen::MatrixXd functional_map_of_correspondence(const Laplace_beltrami_basis& source,
                                                        const Laplace_beltrami_basis& target,
                                                        const std::vector<std::size_t>& source_points,
                                                        const std::vector<std::size_t>& target_points, Eigen::Index k)
{
  if (source_points.size() != target_points.size())
    throw std::invalid_argument("functional_map_of_correspondence: the two point lists have different sizes");
  if (k < 1 || k > static_cast<Eigen::Index>(source.size()) || k > static_cast<Eigen::Index>(target.size()))
    throw std::invalid_argument("functional_map_of_correspondence: k out of range");
  if (source_points.size() < static_cast<std::size_t>(k))
    throw std::invalid_argument("functional_map_of_correspondence: " + std::to_string(source_points.size()) +
                                " points for a " + std::to_string(k) + " x " + std::to_string(k) + " map");
  const Eigen::Index m = static_cast<Eigen::Index>(source_points.size());
  Eigen::MatrixXd S(m, k), T(m, k);
  for (Eigen::Index i = 0; i < m; ++i) {
    const std::size_t s = source_points[static_cast<std::size_t>(i)], t = target_points[static_cast<std::size_t>(i)];
    if (s >= static_cast<std::size_t>(source.eigenvectors.rows()) ||
        t >= static_cast<std::size_t>(target.eigenvectors.rows()))
      throw std::invalid_argument("functional_map_of_correspondence: a point index is out of range");
    S.row(i) = source.eigenvectors.row(static_cast<Eigen::Index>(s)).head(k);
    T.row(i) = target.eigenvectors.row(static_cast<Eigen::Index>(t)).head(k);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(S);
  if (qr.rank() < k)
    throw std::invalid_argument("functional_map_of_correspondence: the points do not determine the map (rank " +
                                std::to_string(qr.rank()) + " < " + std::to_string(k) + ")");
  return qr.solve(T);
}

/// \ingroup PkgTopologicalSignatures3Matching
/// A training pair for `learn_probe_weights()`: two prepared shapes and their
/// correspondence at some points (`source_points[i]` to `target_points[i]`,
/// vertex indices as in `Point_to_point_map`).  The shapes are not copied: they must outlive the call.
struct Matching_training_pair
{
  const Matching_shape* source = nullptr;
  const Matching_shape* target = nullptr;
  std::vector<std::size_t> source_points, target_points;
};

/// \ingroup PkgTopologicalSignatures3Matching
/// What `learn_probe_weights()` found.
struct Probe_weight_learning_result
{
  std::vector<double> weights;  ///< one per probe function, in the order of `probe_weights` (HKS, WKS, signature)
  double initial_loss = 0;      ///< the objective at unit weights ...
  double final_loss = 0;        ///< ... and at the learned ones
  int iterations = 0;           ///< quasi-Newton iterations taken
};

namespace internal {

// The data of one training pair for the learning objective.
struct Probe_learning_pair_data
{
  Eigen::MatrixXd A, B;          // k x q coefficients of the unit probes on source and target
  Eigen::VectorXd lambda, mu;    // normalized eigenvalues (see normalized_eigenvalues())
  Eigen::MatrixXd truth;         // k x k true functional map
};

// exp(theta_j) / mean(exp(theta)), of mean 1, computed without overflow.
inline Eigen::VectorXd squared_probe_weights(const Eigen::VectorXd& theta)
{
  const Eigen::ArrayXd e = (theta.array() - theta.maxCoeff()).exp();
  return (e / e.mean()).matrix();
}

// Mean over the pairs of ||C(s) - C_true||_F^2, C(s) the separable estimate
// (descriptor preservation and Laplacian commutativity) from the probes with
// weights s_j = exp(theta_j) on their squared residuals, plus rho |theta|^2;
// and its gradient in theta.  Row i of C solves S_i c_i = B diag(s) a_i with
// S_i = B diag(s) B^T + alpha D_i, so dc_i/ds_j = S_i^{-1} b_j (a_ij - b_j . c_i)
// and dL/ds_j = 2 sum_i (u_i . b_j) (a_ij - b_j . c_i), u_i = S_i^{-1} (c_i - g_i).
// (The Tikhonov floor of the systems, 1e-12 of their largest diagonal entry, is
// left out of the derivative.)  The scale of s is free here: it sets the balance
// of the two terms in this model, which learn_probe_weights() then leaves out.
inline double probe_learning_objective(const std::vector<Probe_learning_pair_data>& pairs, double alpha, double rho,
                                       const Eigen::VectorXd& theta, Eigen::VectorXd& gradient)
{
  const Eigen::VectorXd s = theta.array().exp().matrix();
  gradient = 2 * rho * theta;
  double value = rho * theta.squaredNorm();
  const double share = 1. / double(pairs.size());
  for (const Probe_learning_pair_data& d : pairs) {
    const Eigen::Index k = d.A.rows();
    const Eigen::MatrixXd Bs = d.B * s.asDiagonal();
    const std::vector<Eigen::LDLT<Eigen::MatrixXd>> systems =
        separable_row_systems(Bs * d.B.transpose(), d.lambda, d.mu, alpha);
    const Eigen::MatrixXd BsAt = Bs * d.A.transpose();
    Eigen::MatrixXd C(k, k), U(k, k);
    for (Eigen::Index i = 0; i < k; ++i) {
      C.row(i) = systems[static_cast<std::size_t>(i)].solve(BsAt.col(i)).transpose();
      U.row(i) = systems[static_cast<std::size_t>(i)].solve((C.row(i) - d.truth.row(i)).transpose()).transpose();
    }
    value += share * (C - d.truth).squaredNorm();
    const Eigen::MatrixXd residual = d.A - C * d.B;
    gradient += share * 2 * ((U * d.B).cwiseProduct(residual)).colwise().sum().transpose().cwiseProduct(s);
  }
  return value;
}

// Limited-memory BFGS (Nocedal and Wright, Algorithm 7.5) with a backtracking
// Armijo line search, for the smooth objective above; returns the iterations taken.
template <typename Objective>
int minimize_lbfgs(const Objective& objective, Eigen::VectorXd& x, int max_iterations, double& value)
{
  const int memory = 8;
  std::deque<Eigen::VectorXd> S, Y;
  Eigen::VectorXd g;
  value = objective(x, g);
  int it = 0;
  for (; it < max_iterations; ++it) {
    if (!std::isfinite(value) || g.norm() <= 1e-9 * (1 + std::abs(value))) break;
    // Two-loop recursion: direction = -H g.
    Eigen::VectorXd q = g;
    std::vector<double> a(S.size());
    for (std::size_t j = S.size(); j-- > 0;) {
      a[j] = S[j].dot(q) / Y[j].dot(S[j]);
      q -= a[j] * Y[j];
    }
    // Initial Hessian: the usual s.y / y.y scaling (the identity before any pair).
    if (!S.empty()) q *= S.back().dot(Y.back()) / Y.back().squaredNorm();
    for (std::size_t j = 0; j < S.size(); ++j) q += (a[j] - Y[j].dot(q) / Y[j].dot(S[j])) * S[j];
    Eigen::VectorXd direction = -q;
    if (direction.dot(g) >= 0) { // not a descent direction: restart from the gradient
      S.clear();
      Y.clear();
      direction = -g;
    }
    double step = 1, next_value = 0;
    Eigen::VectorXd next_x, next_g;
    bool accepted = false;
    for (int tries = 0; tries < 40; ++tries, step *= 0.5) {
      next_x = x + step * direction;
      next_value = objective(next_x, next_g);
      if (std::isfinite(next_value) && next_value <= value + 1e-4 * step * direction.dot(g)) {
        accepted = true;
        break;
      }
    }
    if (!accepted) break; // no decrease along a descent direction: at the precision limit
    const Eigen::VectorXd s = next_x - x, y = next_g - g;
    const double decrease = value - next_value;
    x = next_x;
    g = next_g;
    value = next_value;
    if (s.dot(y) > 1e-12 * s.norm() * y.norm()) {
      S.push_back(s);
      Y.push_back(y);
      if (static_cast<int>(S.size()) > memory) {
        S.pop_front();
        Y.pop_front();
      }
    }
    if (decrease <= 1e-12 * (1 + std::abs(value))) {
      ++it;
      break;
    }
  }
  return it;
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Matching
/// Learns one weight per probe function of `match_prepared_shapes()` (HKS, WKS
/// and, with `use_signature`, signature components) from training pairs with a
/// known correspondence.  Objective: the mean over the pairs of
/// `||C(w) - C_true||_F^2`, where `C_true` is `functional_map_of_correspondence()`
/// of the pair (of size `functional_map_size`) and `C(w)` the map estimated from
/// the probes multiplied by `w` with the descriptor preservation and Laplacian
/// commutativity terms (`commutativity_weight`; the descriptor-commutativity
/// term is left out: without it the map and its derivatives are exact and
/// cheap), plus `probe_weight_regularization * sum_j (ln s_j)^2` on the squared
/// weights `s_j`, which keeps them near 1 when the pairs say little.  Minimized
/// over `ln s` by L-BFGS.  In that model the common scale of `s` is free (it
/// sets the balance of the two terms); the weights returned keep the learned
/// ratios and are rescaled so that their squares have mean 1: in the matching
/// the balance with the Laplacian and descriptor-commutativity terms stays that
/// of unit probes.  `final_loss` is the objective at the optimum, before that
/// rescaling.
///
/// \tparam NamedParameters a sequence of named parameters.
/// \param pairs the training pairs, their shapes prepared with the same
///        parameters.
/// \param np an optional sequence of named parameters among the ones listed
///        below; the first five choose the probe functions as in
///        `match_shapes()`, whose other named parameters are checked but not
///        used (the weights start at 1, whatever `signature_weight` and
///        `probe_weights`).
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{hks_times}
///     \cgalParamDescription{the number of times of the heat kernel signature, log-spaced (see `heat_kernel_signatures()`)}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{wks_energies}
///     \cgalParamDescription{the number of energies of the wave kernel signature (see `wave_kernel_signatures()`)}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{descriptor_stride}
///     \cgalParamDescription{every `descriptor_stride`-th HKS and WKS column is a probe function}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{4}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_signature}
///     \cgalParamDescription{whether the components of the topological signature of the vertices
///                           (`compute_vertex_signatures()` on the unit-area mesh, Dijkstra backend) are probe functions}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{signature_dimension}
///     \cgalParamDescription{the number of components of the signature, each a probe function}
///     \cgalParamType{a positive integer}
///     \cgalParamDefault{10}
///   \cgalParamNEnd
///   \cgalParamNBegin{functional_map_size}
///     \cgalParamDescription{the size of the functional maps compared}
///     \cgalParamType{an integer}
///     \cgalParamDefault{30, or `basis_size` if smaller}
///     \cgalParamExtra{from 2 to the basis size of every shape}
///   \cgalParamNEnd
///   \cgalParamNBegin{commutativity_weight}
///     \cgalParamDescription{the weight `alpha` of the commutativity with the Laplacians, as in `match_shapes()`}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{probe_weight_regularization}
///     \cgalParamDescription{the weight `rho` of the penalty `sum_j (ln s_j)^2` on the squared weights}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.02}
///     \cgalParamExtra{finite and non-negative}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{the largest number of L-BFGS iterations}
///     \cgalParamType{a non-negative integer}
///     \cgalParamDefault{200}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument for a bad named parameter (naming it), no
///          pair, a pair without its shapes or whose shapes do not have the
///          probe functions of the others, a correspondence that does not
///          determine the map, or an objective that is not finite.
template <typename NamedParameters = parameters::Default_named_parameters>
Probe_weight_learning_result learn_probe_weights(const std::vector<Matching_training_pair>& pairs,
                                                 const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const internal::Matching_parameters p = internal::matching_parameters(np);
  const double regularization = internal::checked_weight(
      choose_parameter(get_parameter(np, internal_np::probe_weight_regularization), 0.02),
      "probe_weight_regularization");
  const int max_iterations = internal::checked_integer(
      choose_parameter(get_parameter(np, ::CGAL::internal_np::number_of_iterations), 200), "number_of_iterations", 0);
  if (pairs.empty()) throw std::invalid_argument("learn_probe_weights: no training pair");
  internal::Matching_parameters unit = p;
  unit.probe_weights.clear();
  unit.signature_weight = 1;
  const Eigen::Index k = p.functional_map_size;
  std::vector<internal::Probe_learning_pair_data> data;
  for (const Matching_training_pair& pair : pairs) {
    if (pair.source == nullptr || pair.target == nullptr)
      throw std::invalid_argument("learn_probe_weights: a training pair without its shapes");
    internal::check_functional_map_size(*pair.source, *pair.target, k, "learn_probe_weights: ");
    internal::Probe_learning_pair_data d;
    d.A = spectral_coefficients(pair.source->basis, k, internal::probe_functions(*pair.source, unit));
    d.B = spectral_coefficients(pair.target->basis, k, internal::probe_functions(*pair.target, unit));
    internal::normalized_eigenvalues(pair.source->basis.eigenvalues, pair.target->basis.eigenvalues, k, d.lambda, d.mu);
    d.truth = functional_map_of_correspondence(pair.source->basis, pair.target->basis, pair.source_points,
                                               pair.target_points, k);
    data.push_back(std::move(d));
  }
  const Eigen::Index q = data.front().A.cols();
  for (const internal::Probe_learning_pair_data& d : data)
    if (d.A.cols() != q || d.B.cols() != q)
      throw std::invalid_argument("learn_probe_weights: the training shapes do not have the same probe functions "
                                  "(prepared with other parameters?)");
  auto objective = [&](const Eigen::VectorXd& theta, Eigen::VectorXd& gradient) {
    return internal::probe_learning_objective(data, p.commutativity_weight, regularization, theta, gradient);
  };
  Probe_weight_learning_result result;
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(q), unused;
  result.initial_loss = objective(theta, unused);
  result.iterations = internal::minimize_lbfgs(objective, theta, max_iterations, result.final_loss);
  if (!std::isfinite(result.initial_loss) || !std::isfinite(result.final_loss))
    throw std::invalid_argument("learn_probe_weights: the objective is not finite (degenerate training pairs?)");
  const Eigen::VectorXd squared = internal::squared_probe_weights(theta);
  for (Eigen::Index j = 0; j < q; ++j) result.weights.push_back(std::sqrt(squared[j]));
  return result;
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_PROBE_WEIGHT_LEARNING_H
