// SPDX-License-Identifier: GPL-3.0-or-later
// Runs the two orienters on the same points and unoriented normals and
// returns the normals in input order, whatever the orienter did to the order.

#ifndef ORIENT_TEST_SUPPORT_ORIENTERS_H
#define ORIENT_TEST_SUPPORT_ORIENTERS_H

#include "ground_truth.h"

#include <CGAL/mst_orient_normals.h>
#include <CGAL/orient_by_contraction_visibility.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <tuple>
#include <vector>

namespace orienters {

using ground_truth::Point_3;
using ground_truth::Vector_3;

/// A point, its normal and its input index.
typedef std::tuple<Point_3, Vector_3, std::size_t> Indexed_point;
typedef CGAL::Nth_of_tuple_property_map<0, Indexed_point> Point_map;
typedef CGAL::Nth_of_tuple_property_map<1, Indexed_point> Normal_map;

inline std::vector<Indexed_point> indexed(const std::vector<Point_3>& points, const std::vector<Vector_3>& normals)
{
  std::vector<Indexed_point> result;
  result.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    result.emplace_back(points[i], normals[i], i);
  return result;
}

/// Normals of `oriented` put back in input order; `oriented_count` receives
/// how many the orienter reported as oriented.
inline std::vector<Vector_3> in_input_order(const std::vector<Indexed_point>& oriented)
{
  std::vector<Vector_3> normals(oriented.size());
  for (const Indexed_point& p : oriented)
    normals[std::get<2>(p)] = std::get<1>(p);
  return normals;
}

/// How many points the two normal sets orient differently (a zero dot
/// product counts as a difference).
inline std::size_t sign_differences(const std::vector<Vector_3>& a, const std::vector<Vector_3>& b)
{
  std::size_t differ = a.size() == b.size() ? 0 : (std::max)(a.size(), b.size());
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    differ += !(a[i] * b[i] > 0.);
  return differ;
}

/// CGAL::orient_by_contraction_visibility with `np` (point and normal maps are added).
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag,
          typename NamedParameters = CGAL::Orientation_named_parameters<bool, CGAL::internal_np::all_default_t> >
std::vector<Vector_3> contraction_visibility(const std::vector<Point_3>& points,
                                             const std::vector<Vector_3>& normals, std::size_t* unoriented = nullptr,
                                             const NamedParameters& np = CGAL::parameters::orientation_parameters())
{
  std::vector<Indexed_point> data = indexed(points, normals);
  const auto first_unoriented =
    CGAL::orient_by_contraction_visibility<ConcurrencyTag>(data, np.point_map(Point_map()).normal_map(Normal_map()));
  if (unoriented)
    *unoriented = std::size_t(data.end() - first_unoriented);
  return in_input_order(data);
}

/// CGAL::mst_orient_normals over k neighbours.
inline std::vector<Vector_3> mst(const std::vector<Point_3>& points, const std::vector<Vector_3>& normals,
                                 unsigned int k, std::size_t* unoriented = nullptr)
{
  std::vector<Indexed_point> data = indexed(points, normals);
  const auto first_unoriented =
    CGAL::mst_orient_normals(data, k, CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()));
  if (unoriented)
    *unoriented = std::size_t(data.end() - first_unoriented);
  return in_input_order(data);
}

} // namespace orienters

#endif
