// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SIGNATURE_VECTOR_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SIGNATURE_VECTOR_H

#include <CGAL/Topological_signatures_3/Persistence_diagram.h>
#include <CGAL/Topological_signatures_3/parameters.h>
#include <CGAL/Topological_signatures_3/internal/diagram_point_access.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {

/// \ingroup PkgTopologicalSignatures3Ref
/// Default number of components of a signature: `5 * 4 / 2 = 10` pairwise terms,
/// the paper's choice for shapes with about five prominent bumps (Section 3.3).
/// The default of the `signature_dimension` named parameter.
constexpr std::size_t default_signature_dimension = 10;

namespace internal {

inline double log_scale(double t) { return t == std::numeric_limits<double>::infinity() ? t : std::log1p(t); }

struct Scaled_point
{
  double birth, death, to_diagonal;
};

/// `m(p, q) = min(|p - q|_inf, d(p), d(q))` (SPEC section 4).  Two essential
/// points lie on the same line at infinity: their distance is that of their births.
inline double pairwise_term(const Scaled_point& p, const Scaled_point& q)
{
  const double inf = std::numeric_limits<double>::infinity();
  double dist;
  if (p.death == inf && q.death == inf)
    dist = std::abs(p.birth - q.birth);
  else if (p.death == inf || q.death == inf)
    dist = inf;
  else
    dist = (std::max)(std::abs(p.birth - q.birth), std::abs(p.death - q.death));
  return (std::min)(dist, (std::min)(p.to_diagonal, q.to_diagonal));
}

/// The `k` largest pairwise terms of `points`, in decreasing order, padded with
/// zeros to `k` values.  Exact, and far below the quadratic number of pairs:
/// with the points sorted by decreasing distance to the diagonal, the term of a
/// pair never exceeds the smaller distance, so the scan stops as soon as that
/// bound cannot beat the k-th best term found so far.
inline void largest_pairwise_terms(std::vector<Scaled_point>& points, std::size_t k,
                                   std::vector<double>& result)
{
  result.clear();
  if (k == 0) return;
  std::sort(points.begin(), points.end(),
            [](const Scaled_point& a, const Scaled_point& b) { return a.to_diagonal > b.to_diagonal; });
  // `best` is a min-heap of the k largest terms so far.
  std::vector<double> best;
  best.reserve(k);
  auto offer = [&](double m) {
    if (best.size() < k) {
      best.push_back(m);
      std::push_heap(best.begin(), best.end(), std::greater<double>());
    } else if (m > best.front()) {
      std::pop_heap(best.begin(), best.end(), std::greater<double>());
      best.back() = m;
      std::push_heap(best.begin(), best.end(), std::greater<double>());
    }
  };
  const std::size_t n = points.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (best.size() == k && points[i + 1].to_diagonal <= best.front()) break;
    for (std::size_t j = i + 1; j < n; ++j) {
      if (best.size() == k && points[j].to_diagonal <= best.front()) break;
      offer(pairwise_term(points[i], points[j]));
    }
  }
  std::sort(best.begin(), best.end(), std::greater<double>());
  result.assign(best.begin(), best.end());
  result.resize(k, 0.);
}

/// The named parameters of `signature_vector()`, read and checked in one place:
/// the drivers call this before computing any distance, so that a bad parameter
/// is refused at once.
struct Signature_parameters
{
  std::size_t dimension;
  bool use_log, with_eccentricity;
  double radius;
};

