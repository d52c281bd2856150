// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Before steps 2-7: the solved points in space-filling-curve order. Points
// arrive in any order (a random sample, scan lines, merged scans); steps 2-7
// run on them in the order of CGAL's Hilbert sort, so that points near in
// space are near in memory. The hulls of the views then walk their points
// with fewer cache misses, and the incomplete Cholesky preconditioner of the
// smoothings can keep the points' own order, which on a Hilbert order is a
// banded one, instead of computing a minimum degree ordering per system
// (doc/tuning.md, "Order of the points").

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SPATIAL_ORDER_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SPATIAL_ORDER_H

#include <CGAL/Orient_by_contraction_visibility/internal/normalization.h>

#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <numeric>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// The positions 0..n-1 of `points` in Hilbert order (median policy: the
/// order follows the points, not their bounding box).
template <typename ConcurrencyTag>
std::vector<std::size_t> hilbert_order(const std::vector<Point>& points)
{
  typedef CGAL::Spatial_sort_traits_adapter_3<Kernel, CGAL::Pointer_property_map<Point>::const_type> Traits;
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  CGAL::hilbert_sort<ConcurrencyTag>(order.begin(), order.end(), Traits(CGAL::make_property_map(points)),
                                     CGAL::Hilbert_sort_median_policy());
  return order;
}

/// items[order[0]], items[order[1]], ...
template <typename T>
std::vector<T> in_order(const std::vector<T>& items, const std::vector<std::size_t>& order)
{
  std::vector<T> ordered;
  ordered.reserve(order.size());
  for (std::size_t position : order)
    ordered.push_back(items[position]);
  return ordered;
}

/// The inverse of in_order(): `ordered[t]` back at position `order[t]`.
template <typename T>
std::vector<T> back_from_order(const std::vector<T>& ordered, const std::vector<std::size_t>& order)
{
  std::vector<T> items(ordered.size());
  for (std::size_t t = 0; t < order.size(); ++t)
    items[order[t]] = ordered[t];
  return items;
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
