// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Before step 1 and after step 7: which input points can be oriented (finite
// coordinates and a finite, non-zero normal, used at unit length), read once
// from the range; the oriented normals written back into it.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_ORIENTABLE_INPUT_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_ORIENTABLE_INPUT_H

#include <CGAL/Orient_by_contraction_visibility/internal/normalization.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// Unit vector of (x, y, z), or false for a zero or non-finite vector.
/// Scaled by the largest coordinate first so that tiny vectors do not vanish.
inline bool unit_vector(double x, double y, double z, Vector& unit)
{
  // Each coordinate on its own: std::max passes over a NaN that is not first.
  if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z)))
    return false;
  const double largest = (std::max)({std::abs(x), std::abs(y), std::abs(z)});
  if (!(largest > 0.))
    return false;
  const Vector scaled(x / largest, y / largest, z / largest);
  unit = scaled / std::sqrt(scaled.squared_length());
  return true;
}

template <typename PointLike>
std::array<double, 3> coordinates(const PointLike& p)
{
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

inline bool is_finite(const std::array<double, 3>& c)
{
  return std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]);
}

/// A point can be oriented when its coordinates are finite and its normal is
/// finite and non-zero; `unit` receives the normal scaled to unit length.
template <typename PointLike, typename VectorLike>
bool orientable_normal(const PointLike& p, const VectorLike& n, Vector& unit)
{
  return is_finite(coordinates(p)) &&
         unit_vector(CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z()), unit);
}

template <typename PointLike, typename VectorLike>
bool is_orientable(const PointLike& p, const VectorLike& n)
{
  Vector unit;
  return orientable_normal(p, n, unit);
}

/// The points of a range that can be oriented, in range order.
struct Orientable_input
{
  std::vector<char> orientable; // per element of the range
  std::vector<std::array<double, 3> > coordinates;
  std::vector<Vector> normals;                 // at unit length
  std::vector<std::array<double, 3> > sensors; // empty without a viewpoint_map
};

/// Appends the sensor position of `key` (non-finite coordinates: no sensor vote).
template <typename ViewpointMap, typename Key>
void read_sensor(const ViewpointMap& viewpoint_map, const Key& key, std::vector<std::array<double, 3> >& sensors)
{
  sensors.push_back(coordinates(get(viewpoint_map, key)));
}
template <typename Key>
void read_sensor(internal_np::Param_not_found, const Key&, std::vector<std::array<double, 3> >&)
{}

template <typename PointRange, typename PointMap, typename NormalMap, typename ViewpointMap>
Orientable_input read_orientable_input(const PointRange& points, const PointMap& point_map,
                                       const NormalMap& normal_map, const ViewpointMap& viewpoint_map)
{
  Orientable_input input;
  for (const auto& element : points)
  {
    const auto& p = get(point_map, element);
    Vector unit;
    input.orientable.push_back(orientable_normal(p, get(normal_map, element), unit));
    if (!input.orientable.back())
      continue;
    input.coordinates.push_back(coordinates(p));
    input.normals.push_back(unit);
    read_sensor(viewpoint_map, element, input.sensors);
  }
  return input;
}

template <typename ConfidenceMap, typename Key>
void put_confidence(const ConfidenceMap& confidence_map, Key& key, int vote)
{
  put(confidence_map, key, vote);
}
template <typename Key>
void put_confidence(internal_np::Param_not_found, Key&, int)
{}

/// Writes the oriented normals (as `GeomTraits::Vector_3`) of the orientable points and
/// the vote of every point (0 for the others), then moves the points that
/// could not be oriented to the end, keeping the order of both parts.
/// Returns the first of them.
template <typename GeomTraits, typename PointRange, typename PointMap, typename NormalMap, typename ConfidenceMap>
typename PointRange::iterator write_oriented(PointRange& points, const PointMap& point_map,
                                             const NormalMap& normal_map, const ConfidenceMap& confidence_map,
                                             const Orientable_input& input, const std::vector<Vector>& oriented,
                                             const std::vector<int>& votes)
{
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Vector_3 Vector_3;
  std::size_t element_index = 0, next = 0;
  for (auto& element : points)
  {
    const bool orientable = input.orientable[element_index++];
    if (orientable)
    {
      const Vector& n = oriented[next];
      put(normal_map, element, Vector_3(FT(n.x()), FT(n.y()), FT(n.z())));
    }
    put_confidence(confidence_map, element, orientable ? votes[next] : 0);
    next += orientable;
  }
  if (input.coordinates.size() == input.orientable.size()) // every point oriented
    return points.end();
  // The normals written are orientable and the others untouched: the test gives the same answer again.
  return std::stable_partition(points.begin(), points.end(), [&](const auto& element) {
    return is_orientable(get(point_map, element), get(normal_map, element));
  });
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
