// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 4 of the method: the hidden point removal operator of Katz, Tal and
// Basri 2007 (paper, Section 3.2). Seen from C, each point q = x - C is
// flipped through a sphere of radius R: q' = q + 2 (R - |q|) q / |q|; the
// points visible from C are those whose flipped image is a vertex of the
// convex hull of the flipped set and C itself. The hull is CGAL's, with the
// exact predicates of Epick, through extreme_points_3 on point indices.
// Quickhull picks the farthest point of each face's outside set by CGAL's
// exact comparison of distances to the face's plane, which Epick evaluates
// in interval arithmetic at every call; Hull_traits puts the semi-static
// filter of CGAL's Orientation_3 in front of it (the same determinant), so
// the hull, its vertices and every vote stay those of the exact comparison.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_HIDDEN_POINT_REMOVAL_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_HIDDEN_POINT_REMOVAL_H

#include <CGAL/Orient_by_contraction_visibility/internal/normalization.h>

#include <CGAL/Convex_hull_traits_3.h>
#include <CGAL/Extreme_points_traits_adapter_3.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/determinant.h>
#include <CGAL/property_map.h>

#include <boost/type_traits/integral_constant.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// CGAL's hull traits for Epick, with a filtered comparison of distances to a plane.
struct Hull_traits : public CGAL::Convex_hull_traits_3<Kernel, CGAL::Default, CGAL::Tag_true>
{
  typedef CGAL::Convex_hull_traits_3<Kernel, CGAL::Default, CGAL::Tag_true> Base;

  /// Whether p is nearer the plane of (h.p(), h.q(), h.r()) than q on its
  /// positive side: the sign of det[hq - hp; hr - hp; p - q], as CGAL's
  /// cmp_signed_dist_to_planeC3() writes it. Each entry is a difference of
  /// two doubles, as in Orientation_3, so its static error bound holds; the
  /// exact predicate decides where the bound does not.
  struct Less_signed_distance_to_plane_3
  {
    typedef Base::Plane_3 Plane_3;
    typedef bool result_type;

    bool operator()(const Plane_3& h, const Point& p, const Point& q) const
    {
      const double ux = h.q().x() - h.p().x(), uy = h.q().y() - h.p().y(), uz = h.q().z() - h.p().z();
      const double vx = h.r().x() - h.p().x(), vy = h.r().y() - h.p().y(), vz = h.r().z() - h.p().z();
      const double wx = p.x() - q.x(), wy = p.y() - q.y(), wz = p.z() - q.z();
      const double max_x = (std::max)({std::abs(ux), std::abs(vx), std::abs(wx)});
      const double max_y = (std::max)({std::abs(uy), std::abs(vy), std::abs(wy)});
      const double max_z = (std::max)({std::abs(uz), std::abs(vz), std::abs(wz)});
      const double det = CGAL::determinant(ux, uy, uz, vx, vy, vz, wx, wy, wz);
      const double eps = 5.1107127829973299e-15 * max_x * max_y * max_z;
      const double smallest = (std::min)({max_x, max_y, max_z});
      const double largest = (std::max)({max_x, max_y, max_z});
      if (smallest == 0.)
        return false;                           // a coordinate of every row is zero: the determinant is exactly zero
      if (smallest >= 1e-97 && largest < 1e102) // no underflow in eps, no overflow in det
      {
        if (det > eps)
          return false;
        if (det < -eps)
          return true;
      }
      return Kernel().less_signed_distance_to_plane_3_object()(h.p(), h.q(), h.r(), p, q);
    }
  };

  Less_signed_distance_to_plane_3 less_signed_distance_to_plane_3_object() const
  {
    return Less_signed_distance_to_plane_3();
  }
};

} // namespace internal
} // namespace Orient_by_contraction_visibility

namespace Convex_hull_3 {
namespace internal {

/// Declared before any hull is built (the first use instantiates it): the
/// test of a side of a face's plane that CGAL specialises for its own
/// hull traits of Epick (precomputed minors, a semi-static filter) serves
/// Hull_traits, whose planes and points are those of its base.
template <>
class Is_on_positive_side_of_plane_3<Orient_by_contraction_visibility::internal::Hull_traits, boost::false_type>
  : public Is_on_positive_side_of_plane_3<Orient_by_contraction_visibility::internal::Hull_traits::Base,
                                          boost::true_type>
{
  typedef Orient_by_contraction_visibility::internal::Hull_traits Traits;
  typedef Is_on_positive_side_of_plane_3<Traits::Base, boost::true_type> Base;

public:
  typedef Base::Protector Protector;

  Is_on_positive_side_of_plane_3(const Traits& traits, const Traits::Point_3& p, const Traits::Point_3& q,
                                 const Traits::Point_3& r)
    : Base(traits, p, q, r)
  {}
};

} // namespace internal
} // namespace Convex_hull_3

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
    CGAL::extreme_points_3(
      candidates, std::back_inserter(hull_vertices),
      CGAL::make_extreme_points_traits_adapter(CGAL::make_property_map(flipped), Hull_traits()));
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