template <typename NamedParameters>
Signature_parameters signature_parameters(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto requested = choose_parameter(get_parameter(np, internal_np::signature_dimension), default_signature_dimension);
  if constexpr (std::is_signed<decltype(requested)>::value) {
    if (requested < 0) throw std::invalid_argument("signature_vector: the signature dimension is negative");
  }
  const bool use_log = choose_parameter(get_parameter(np, internal_np::use_log_scaling), true);
  const double inf = std::numeric_limits<double>::infinity();
  const double radius = choose_parameter(get_parameter(np, internal_np::ball_radius), inf);
  if (std::isnan(radius) || radius == -inf)
    throw std::invalid_argument("signature_vector: the ball radius is NaN or -infinity");
  if (use_log && radius <= -1)
    throw std::invalid_argument("signature_vector: with log(1 + t) scaling the ball radius must be above -1");
  return {static_cast<std::size_t>(requested), use_log,
          choose_parameter(get_parameter(np, internal_np::eccentricity_term), false), radius};
}

} // namespace internal

/// \ingroup PkgTopologicalSignatures3Ref
/// Computes the vector signature of a persistence diagram (SPEC section 4, the
/// paper's Section 3.3):
/// 1. with `ball_radius(R)`, the diagram of `min(f, R)` instead of that of `f`:
///    the finite points whose birth (saddle value) is at least `R` are left out,
///    and the deaths (peak values) and the births of the essential points are
///    clipped to `R`;
/// 2. unless `use_log_scaling(false)`, every coordinate is mapped by
///    `t -> log(1 + t)` (`std::log1p`; `+infinity` stays `+infinity`);
/// 3. `d(p) = (death - birth) / 2`, the l-infinity distance to the diagonal,
///    `+infinity` for an essential point;
/// 4. for every unordered pair `{p, q}` of points, essential points included,
///    the term `m(p, q) = min(|p - q|_inf, d(p), d(q))`: if exactly one of `p`,
///    `q` is essential, `m` is `d` of the finite one; two essential points are at
///    the distance `|b1 - b2|` of their births;
/// 5. the terms sorted in decreasing order, the first `D` kept, and zeros
///    appended when there are fewer than `D` pairs;
/// 6. with `add_eccentricity_term(true)`, the first value is the (scaled)
///    eccentricity, the largest birth of an essential point (0 when there is
///    none; without the log scaling, negative for a function with negative
///    values), followed by the `D - 1` largest terms.
///
/// Exactly `D` values are written.  The result depends only on the multiset of
/// points, not on their order, and it is stable (Theorem 3.2): for two diagrams
/// `PD1`, `PD2` and their vectors `X`, `Y` (same options),
/// `|X - Y|_inf <= 2 d_bottleneck(PD1, PD2)`; with a ball radius too, `PD1` and
/// `PD2` being the whole diagrams (clipping to `R` moves no two points apart and
/// no point away from the diagonal).  For instance, without scaling and with
/// `D = 6`, the diagram (0,4) (1,2) (3,+infinity) gives 2, 0.5, 0.5, 0, 0, 0, and
/// (0,6) (1,3) (2,9) (0.5,1) gives 3, 1, 1, 0.25, 0.25, 0.25.
///
/// \tparam PointRange a range whose value type is a model of
///         `PersistenceDiagramPoint`: `Persistence_point`, or `std::pair<T, T>`
///         (birth, death) with `T` convertible to `double`, the death
///         `+infinity` for an essential point.
/// \tparam OutputIterator an output iterator accepting `double`.
/// \tparam NamedParameters a sequence of named parameters.
///
/// \param points the diagram, any number of points (essential or not).
/// \param out receives exactly `D` values.
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{signature_dimension}
///     \cgalParamDescription{the number `D` of values written; 0 writes nothing}
///     \cgalParamType{an integer type, converted to `std::size_t`}
///     \cgalParamDefault{`default_signature_dimension` (10)}
///     \cgalParamExtra{A negative value throws `std::invalid_argument`.}
///   \cgalParamNEnd
///   \cgalParamNBegin{use_log_scaling}
///     \cgalParamDescription{whether every coordinate is first mapped by `t -> log(1 + t)` (step 2)}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`true`}
///     \cgalParamExtra{With it, a coordinate at most -1 throws `std::invalid_argument`.}
///   \cgalParamNEnd
///   \cgalParamNBegin{add_eccentricity_term}
///     \cgalParamDescription{whether the first value is the (scaled) eccentricity (step 6); it counts in `D`}
///     \cgalParamType{Boolean}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{ball_radius}
///     \cgalParamDescription{a radius `R`, in the units of `f` before the scaling: the vector of the diagram of
///                           `min(f, R)` (step 1); for a base vertex, the local signature of its geodesic ball of
///                           radius `R` (an extension, not in the paper)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{`+infinity` (the diagram unchanged)}
///     \cgalParamExtra{A NaN or `-infinity` radius, or one of at most -1 with the log scaling, throws
///                     `std::invalid_argument`.}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns `out` past the last value written.
/// \throws std::invalid_argument if a point has a NaN coordinate, lies below the
///         diagonal (`death < birth`), or has an infinite birth; with the log
///         scaling, if a coordinate is at most -1; for a negative
///         `signature_dimension` or a bad `ball_radius` (checked before the points).
///
/// Complexity: for `m` points, O(m) to scale, O(m log m) to sort the points by
/// decreasing distance to the diagonal, then a scan of the pairs that keeps the
/// `D` largest terms in a heap (O(log D) per pair) and stops as soon as the
/// distance to the diagonal of the remaining points cannot beat the smallest
/// kept term: at most `m (m - 1) / 2` pairs, usually far fewer.  The result is
/// exact.  Memory: O(m + D).
template <typename PointRange, typename OutputIterator, typename CGAL_NP_TEMPLATE_PARAMETERS>
OutputIterator signature_vector(const PointRange& points, OutputIterator out,
                                const CGAL_NP_CLASS& np = parameters::default_values())
{
  const internal::Signature_parameters parameters = internal::signature_parameters(np);
  const std::size_t dimension = parameters.dimension;
  const bool use_log = parameters.use_log, with_eccentricity = parameters.with_eccentricity;
  const double radius = parameters.radius;
  const double inf = std::numeric_limits<double>::infinity();

  std::vector<internal::Scaled_point> scaled;
  double eccentricity = -inf; // the largest essential birth; 0 when there is none
  for (const auto& p : points) {
    double b = internal::birth_of(p), d = internal::death_of(p);
    if (std::isnan(b) || std::isnan(d))
      throw std::invalid_argument("signature_vector: a diagram point has a NaN coordinate");
    if (d < b)
      throw std::invalid_argument("signature_vector: a diagram point lies below the diagonal "
                                  "(death < birth); the package's convention is (saddle value, peak value)");
    if (std::isinf(b))
      throw std::invalid_argument("signature_vector: a diagram point has an infinite birth");
    // The diagram of min(f, R): a finite point whose saddle is at or above R
    // dies inside the plateau at R (no persistence left); the others keep
    // their saddle and see their peak clipped to R, the essential ones their
    // maximum.
    if (d == inf) {
      b = (std::min)(b, radius);
    } else {
      if (b >= radius) continue;
      d = (std::min)(d, radius);
    }
    if (use_log) {
      if (b <= -1)
        throw std::invalid_argument("signature_vector: log(1 + t) scaling needs coordinates above -1; "
                                    "use use_log_scaling(false) for such functions");
      b = internal::log_scale(b);
      d = internal::log_scale(d);
    }
    if (d == inf) eccentricity = (std::max)(eccentricity, b);
    scaled.push_back({b, d, d == inf ? inf : internal::half_difference(b, d)});
  }

  std::size_t pairwise = dimension;
  if (with_eccentricity && dimension > 0) {
    *out++ = eccentricity == -inf ? 0. : eccentricity;
    --pairwise;
  }
  std::vector<double> terms;
  internal::largest_pairwise_terms(scaled, pairwise, terms);
  for (double t : terms) *out++ = t;
  return out;
}

} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SIGNATURE_VECTOR_H
