// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_INTERNAL_MATCHING_PARAMETERS_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_INTERNAL_MATCHING_PARAMETERS_H

// The named parameters of the matching functions, read and checked in one
// place, so that every function refuses a bad value before any heavy work.

#include <CGAL/Topological_signatures_3/parameters.h>

#include <array>
#include <climits>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {

/// The values of the matching named parameters; the defaults are those of
/// the documentation (measured in `doc/Topological_signatures_3/matching.md`).
struct Matching_parameters
{
  int basis_size = 120;
  int hks_times = 100;
  int wks_energies = 100;
  int descriptor_stride = 4;
  bool use_signature = true;
  int signature_dimension = 10;
  double signature_weight = 1;
  std::vector<double> probe_weights; // empty: all 1
  int functional_map_size = 30;      // the default is cut to a smaller basis
  double commutativity_weight = 1;
  double descriptor_commutativity_weight = 0.1;
  int operator_stride = 2;
  int icp_iterations = 0;
  bool use_zoomout = true;
  int zoomout_start = 20; // the smaller of it and functional_map_size is used
  int zoomout_step = 5;
  int quality_samples = 100;
  bool compare_candidates = true;
  int candidate_basis_size = 0; // 0: the candidates are refined to basis_size
};

/// The numbers of HKS, WKS and signature probe functions of `p`, in the order
/// of the probe weights.
inline std::array<std::size_t, 3> probe_function_counts(const Matching_parameters& p)
{
  const int stride = p.descriptor_stride;
  return {static_cast<std::size_t>((p.hks_times + stride - 1) / stride),
          static_cast<std::size_t>((p.wks_energies + stride - 1) / stride),
          p.use_signature ? static_cast<std::size_t>(p.signature_dimension) : std::size_t(0)};
}

/// An integer parameter as an `int`, refused below `minimum` or beyond `INT_MAX`.
template <typename T>
int checked_integer(const T& value, const char* name, int minimum)
{
  static_assert(std::is_integral<T>::value && !std::is_same<T, bool>::value,
                "this matching named parameter is an integer");
  bool in_range;
  if constexpr (std::is_signed<T>::value)
    in_range = static_cast<long long>(value) >= minimum && static_cast<long long>(value) <= INT_MAX;
  else
    in_range = static_cast<unsigned long long>(value) >= static_cast<unsigned long long>(minimum) &&
               static_cast<unsigned long long>(value) <= static_cast<unsigned long long>(INT_MAX);
  if (!in_range)
    throw std::invalid_argument(std::string(name) + " is " + std::to_string(value) + ": it must be an integer from " +
                                std::to_string(minimum) + " to " + std::to_string(INT_MAX));
  return static_cast<int>(value);
}

/// A weight: finite and >= 0 (a NaN is refused).
inline double checked_weight(double value, const char* name)
{
  if (!(value >= 0) || !std::isfinite(value))
    throw std::invalid_argument(std::string(name) + " is " + std::to_string(value) +
                                ": it must be a finite number >= 0");
  return value;
}

