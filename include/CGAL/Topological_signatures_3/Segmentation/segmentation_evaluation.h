// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_SEGMENTATION_EVALUATION_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_SEGMENTATION_EVALUATION_H

/// \file segmentation_evaluation.h
/// The measures of the Princeton segmentation benchmark (Chen, Golovinskiy,
/// Funkhouser 2009) and of supervised labeling: the Rand index between two
/// segmentations, the segments of a labeling (connected components of equal
/// label), and the area-weighted labeling accuracy.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Segmentation
/// `1 - RI`, the Rand index error of two segmentations of the same `N` faces:
/// the fraction of the `C(N, 2)` face pairs on which they disagree (same
/// segment in one, different segments in the other).  Computed from the
/// contingency table, `RI = 1 - (sum_a C(a_i, 2) + sum_b C(b_j, 2) - 2 sum C(n_ij, 2)) / C(N, 2)`,
/// in O(N log N): never by enumerating the pairs.  Segment ids are arbitrary
/// integers (they need not be consistent between the two).  0 for fewer than 2 faces.
template <typename SegmentA, typename SegmentB>
double rand_index_error(const std::vector<SegmentA>& a, const std::vector<SegmentB>& b)
{
  if (a.size() != b.size())
    throw std::invalid_argument("rand_index_error: the segmentations have different numbers of faces");
  const double n = static_cast<double>(a.size());
  if (a.size() < 2) return 0.;
  std::map<SegmentA, double> count_a;
  std::map<SegmentB, double> count_b;
  std::map<std::pair<SegmentA, SegmentB>, double> count_ab;
  for (std::size_t i = 0; i < a.size(); ++i) {
    count_a[a[i]] += 1;
    count_b[b[i]] += 1;
    count_ab[std::make_pair(a[i], b[i])] += 1;
  }
  auto pairs = [](double k) { return k * (k - 1) / 2; };
  double same_a = 0, same_b = 0, same_both = 0;
  for (const auto& c : count_a) same_a += pairs(c.second);
  for (const auto& c : count_b) same_b += pairs(c.second);
  for (const auto& c : count_ab) same_both += pairs(c.second);
  // Disagreeing pairs: together in a only, plus together in b only.
  return (same_a + same_b - 2 * same_both) / pairs(n);
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The mean of `rand_index_error(segments, r)` over the reference
/// segmentations `r` of `references` (the benchmark's error of one mesh against
/// its human segmentations).  Throws `std::invalid_argument` when there is none.
template <typename SegmentA, typename SegmentB>
double mean_rand_index_error(const std::vector<SegmentA>& segments, const std::vector<std::vector<SegmentB> >& references)
{
  if (references.empty()) throw std::invalid_argument("mean_rand_index_error: no reference segmentation");
  double sum = 0;
  for (const std::vector<SegmentB>& reference : references) sum += rand_index_error(segments, reference);
  return sum / static_cast<double>(references.size());
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The segments of a face labeling: the connected components of equal label
/// of the graph whose nodes are the faces and whose `adjacency` pairs are the
/// edges (two faces sharing an edge).  Segment ids are `0, 1, ...` in the
/// order of each component's smallest face.
template <typename Label>
std::vector<std::size_t> label_connected_components(const std::vector<Label>& labels,
                                                    const std::vector<std::pair<std::size_t, std::size_t> >& adjacency)
{
  // Union-find with path halving; union by smaller root keeps the ids ordered.
  std::vector<std::size_t> parent(labels.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&parent](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& e : adjacency) {
    if (e.first >= labels.size() || e.second >= labels.size())
      throw std::invalid_argument("label_connected_components: adjacency names a face out of range");
    if (!(labels[e.first] == labels[e.second])) continue;
    std::size_t r1 = find(e.first), r2 = find(e.second);
    if (r1 == r2) continue;
    if (r2 < r1) std::swap(r1, r2);
    parent[r2] = r1;
  }
  std::vector<std::size_t> segment(labels.size()), id_of_root(labels.size(), std::size_t(-1));
  std::size_t next = 0;
  for (std::size_t f = 0; f < labels.size(); ++f) {
    const std::size_t r = find(f);
    if (id_of_root[r] == std::size_t(-1)) id_of_root[r] = next++;
    segment[f] = id_of_root[r];
  }
  return segment;
}

/// \ingroup PkgTopologicalSignatures3Segmentation
/// The area-weighted fraction of faces whose predicted label equals the true
/// one (the accuracy of Kalogerakis et al. 2010).  With all areas zero, the
/// plain fraction.
template <typename Label>
double labeling_accuracy(const std::vector<Label>& predicted, const std::vector<Label>& truth,
                         const std::vector<double>& face_areas)
{
  if (predicted.size() != truth.size() || predicted.size() != face_areas.size())
    throw std::invalid_argument("labeling_accuracy: the labelings and the areas have different sizes");
  double total = 0, right = 0;
  for (std::size_t f = 0; f < truth.size(); ++f) {
    total += face_areas[f];
    if (predicted[f] == truth[f]) right += face_areas[f];
  }
  if (!std::isfinite(total)) throw std::invalid_argument("labeling_accuracy: the face areas are not finite");
  if (total > 0) return right / total;
  if (truth.empty()) return 1.;
  std::size_t hits = 0;
  for (std::size_t f = 0; f < truth.size(); ++f) hits += (predicted[f] == truth[f]);
  return double(hits) / double(truth.size());
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_SEGMENTATION_EVALUATION_H
