// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Feature_options_cli.h"

#include "Text_input.h"

#include <stdexcept>

namespace toposig {

void Feature_option_values::add_to(CLI::App* app)
{
  CLI::Option* without = app->add_flag("--without-signature", without_signature, "classical features only");
  app->add_flag("--without-hks", without_hks,
                "no heat kernel signature (by default among the classical features: 8 times, from 100 eigenpairs "
                "of the Laplace-Beltrami operator of the mesh scaled to unit area; face: mean of its vertices)");
  add_integer(app, "--signature-dim", signature_dim, 1, static_cast<long long>(CGAL::Topological_signatures_3::face_signature_terms),
              "signature pair terms kept")
      ->type_name("D")
      ->excludes(without);
  add_value(app, "--signature-values", signature_values,
            "quantiles (each signature column as the fraction of the mesh's area where it is smaller, columns "
            "sig_ecc_q, sig_0_q ...) or raw (sig_ecc, sig_0 ...)")
      ->check(one_of({"quantiles", "raw"}))
      ->capture_default_str()
      ->type_name("V")
      ->excludes(without);
  signature_radii_option =
      add_value(app, "--signature-radii", signature_radii,
                "the signatures kept, separated by commas (default global): global, that of the whole mesh; a "
                "number r in (0, 1000], the local signature of each vertex's geodesic ball of radius R = r times "
                "the mesh's mean eccentricity (the vector of the diagram of min(f_x, R)): D pair terms, columns "
                "sig@r_0_q ...")
          ->type_name("LIST")
          ->excludes(without);
  add_value(app, "--cache", cache, "folder of the cached features (created if needed)")->type_name("DIR");
  add_threads(app, threads);
  app->add_flag("--quiet", quiet, "no progress or timing lines on standard error");
}

Feature_run Feature_option_values::features() const
{
  Feature_run run;
  CGAL::Topological_signatures_3::Face_feature_options& o = run.options;
  o.with_signature = !without_signature;
  o.with_hks = !without_hks;
  o.signature_dimension = static_cast<std::size_t>(signature_dim);
  o.signature_quantiles = signature_values == "quantiles";
  if (signature_radii_option->count() > 0) {
    try {
      o.signature_radii = CGAL::Topological_signatures_3::parse_signature_radii(signature_radii, "--signature-radii");
    } catch (const std::invalid_argument& e) {
      throw Usage_error(e.what());
    }
  }
  run.threads = static_cast<int>(threads);
  run.cache_dir = cache;
  run.quiet = quiet;
  return run;
}

} // namespace toposig
