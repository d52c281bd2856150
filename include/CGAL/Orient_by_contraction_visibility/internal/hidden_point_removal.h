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
// Before the hull, the flipped points proven strictly inside it are left out
// (possible_hull_vertices()): the hull keeps a few per cent of them, and its
// vertices are the same without the others.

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
#include <array>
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

/// The images q' = q + 2 (R - |q|) q / |q| of the points, q = x - viewpoint,
/// in the frame whose origin is the viewpoint; R = (largest |q|) *
/// 10^radius_exponent (gamma). A point at the viewpoint maps to the origin.
/// False when R is not positive and finite.
inline bool flipped_through_sphere(const std::vector<Point>& points, const Point& viewpoint, double radius_exponent,
                                   std::vector<Point>& flipped)
{
  flipped.clear();
  double largest = 0.;
  for (const Point& p : points)
    largest = (std::max)(largest, std::sqrt(CGAL::squared_distance(p, viewpoint)));
  const double radius = largest * std::pow(10., radius_exponent);
  if (!(largest > 0.) || !std::isfinite(radius))
    return false;
  flipped.reserve(points.size() + 1);
  for (const Point& p : points)
  {
    const Vector q = p - viewpoint;
    const double length = std::sqrt(q.squared_length());
    flipped.push_back(CGAL::ORIGIN + (length > 0. ? (2. * radius / length - 1.) : 0.) * q);
  }
  return true;
}

/// A point seen from the origin: its vector and that vector's length.
struct Ray
{
  Vector vector;
  double length;
};

/// Whether p is strictly inside the tetrahedron of the origin, a, b and c,
/// by a margin (relative 1e-10) far beyond the rounding of the determinants
/// (the error bound of CGAL's filter for them is about 5e-15).
inline bool strictly_inside_tetrahedron_at_origin(const Ray& a, const Ray& b, const Ray& c, const Ray& p)
{
  constexpr double margin = 1e-10;
  const double orientation = CGAL::determinant(a.vector, b.vector, c.vector);
  if (!(std::abs(orientation) > margin * a.length * b.length * c.length))
    return false;
  const double sign = orientation > 0. ? 1. : -1.;
  // Inside the cone of a, b, c, then on the origin's side of their plane.
  if (!(sign * CGAL::determinant(a.vector, b.vector, p.vector) > margin * a.length * b.length * p.length) ||
      !(sign * CGAL::determinant(b.vector, c.vector, p.vector) > margin * b.length * c.length * p.length) ||
      !(sign * CGAL::determinant(c.vector, a.vector, p.vector) > margin * c.length * a.length * p.length))
    return false;
  const Vector u = b.vector - a.vector, v = c.vector - a.vector, w = p.vector - a.vector;
  return -sign * CGAL::determinant(u, v, w) >
         margin * std::sqrt(u.squared_length() * v.squared_length() * w.squared_length());
}

/// Points per cell of the grid of directions in possible_hull_vertices().
constexpr double points_per_direction_cell = 4.;

/// The arrays of one hidden point removal, each of about the size of the
/// point set, kept from one view to the next on the same thread: the first
/// write to fresh memory costs a page fault per 4 KB, which took more time
/// than the cull itself (doc/tuning.md, "Page faults and one-thread work
/// around the solves").
struct Hull_buffers
{
  std::vector<Point> flipped;
  std::vector<std::size_t> images, candidates, hull_vertices;
  // possible_hull_vertices()
  std::vector<Ray> rays;
  std::vector<std::array<double, 2> > projected;
  std::vector<char> gridded;
  std::vector<std::array<long, 2> > cell;
  std::vector<std::size_t> outermost;
};

