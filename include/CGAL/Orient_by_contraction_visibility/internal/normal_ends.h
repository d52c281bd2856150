// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 3 with a positive `normal_offset`, in place of the contraction: the
// two ends of each point's normal. The views compare x_i + delta n_i with
// x_i - delta n_i (delta a share of the mean neighbourhood extent E) as the
// paper's compare p_i with its contracted s_i: on a closed surface whose
// local thickness is above 2 delta the inner end is hidden from every view,
// so the end a view sees is the outside, whatever the unoriented normal's
// sign. No linear system is solved, and under noise the ends stay along the
// normals where the contraction moves points mostly along the surface
// (doc/tuning.md, "The two ends of each point's normal").

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_NORMAL_ENDS_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_NORMAL_ENDS_H

#include <CGAL/Orient_by_contraction_visibility/internal/normalization.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// x_i + offset n_i / |n_i| in `front`, x_i - offset n_i / |n_i| in `back`
/// (x_i itself for a zero normal).
inline void normal_ends(const std::vector<Point>& points, const std::vector<Vector>& normals, double offset,
                        std::vector<Point>& front, std::vector<Point>& back)
{
  front.clear();
  back.clear();
  front.reserve(points.size());
  back.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const double length = std::sqrt(normals[i].squared_length());
    const Vector step = length > 0. ? normals[i] * (offset / length) : Vector(0., 0., 0.);
    front.push_back(points[i] + step);
    back.push_back(points[i] - step);
  }
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif // CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_NORMAL_ENDS_H
