// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Must not compile with -DNON_INTEGER_NEIGHBORS (number_of_neighbors(3.7),
// which would truncate) nor with -DSCALAR_VIEWPOINTS (a point where a range
// is expected): the compiler's message names the parameter; see
// test/containers_tests.cmake. Without either it compiles.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/orient_by_contraction_visibility.h>
#include <CGAL/property_map.h>

#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef std::pair<Kernel::Point_3, Kernel::Vector_3> Point_with_normal;

int main()
{
  std::vector<Point_with_normal> points;
  const auto maps = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                      .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>());
#if defined(NON_INTEGER_NEIGHBORS)
  CGAL::orient_by_contraction_visibility(points,
                                         CGAL::parameters::orientation_parameters(maps).number_of_neighbors(3.7));
#elif defined(SCALAR_VIEWPOINTS)
  CGAL::orient_by_contraction_visibility(
    points, CGAL::parameters::orientation_parameters(maps).viewpoints(Kernel::Point_3(0, 0, 3)));
#else
  CGAL::orient_by_contraction_visibility(
    points, CGAL::parameters::orientation_parameters(maps).number_of_neighbors(12).viewpoints(
              std::vector<Kernel::Point_3>{Kernel::Point_3(0, 0, 3)}));
#endif
  return 0;
}
