// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Points put in the method's normalized frame (step 1), for the tests of the
// later stages, which work in that frame.

#ifndef ORIENT_TEST_NORMALIZED_POINTS_H
#define ORIENT_TEST_NORMALIZED_POINTS_H

#include <CGAL/Orient_by_contraction_visibility/internal/normalization.h>

#include <array>
#include <vector>

namespace test_support {

inline std::vector<std::array<double, 3> >
coordinates_of(const std::vector<CGAL::Orient_by_contraction_visibility::internal::Point>& points)
{
  std::vector<std::array<double, 3> > c;
  for (const auto& p : points)
    c.push_back({{p.x(), p.y(), p.z()}});
  return c;
}

inline std::vector<CGAL::Orient_by_contraction_visibility::internal::Point>
normalized(const std::vector<CGAL::Orient_by_contraction_visibility::internal::Point>& points)
{
  namespace internal = CGAL::Orient_by_contraction_visibility::internal;
  const internal::Normalized_frame frame = internal::normalized_frame(coordinates_of(points));
  std::vector<internal::Point> result;
  for (const internal::Point& p : points)
    result.push_back(frame.to_normalized(p.x(), p.y(), p.z()));
  return result;
}

} // namespace test_support

#endif
