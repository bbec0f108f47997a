// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_SIGNATURE_RADII_H
#define TOPOSIG_SIGNATURE_RADII_H

// The signature radii of the face features (`--signature-radii`, the model
// files' `signature_radii`): +infinity for the global signature, a finite
// r > 0 for the local one of geodesic balls of r times the mean eccentricity.
// Apart from the features' translation unit, which is heavy: the model
// reader (and its fuzzer) needs these alone.

#include <cstddef>
#include <string>
#include <vector>

namespace toposig {

/// Signature radii of one feature set: at most this many.
constexpr std::size_t max_signature_radii = 8;

/// The largest finite radius taken.  A ball of radius 2 already holds the
/// whole mesh (every eccentricity is at most twice the smallest), so larger
/// ones only repeat the global pair terms; the bound keeps r times the mesh's
/// scale finite.
constexpr double max_signature_radius = 1000;

/// A signature radius as the feature names and the model files spell it:
/// `global` for +infinity, else the shortest decimal that reads back the same
/// (at most 17 significant digits).
std::string signature_radius_text(double radius);

/// Reads a list of signature radii, "global" or numbers in (0,
/// max_signature_radius] separated by commas, each once; throws `Usage_error`
/// naming `source` otherwise.
std::vector<double> parse_signature_radii(const std::string& text, const std::string& source);

} // namespace toposig

#endif // TOPOSIG_SIGNATURE_RADII_H