/// Of the points `flipped[i]`, i in `indices`, those that may be vertices of
/// the hull of them and the origin: each point left out is strictly inside a
/// tetrahedron of the origin and three of the others, so the hull's vertices
/// are the same, and the exact hull has fewer points to sort out. Seen from
/// the viewpoint the flipped points form a thin shell (radii 2R - |q|, R ten
/// times the largest |q|) of which the hull keeps a few per cent. A grid over
/// the directions (gnomonic coordinates around their mean, within 60 degrees
/// of it) takes the outermost point of each cell; a point is tested against
/// the two triangles of the outermost points of the four diagonal neighbours
/// of its cell, then of the four side neighbours (doc/tuning.md, "Hidden
/// point removal"). `candidates` receives them; `buffers` holds the
/// arrays of the cull.
inline void possible_hull_vertices(const std::vector<Point>& flipped, const std::vector<std::size_t>& indices,
                                   Hull_buffers& buffers, std::vector<std::size_t>& candidates)
{
  const std::size_t n = indices.size();
  std::vector<Ray>& rays = buffers.rays;
  rays.resize(n);
  Vector direction_sum(0., 0., 0.);
  bool lengths_in_range = true;
  for (std::size_t k = 0; k < n; ++k)
  {
    rays[k].vector = flipped[indices[k]] - CGAL::ORIGIN;
    rays[k].length = std::sqrt(rays[k].vector.squared_length());
    lengths_in_range = lengths_in_range && rays[k].length > 1e-50 && rays[k].length < 1e50;
    if (rays[k].length > 0.)
      direction_sum = direction_sum + rays[k].vector / rays[k].length;
  }
  // Directions spread all around the viewpoint leave no shell to grid; beyond
  // lengths of 1e-50 to 1e50 the determinants and their margins could
  // underflow or overflow (from the viewcube, in the normalized frame: 15 to 50).
  const double sum_length = std::sqrt(direction_sum.squared_length());
  if (!lengths_in_range || !(sum_length > 0.5 * double(n)))
  {
    candidates = indices;
    return;
  }
  const Vector axis = direction_sum / sum_length;
  Vector e1 = CGAL::cross_product(axis, std::abs(axis.x()) < 0.6 ? Vector(1., 0., 0.) : Vector(0., 1., 0.));
  e1 = e1 / std::sqrt(e1.squared_length());
  const Vector e2 = CGAL::cross_product(axis, e1);

  // Gnomonic coordinates of the rays within 60 degrees of the axis, then their cells.
  const std::size_t none = std::size_t(-1);
  std::vector<std::array<double, 2> >& projected = buffers.projected;
  std::vector<char>& gridded = buffers.gridded;
  projected.resize(n);
  gridded.assign(n, 0);
  double low[2] = {0., 0.}, high[2] = {0., 0.};
  std::size_t count = 0;
  for (std::size_t k = 0; k < n; ++k)
  {
    const double t = rays[k].vector * axis;
    if (!(t > 0.5 * rays[k].length))
      continue;
    projected[k] = {{(rays[k].vector * e1) / t, (rays[k].vector * e2) / t}};
    gridded[k] = 1;
    for (int c = 0; c < 2; ++c)
    {
      low[c] = count ? (std::min)(low[c], projected[k][c]) : projected[k][c];
      high[c] = count ? (std::max)(high[c], projected[k][c]) : projected[k][c];
    }
    ++count;
  }
  const long side = long(std::sqrt(double(count) / points_per_direction_cell));
  if (side < 3 || !(high[0] > low[0]) || !(high[1] > low[1]))
  {
    candidates = indices;
    return;
  }
  std::vector<std::array<long, 2> >& cell = buffers.cell;
  std::vector<std::size_t>& outermost = buffers.outermost; // k of the longest ray of each cell
  cell.resize(n);
  outermost.assign(std::size_t(side * side), none);
  for (std::size_t k = 0; k < n; ++k)
    if (gridded[k])
    {
      for (int c = 0; c < 2; ++c)
        cell[k][c] = (std::min)(side - 1, long(double(side) * (projected[k][c] - low[c]) / (high[c] - low[c])));
      std::size_t& longest = outermost[std::size_t(cell[k][0] * side + cell[k][1])];
      if (longest == none || rays[k].length > rays[longest].length)
        longest = k;
    }
  const auto outermost_at = [&](long i, long j) {
    return i < 0 || j < 0 || i >= side || j >= side ? none : outermost[std::size_t(i * side + j)];
  };
  // Below the triangles (a, b, c) and (a, c, d) of the outermost rays of four cells.
  const auto below = [&](const Ray& p, const std::array<std::size_t, 4>& corners) {
    for (std::size_t corner : corners)
      if (corner == none)
        return false;
    const Ray &a = rays[corners[0]], &b = rays[corners[1]], &c = rays[corners[2]], &d = rays[corners[3]];
    return strictly_inside_tetrahedron_at_origin(a, b, c, p) || strictly_inside_tetrahedron_at_origin(a, c, d, p);
  };
  candidates.clear();
  for (std::size_t k = 0; k < n; ++k)
  {
    if (gridded[k])
    {
      const long i = cell[k][0], j = cell[k][1];
      if (below(rays[k], {{outermost_at(i - 1, j - 1), outermost_at(i + 1, j - 1), outermost_at(i + 1, j + 1),
                           outermost_at(i - 1, j + 1)}}) ||
          below(rays[k],
                {{outermost_at(i - 1, j), outermost_at(i, j - 1), outermost_at(i + 1, j), outermost_at(i, j + 1)}}))
        continue;
    }
    candidates.push_back(indices[k]);
  }
}

/// possible_hull_vertices() with arrays of its own.
inline std::vector<std::size_t> possible_hull_vertices(const std::vector<Point>& flipped,
                                                       const std::vector<std::size_t>& indices)
{
  Hull_buffers buffers;
  std::vector<std::size_t> candidates;
  possible_hull_vertices(flipped, indices, buffers, candidates);
  return candidates;
}

/// Sets visible[i] to 1 for the points visible from `viewpoint`, 0 for the
/// others: the points whose flipped image (flipped_through_sphere()) is a
/// vertex of the hull of the flipped points and the viewpoint. A point at the
/// viewpoint itself is hidden. Returns false, with every point hidden, when
/// the hull cannot be built (for example all points at the viewpoint).
/// `buffers` holds the arrays of the computation.
inline bool mark_visible_points(const std::vector<Point>& points, const Point& viewpoint, double radius_exponent,
                                std::vector<char>& visible, Hull_buffers& buffers)
{
  visible.assign(points.size(), 0);
  std::vector<Point>& flipped = buffers.flipped;
  if (!flipped_through_sphere(points, viewpoint, radius_exponent, flipped))
    return false;
  std::vector<std::size_t>& images = buffers.images;
  images.clear();
  for (std::size_t i = 0; i < points.size(); ++i)
    if ((points[i] - viewpoint).squared_length() > 0.)
      images.push_back(i);
  // The viewpoint, the origin of the flipped frame, is a point of the hull.
  const std::size_t viewpoint_index = flipped.size();
  flipped.push_back(CGAL::ORIGIN);
  std::vector<std::size_t>& candidates = buffers.candidates;
  possible_hull_vertices(flipped, images, buffers, candidates);
  candidates.push_back(viewpoint_index);

  std::vector<std::size_t>& hull_vertices = buffers.hull_vertices;
  hull_vertices.clear();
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

/// mark_visible_points() with arrays of its own.
inline bool mark_visible_points(const std::vector<Point>& points, const Point& viewpoint, double radius_exponent,
                                std::vector<char>& visible)
{
  Hull_buffers buffers;
  return mark_visible_points(points, viewpoint, radius_exponent, visible, buffers);
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
