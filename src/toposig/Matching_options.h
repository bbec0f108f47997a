// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_MATCHING_OPTIONS_H
#define TOPOSIG_MATCHING_OPTIONS_H

// What `match` and `learn-weights` share: the options of the functional map,
// and the shapes prepared (or read from the cache) with them.

#include "Matching_files.h"
#include "Options.h"

#include <CGAL/Topological_signatures_3/Shape_matching/match_shapes.h>

#include <string>
#include <vector>

namespace toposig {

/// Above this geodesic distortion, `match` warns that the map is likely wrong
/// in places (set on the TOSCA pairs: see matching.md).
constexpr double default_warning_distortion = 0.062;

/// The library's functions run on all cores.
typedef CGAL::Parallel_if_available_tag Matching_concurrency_tag;

/// The values of the library's matching named parameters that the options set.
struct Matching_options
{
  long long basis_size = 120, functional_map_size = 30, signature_dimension = 10;
  int hks_times = 100, wks_energies = 100; // no option: they key the cache entries
  bool without_signature = false;
  double signature_weight = 1;
  std::vector<double> probe_weights; // empty: all 1
  double commutativity_weight = 1, descriptor_commutativity_weight = 0.1;
  long long icp_iterations = 0, zoomout_start = 20, zoomout_step = 5;
  bool no_zoomout = false;
  bool single_candidate = false;
  long long candidate_basis_size = 0;
  std::string cache;
  bool quiet = false;
  CLI::Option *fmap_size_option = nullptr, *signature_weight_option = nullptr;

  /// Declares the options of both commands; with `estimation`, those of the
  /// estimation of the map that only `match` has (--signature-weight, --beta).
  void add_to(CLI::App* app, bool estimation);
  /// Checks what the declarations cannot: the sizes against --basis-size.
  void check();
  bool use_signature() const { return !without_signature && signature_weight != 0; }
};

/// The named parameters of `o`, for every matching function of the library.
inline auto named_parameters(const Matching_options& o)
{
  return CGAL::Topological_signatures_3::parameters::basis_size(static_cast<int>(o.basis_size))
      .hks_times(o.hks_times)
      .wks_energies(o.wks_energies)
      .use_signature(o.use_signature())
      .signature_dimension(static_cast<int>(o.signature_dimension))
      .signature_weight(o.signature_weight)
      .probe_weights(o.probe_weights)
      .functional_map_size(static_cast<int>(o.functional_map_size))
      .commutativity_weight(o.commutativity_weight)
      .descriptor_commutativity_weight(o.descriptor_commutativity_weight)
      .icp_iterations(static_cast<int>(o.icp_iterations))
      .use_zoomout(!o.no_zoomout)
      .zoomout_start(static_cast<int>(o.zoomout_start))
      .zoomout_step(static_cast<int>(o.zoomout_step))
      .compare_candidates(!o.single_candidate)
      .candidate_basis_size(static_cast<int>(o.candidate_basis_size));
}

/// A triangle mesh with more vertices than the basis asks.
Mesh read_matching_mesh(const std::string& path, const Matching_options& o);

/// The shape of `mesh` (read from `path`): from the cache of --cache when there,
/// else prepared (and stored there); a timing line on standard output unless
/// --quiet.  `use_signature`: whether the signatures are needed.
CGAL::Topological_signatures_3::Matching_shape shape_of(const std::string& path, const Mesh& mesh,
                                                        const Matching_options& o, bool use_signature,
                                                        const char* role);

/// The probe functions of `o`, as a weights file names them.
std::string probe_layout(const Matching_options& o);

/// The number of probe functions of `o`.
std::size_t probe_count(const Matching_options& o);

} // namespace toposig

#endif // TOPOSIG_MATCHING_OPTIONS_H
