// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Before step 1: exact duplicates are merged. Copies of one point would fill
// each other's neighbourhoods, and the convex hull keeps only one of them as
// a vertex, so the copies' votes would differ at random. The method runs on
// one representative per location; every copy then takes the orientation of
// its representative (Flip against it), so copies always agree.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_UNIQUE_POINTS_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_UNIQUE_POINTS_H

#include <algorithm>
#include <array>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// representative[i]: the index, among the distinct locations numbered in
/// order of first appearance, of point i; returns the number of locations.
inline std::size_t merge_duplicates(const std::vector<std::array<double, 3> >& coordinates,
                                    std::vector<std::size_t>& representative)
{
  const std::size_t n = coordinates.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  // Stable: among copies, the first in input order comes first.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return coordinates[a] < coordinates[b]; });
  std::vector<std::size_t> first_copy(n);
  for (std::size_t k = 0; k < n; ++k)
    first_copy[order[k]] =
      (k > 0 && coordinates[order[k]] == coordinates[order[k - 1]]) ? first_copy[order[k - 1]] : order[k];
  representative.assign(n, 0);
  std::size_t locations = 0;
  for (std::size_t i = 0; i < n; ++i)
    representative[i] = first_copy[i] == i ? locations++ : representative[first_copy[i]];
  return locations;
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
