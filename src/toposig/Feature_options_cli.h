// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_FEATURE_OPTIONS_CLI_H
#define TOPOSIG_FEATURE_OPTIONS_CLI_H

// The options of the per-face features, which `features`, `train` and `label` share.

#include "Face_feature_files.h"
#include "Options.h"

#include <string>

namespace toposig {

/// The options of the features as declared; `features()` reads and checks them.
struct Feature_option_values
{
  bool without_signature = false, without_hks = false;
  long long signature_dim = 10;
  std::string signature_values = "quantiles", signature_radii;
  std::string cache;
  long long threads = 0;
  bool quiet = false;
  CLI::Option* signature_radii_option = nullptr;

  /// Declares --without-signature, --without-hks, --signature-dim,
  /// --signature-values, --signature-radii, --cache, --threads and --quiet.
  void add_to(CLI::App* app);
  Feature_run features() const;
};

} // namespace toposig

#endif // TOPOSIG_FEATURE_OPTIONS_CLI_H
