// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Thinning for orient_points (--remove-outliers, --simplify): CGAL's outlier
// removal and grid simplification of the points with finite coordinates, and
// the renumbering of INPUT's points that are left.

#ifndef ORIENT_POINTS_THIN_H
#define ORIENT_POINTS_THIN_H

#include "progress.h"   // format_number
#include "read_input.h" // Entry, Point_map, Point_set

#include <CGAL/compute_average_spacing.h>
#include <CGAL/grid_simplify_point_set.h>
#include <CGAL/remove_outliers.h>

#include <algorithm>
#include <string>
#include <vector>

namespace orient_points {

typedef CGAL::Parallel_if_available_tag Concurrency;

/// Leaves out of `points` those whose distance to their 24 nearest neighbours
/// exceeds `factor` times the points' mean; returns what the thin stage's
/// summary line says of it.
inline std::string remove_outliers_beyond(std::vector<Entry>& points, double factor)
{
  const unsigned k = 24;
  const auto np = CGAL::parameters::point_map(Point_map());
  const double mean = CGAL::compute_average_spacing<Concurrency>(points, k, np);
  const std::size_t before = points.size();
  points.erase(
    CGAL::remove_outliers<Concurrency>(points, k, np.threshold_percent(100.).threshold_distance(factor * mean)),
    points.end());
  const std::size_t removed = before - points.size();
  // CGAL's score: the root mean square of the distances to the k neighbours.
  return std::to_string(removed) + (removed == 1 ? " outlier" : " outliers") +
         " removed (root mean square distance to 24 neighbours above " + format_number(factor) +
         " x the points' mean distance to 24 neighbours, " + format_number(mean) + ")";
}

/// Keeps one of `points` per cell of a grid of `factor` times their average
/// spacing; returns what the thin stage's summary line says of it.
inline std::string simplify_by_grid(std::vector<Entry>& points, double factor)
{
  const auto np = CGAL::parameters::point_map(Point_map());
  const double spacing = CGAL::compute_average_spacing<Concurrency>(points, 6, np);
  const std::size_t before = points.size();
  points.erase(CGAL::grid_simplify_point_set(points, factor * spacing, np), points.end());
  return std::to_string(before - points.size()) + " removed by the grid of cell " + format_number(factor * spacing);
}

/// After thinning left points out of `work`: INPUT's points are those of
/// `work` and `non_finite`, renumbered in INPUT's order, and `file_points`
/// keeps only those. Returns how many are left of INPUT's `size`.
inline std::size_t keep_only(std::size_t size, std::vector<Entry>& work, std::vector<Entry>& non_finite,
                             Point_set& file_points)
{
  std::vector<std::size_t> new_index(size, std::size_t(-1));
  for (const Entry& e : work)
    new_index[std::get<2>(e)] = 0;
  for (const Entry& e : non_finite)
    new_index[std::get<2>(e)] = 0;
  std::size_t count = 0;
  for (std::size_t& index : new_index)
    if (index == 0)
      index = count++;
  std::sort(work.begin(), work.end(),
            [](const Entry& a, const Entry& b) { return std::get<2>(a) < std::get<2>(b); });
  for (Entry& e : work)
    std::get<2>(e) = new_index[std::get<2>(e)];
  for (Entry& e : non_finite)
    std::get<2>(e) = new_index[std::get<2>(e)];
  // A freshly read Point_set_3's index is the point's place in INPUT.
  file_points.remove(
    std::stable_partition(file_points.begin(), file_points.end(),
                          [&new_index](Point_set::Index i) { return new_index[std::size_t(i)] != std::size_t(-1); }),
    file_points.end());
  file_points.collect_garbage();
  return count;
}

} // namespace orient_points

#endif // ORIENT_POINTS_THIN_H