/// Reads the matching named parameters of `np`, the defaults for the others,
/// and checks them all: throws `std::invalid_argument`, naming the parameter.
template <typename NamedParameters>
Matching_parameters matching_parameters(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  Matching_parameters p;
  p.basis_size = checked_integer(choose_parameter(get_parameter(np, internal_np::basis_size), p.basis_size),
                                 "basis_size", 2);
  p.hks_times = checked_integer(choose_parameter(get_parameter(np, internal_np::hks_times), p.hks_times),
                                "hks_times", 1);
  p.wks_energies = checked_integer(choose_parameter(get_parameter(np, internal_np::wks_energies), p.wks_energies),
                                   "wks_energies", 1);
  p.descriptor_stride = checked_integer(
      choose_parameter(get_parameter(np, internal_np::descriptor_stride), p.descriptor_stride), "descriptor_stride", 1);
  p.use_signature = choose_parameter(get_parameter(np, internal_np::use_signature), p.use_signature);
  p.compare_candidates = choose_parameter(get_parameter(np, internal_np::compare_candidates), p.compare_candidates);
  // The signature's dimension and weight matter with the signature, or for the
  // candidate that switches it on; otherwise they are not checked.
  if (p.use_signature || p.compare_candidates) {
    p.signature_dimension = checked_integer(
        choose_parameter(get_parameter(np, internal_np::signature_dimension), p.signature_dimension),
        "signature_dimension", 1);
    p.signature_weight = checked_weight(
        choose_parameter(get_parameter(np, internal_np::signature_weight), p.signature_weight), "signature_weight");
  }
  const int default_size = p.functional_map_size < p.basis_size ? p.functional_map_size : p.basis_size;
  p.functional_map_size = checked_integer(
      choose_parameter(get_parameter(np, internal_np::functional_map_size), default_size), "functional_map_size", 2);
  if (p.functional_map_size > p.basis_size)
    throw std::invalid_argument("functional_map_size is " + std::to_string(p.functional_map_size) +
                                ": it must not exceed basis_size (" + std::to_string(p.basis_size) + ")");
  p.commutativity_weight = checked_weight(
      choose_parameter(get_parameter(np, internal_np::commutativity_weight), p.commutativity_weight),
      "commutativity_weight");
  p.descriptor_commutativity_weight =
      checked_weight(choose_parameter(get_parameter(np, internal_np::descriptor_commutativity_weight),
                                      p.descriptor_commutativity_weight),
                     "descriptor_commutativity_weight");
  p.operator_stride = checked_integer(
      choose_parameter(get_parameter(np, internal_np::operator_stride), p.operator_stride), "operator_stride", 1);
  p.icp_iterations = checked_integer(
      choose_parameter(get_parameter(np, internal_np::icp_iterations), p.icp_iterations), "icp_iterations", 0);
  p.use_zoomout = choose_parameter(get_parameter(np, internal_np::use_zoomout), p.use_zoomout);
  p.zoomout_start = checked_integer(
      choose_parameter(get_parameter(np, internal_np::zoomout_start), p.zoomout_start), "zoomout_start", 1);
  p.zoomout_step = checked_integer(choose_parameter(get_parameter(np, internal_np::zoomout_step), p.zoomout_step),
                                   "zoomout_step", 1);
  p.quality_samples = checked_integer(
      choose_parameter(get_parameter(np, internal_np::quality_samples), p.quality_samples), "quality_samples", 2);
  p.candidate_basis_size =
      checked_integer(choose_parameter(get_parameter(np, internal_np::candidate_basis_size), p.candidate_basis_size),
                      "candidate_basis_size", 0);
  const int zoomout_begin = p.zoomout_start < p.functional_map_size ? p.zoomout_start : p.functional_map_size;
  if (p.candidate_basis_size > 0 && (p.candidate_basis_size < zoomout_begin || p.candidate_basis_size > p.basis_size))
    throw std::invalid_argument("candidate_basis_size is " + std::to_string(p.candidate_basis_size) +
                                ": it must be 0 or between the ZoomOut start (" + std::to_string(zoomout_begin) +
                                ") and basis_size (" + std::to_string(p.basis_size) + ")");

  if constexpr (!is_default_parameter<NamedParameters, internal_np::probe_weights_t>::value) {
    const auto& weights = parameters::get_parameter_reference(np, internal_np::probe_weights);
    p.probe_weights.assign(std::begin(weights), std::end(weights));
  }
  if (!p.probe_weights.empty()) {
    const std::array<std::size_t, 3> n = probe_function_counts(p);
    const std::size_t count = n[0] + n[1] + n[2];
    if (p.probe_weights.size() != count)
      throw std::invalid_argument("probe_weights has " + std::to_string(p.probe_weights.size()) + " weights for " +
                                  std::to_string(count) + " probe functions (" + std::to_string(n[0]) + " HKS, " +
                                  std::to_string(n[1]) + " WKS, " + std::to_string(n[2]) + " signature)");
    for (std::size_t j = 0; j < count; ++j)
      if (!(p.probe_weights[j] > 0) || !std::isfinite(p.probe_weights[j]))
        throw std::invalid_argument("probe_weights[" + std::to_string(j) + "] is " +
                                    std::to_string(p.probe_weights[j]) + ": it must be a finite number > 0");
  }
  return p;
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SHAPE_MATCHING_INTERNAL_MATCHING_PARAMETERS_H
