// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Large sets (not in the paper): the method is solved on a subset of at most
// `maximum_number_of_solved_points` points, and every other point takes the
// sign its nearest solved points agree on. The method's cost grows faster
// than linearly (the convex hulls of 2n flipped points from 14 viewpoints,
// five sparse solves); carrying signs costs one k-nearest-neighbour
// query per point. Figures: doc/tuning.md, "Solved subset".
//
// The subset is chosen by a hash of each point's coordinates, so it does not
// depend on the order of the range, and a sample of a scan keeps its density.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SOLVED_SUBSET_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SOLVED_SUBSET_H

#include <CGAL/Orient_by_contraction_visibility/internal/neighborhoods.h>
#include <CGAL/Orient_by_contraction_visibility/internal/spatial_order.h>

#include <CGAL/for_each.h>

#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// Indices, increasing, of the points to solve: all of them when there are
/// at most `limit`, else the points whose hash falls in the first limit / n
/// of the hash range (about `limit` points).
inline std::vector<std::size_t> solved_subset(const std::vector<std::array<double, 3> >& coordinates,
                                              std::size_t limit)
{
  const std::size_t n = coordinates.size();
  std::vector<std::size_t> solved;
  if (n <= limit)
  {
    solved.resize(n);
    std::iota(solved.begin(), solved.end(), std::size_t(0));
    return solved;
  }
  const double share = double(limit) / double(n); // < 1
  const std::uint64_t threshold = hash_threshold(share);
  solved.reserve(limit + limit / 8);
  for (std::size_t i = 0; i < n; ++i)
    if (coordinate_hash(coordinates[i]) < threshold)
      solved.push_back(i);
  if (solved.empty()) // a limit far below n, and no hash below it
    solved.push_back(0);
  return solved;
}

/// Orients every point of `points` (unit `normals`) from the oriented normals
/// of the solved ones (`solved[t]` has `solved_oriented[t]` and vote
/// `solved_votes[t]`). An unsolved point looks at its 2k nearest solved
/// points, keeps the k/2 of smallest tangential-favoured distance D (eq. 3,
/// which drops a nearby sheet as the method's neighbourhoods do), and takes
/// the sign of the sum of its normal's dot products with theirs, each weighted
/// by 1 - D; its vote is the one of the nearest of them by eq. 3 (why 2k and
/// the weights: doc/tuning.md, "Solved subset"). `solved` may come in any
/// order; in a spatial order their search touches less memory. Points are
/// processed in chunks of Hilbert order (each query then finds the tree's
/// nodes of the previous one in cache), and `chunk_done(share done)` is called
/// on the calling thread after each; when it returns false, carrying stops and
/// false is returned.
template <typename ConcurrencyTag>
bool carry_orientation(const std::vector<Point>& points, const std::vector<Vector>& normals,
                       const std::vector<std::size_t>& solved, const std::vector<Vector>& solved_oriented,
                       const std::vector<int>& solved_votes, std::size_t k,
                       const std::function<bool(double)>& chunk_done, std::vector<Vector>& oriented,
                       std::vector<int>& votes)
{
  typedef Point_index_search::Knn_search Knn_search;
  typedef Point_index_search::Tree Tree;

  const std::size_t n = points.size();
  oriented = normals;
  votes.assign(n, 0);
  std::vector<char> is_solved(n, 0);
  for (std::size_t t = 0; t < solved.size(); ++t)
  {
    is_solved[solved[t]] = 1;
    oriented[solved[t]] = solved_oriented[t];
    votes[solved[t]] = solved_votes[t];
  }
  if (solved.size() == n)
    return true;
  std::vector<Point> solved_points;
  std::vector<Vector> solved_input;
  solved_points.reserve(solved.size());
  solved_input.reserve(solved.size());
  for (std::size_t i : solved)
  {
    solved_points.push_back(points[i]);
    solved_input.push_back(normals[i]);
  }
  // 2k candidates: where the solved points are sparser than two sheets are apart, k nearest
  // would hold too few of the point's own sheet.
  const std::size_t candidates = (std::max<std::size_t>)(1, (std::min)(2 * k, solved.size()));
  const std::size_t keep = kept_neighbors(k);

  const Point_index_search::Point_of_index point_of_index = CGAL::make_property_map(std::as_const(solved_points));
  Tree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(solved.size()),
            typename Tree::Splitter(), Point_index_search::Traits(point_of_index));
  tree.template build<ConcurrencyTag>();
  const Point_index_search::Distance distance(point_of_index);

  const auto carry = [&](std::size_t i) {
    if (is_solved[i])
      return true;
    // Unsorted: the ranking below orders them itself, by a total order
    // (doc/tuning.md, "Merging duplicates and carrying the signs").
    Knn_search search(tree, points[i], static_cast<unsigned int>(candidates), 0, true, distance, false);
    thread_local std::vector<std::pair<double, std::size_t> > ranked; // reused: no allocation per point
    ranked.clear();
    for (const auto& hit : search)
      ranked.emplace_back(
        tangential_distance(points[i], normals[i], solved_points[hit.first], solved_input[hit.first]), hit.first);
    const std::size_t count = (std::min)(keep, ranked.size());
    // Equal distances are ranked by the point's index, so that the order of `solved` does not matter.
    std::partial_sort(ranked.begin(), ranked.begin() + count, ranked.end(),
                      [&](const std::pair<double, std::size_t>& a, const std::pair<double, std::size_t>& b) {
                        return a.first < b.first || (a.first == b.first && solved[a.second] < solved[b.second]);
                      });
    double agreement = 0.;
    for (std::size_t t = 0; t < count; ++t)
      agreement += (1. - ranked[t].first) * (normals[i] * solved_oriented[ranked[t].second]);
    if (agreement < 0.)
      oriented[i] = -normals[i];
    if (count > 0)
      votes[i] = solved_votes[ranked[0].second];
    return true;
  };
  const std::vector<std::size_t> query_order = hilbert_order<ConcurrencyTag>(points);
  const std::size_t chunk = std::size_t(1) << 17;
  for (std::size_t first = 0; first < n; first += chunk)
  {
    const std::size_t last = (std::min)(n, first + chunk);
    CGAL::for_each<ConcurrencyTag>(CGAL::make_range(query_order.begin() + first, query_order.begin() + last), carry);
    if (chunk_done && !chunk_done(double(last) / double(n)))
      return false;
  }
  return true;
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
