// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INVALID_FACE_LABELING_MODEL_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INVALID_FACE_LABELING_MODEL_H

/// \file Invalid_face_labeling_model.h
/// The exception of a face labeling model that cannot be used.

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Segmentation
/// Thrown by `read_face_labeling_model()` and the labeling functions for a
/// model that is malformed, truncated, corrupt, of features defined otherwise
/// than this version computes, or that its classifier cannot load; `what()`
/// says which, in words for a user.
class Invalid_face_labeling_model : public std::runtime_error
{
public:
  explicit Invalid_face_labeling_model(const std::string& what) : std::runtime_error(what) {}
};

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INVALID_FACE_LABELING_MODEL_H
