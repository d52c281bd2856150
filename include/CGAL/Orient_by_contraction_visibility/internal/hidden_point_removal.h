// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 4 of the method: the hidden point removal operator of Katz, Tal and
// Basri 2007 (paper, Section 3.2). Seen from C, each point q = x - C is
// flipped through a sphere of radius R: q' = q + 2 (R - |q|) q / |q|; the
// points visible from C are those whose flipped image is a vertex of the
// convex hull of the flipped set and C itself. The hull is CGAL's, with the
// exact predicates of Epick, through extreme_points_3 on point indices.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_HIDDEN_POINT_REMOVAL_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_HIDDEN_POINT_REMOVAL_H

#include <CGAL/Orient_by_contraction_visibility/internal/normalization.h>

#include <CGAL/Extreme_points_traits_adapter_3.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <exception>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// Sets visible[i] to 1 for the points visible from `viewpoint`, 0 for the
/// others. R = (largest |q|) * 10^radius_exponent (gamma). A point at the
/// viewpoint itself is hidden. Returns false, with every point hidden, when
/// the hull cannot be built (for example all points at the viewpoint).
inline bool mark_visible_points(const std::vector<Point>& points, const Point& viewpoint, double radius_exponent,
                                std::vector<char>& visible)
{
  visible.assign(points.size(), 0);
  double largest = 0.;
  for (const Point& p : points)
    largest = (std::max)(largest, std::sqrt(CGAL::squared_distance(p, viewpoint)));
  const double radius = largest * std::pow(10., radius_exponent);
  if (!(largest > 0.) || !std::isfinite(radius))
    return false;

  // Flipped points, then the viewpoint (the origin of the flipped frame).
  std::vector<Point> flipped;
  std::vector<std::size_t> candidates;
  flipped.reserve(points.size() + 1);
  candidates.reserve(points.size() + 1);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const Vector q = points[i] - viewpoint;
    const double length = std::sqrt(q.squared_length());
    flipped.push_back(CGAL::ORIGIN + (length > 0. ? (2. * radius / length - 1.) : 0.) * q);
    if (length > 0.)
      candidates.push_back(i);
  }
  const std::size_t viewpoint_index = flipped.size();
  flipped.push_back(CGAL::ORIGIN);
  candidates.push_back(viewpoint_index);

  std::vector<std::size_t> hull_vertices;
  try
  {
    CGAL::extreme_points_3(candidates, std::back_inserter(hull_vertices),
                           CGAL::make_extreme_points_traits_adapter(CGAL::make_property_map(flipped)));
  }
  catch (const std::exception&)
  {
    return false; // a degenerate configuration CGAL refuses: this view votes for nobody
  }
  for (std::size_t v : hull_vertices)
    if (v != viewpoint_index)
      visible[v] = 1;
  return true;
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
