// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_SPECTRAL_DESCRIPTORS_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_SPECTRAL_DESCRIPTORS_H

#include <CGAL/Topological_signatures_3/Shape_matching/Laplace_beltrami_basis.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace CGAL {
namespace Topological_signatures_3 {

namespace internal {

/// The index of the first eigenvalue that is not (numerically) zero: the
/// constant functions of the components carry no information.
inline Eigen::Index first_nonzero_eigenvalue(const Laplace_beltrami_basis& basis)
{
  const double top = basis.eigenvalues.maxCoeff();
  Eigen::Index i = 0;
  while (i < basis.eigenvalues.size() && basis.eigenvalues[i] <= 1e-8 * top) ++i;
  if (i + 1 >= basis.eigenvalues.size())
    throw std::invalid_argument("the spectral descriptors need at least two non-zero eigenvalues");
  return i;
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Matching
/// The heat kernel signature (Sun, Ovsjanikov, Guibas 2009):
/// `HKS(x, t) = sum_i exp(-lambda_i t) phi_i(x)^2` over the non-zero eigenvalues
/// of `basis`, at `times` times sampled logarithmically from `4 ln 10 / lambda_max`
/// to `4 ln 10 / lambda_1` (the paper's choice).  One column per time.
inline Eigen::MatrixXd heat_kernel_signatures(const Laplace_beltrami_basis& basis, int times)
{
  if (times < 1) throw std::invalid_argument("the heat kernel signature needs at least one time");
  const Eigen::Index first = internal::first_nonzero_eigenvalue(basis);
  const Eigen::Index k = basis.eigenvalues.size();
  const double t_min = 4 * std::log(10.) / basis.eigenvalues[k - 1];
  const double t_max = 4 * std::log(10.) / basis.eigenvalues[first];
  const Eigen::MatrixXd squares = basis.eigenvectors.rightCols(k - first).array().square();
  Eigen::MatrixXd weights(k - first, times);
  for (int j = 0; j < times; ++j) {
    const double t = times == 1 ? t_min : t_min * std::pow(t_max / t_min, double(j) / (times - 1));
    for (Eigen::Index i = first; i < k; ++i) weights(i - first, j) = std::exp(-basis.eigenvalues[i] * t);
  }
  return squares * weights;
}

/// \ingroup PkgTopologicalSignatures3Matching
/// The wave kernel signature (Aubry, Schlickewei, Cremers 2011):
/// `WKS(x, e) = sum_i phi_i(x)^2 g_e(lambda_i) / sum_i g_e(lambda_i)` with
/// `g_e(lambda) = exp(-(e - log lambda)^2 / (2 sigma^2))`, over the non-zero
/// eigenvalues, at `energies` log-energies evenly spaced in
/// `[log lambda_1 + 2 sigma, log lambda_max - 2 sigma]`, `sigma` seven times the
/// spacing of `[log lambda_1, log lambda_max]` (the paper's choices), but at most
/// an eighth of its length, which applies below 56 energies: below 28 the
/// paper's `sigma` leaves the interval empty, the energies all alike.
inline Eigen::MatrixXd wave_kernel_signatures(const Laplace_beltrami_basis& basis, int energies)
{
  if (energies < 1) throw std::invalid_argument("the wave kernel signature needs at least one energy");
  const Eigen::Index first = internal::first_nonzero_eigenvalue(basis);
  const Eigen::Index k = basis.eigenvalues.size();
  const double e_min = std::log(basis.eigenvalues[first]), e_max = std::log(basis.eigenvalues[k - 1]);
  const double sigma = std::min(7 * (e_max - e_min) / energies, (e_max - e_min) / 8);
  const double low = e_min + 2 * sigma, high = e_max - 2 * sigma;
  const Eigen::MatrixXd squares = basis.eigenvectors.rightCols(k - first).array().square();
  Eigen::MatrixXd weights(k - first, energies);
  for (int j = 0; j < energies; ++j) {
    const double e = energies == 1 ? 0.5 * (low + high) : low + (high - low) * j / (energies - 1);
    double total = 0;
    for (Eigen::Index i = first; i < k; ++i) {
      const double d = e - std::log(basis.eigenvalues[i]);
      weights(i - first, j) = std::exp(-d * d / (2 * sigma * sigma));
      total += weights(i - first, j);
    }
    weights.col(j) /= total;
  }
  return squares * weights;
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_SPECTRAL_DESCRIPTORS_H
