// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The neighbours of the normal estimation when --normal-neighbors is auto:
// CGAL's scale estimate, within the range where it was measured to help.

#ifndef ORIENT_POINTS_NORMAL_NEIGHBORS_H
#define ORIENT_POINTS_NORMAL_NEIGHBORS_H

#include "read_input.h" // Entry, Point_map

#include <CGAL/estimate_scale.h>

#include <algorithm>
#include <vector>

namespace orient_points {

/// The automatic neighbourhood: at most this many points are asked for their scale.
constexpr std::size_t scale_queries = 1000;
/// ... and the scale is taken within these bounds (doc/tuning.md, "Neighbours of the tool's normals").
constexpr std::size_t fewest_normal_neighbors = 18, most_normal_neighbors = 30;

/// CGAL's scale in the k-nearest-neighbour sense (the smallest k at which the
/// neighbourhoods look like a surface), as the median over up to
/// `scale_queries` points spread through `points`, within
/// [fewest_normal_neighbors, most_normal_neighbors]. Sets too small to
/// estimate a scale take the fewest.
inline std::size_t automatic_normal_neighbors(const std::vector<Entry>& points)
{
  if (points.size() <= most_normal_neighbors)
    return fewest_normal_neighbors;
  std::vector<Point> queries;
  const std::size_t stride = (std::max)(std::size_t(1), points.size() / scale_queries);
  for (std::size_t i = 0; i < points.size(); i += stride)
    queries.push_back(std::get<0>(points[i]));
  std::vector<std::size_t> scales;
  CGAL::estimate_local_k_neighbor_scales(points, queries, std::back_inserter(scales),
                                         CGAL::parameters::point_map(Point_map()));
  std::nth_element(scales.begin(), scales.begin() + scales.size() / 2, scales.end());
  return std::clamp(scales[scales.size() / 2], fewest_normal_neighbors, most_normal_neighbors);
}

} // namespace orient_points

#endif // ORIENT_POINTS_NORMAL_NEIGHBORS_H
