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

#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <type_traits>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_sort.h>
#endif

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// representative[i]: the index, among the distinct locations numbered in
/// order of first appearance, of point i; returns the number of locations.
/// The sort runs on the hardware's threads under `Parallel_tag`.
template <typename ConcurrencyTag>
std::size_t merge_duplicates(const std::vector<std::array<double, 3> >& coordinates,
                             std::vector<std::size_t>& representative)
{
  const std::size_t n = coordinates.size();
  // The coordinates sorted with their index beside them, not the indices by
  // their coordinates: the comparisons then read memory in order (1M points:
  // 0.27 s before, 0.17-0.19 s so, 0.12 s on two threads). Copies come by
  // index, the first in input order first.
  struct Located
  {
    std::array<double, 3> coordinates;
    std::size_t index;
  };
  std::vector<Located> sorted(n);
  for (std::size_t i = 0; i < n; ++i)
    sorted[i] = {coordinates[i], i};
  const auto before = [](const Located& a, const Located& b) {
    return a.coordinates < b.coordinates || (!(b.coordinates < a.coordinates) && a.index < b.index);
  };
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr (std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value)
    tbb::parallel_sort(sorted.begin(), sorted.end(), before);
  else
#endif
    std::sort(sorted.begin(), sorted.end(), before);
  std::vector<std::size_t> first_copy(n);
  for (std::size_t k = 0; k < n; ++k)
    first_copy[sorted[k].index] = (k > 0 && sorted[k].coordinates == sorted[k - 1].coordinates)
                                    ? first_copy[sorted[k - 1].index]
                                    : sorted[k].index;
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
