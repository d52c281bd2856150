// SPDX-License-Identifier: GPL-3.0-or-later
// Must not compile: the orienter is called without a normal map. The
// compiler's message must say so ("needs a normal_map"); see
// test/containers_tests.cmake. With -DWITH_NORMAL_MAP it compiles, which
// shows that the failure comes from the missing map only.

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
#ifdef WITH_NORMAL_MAP
  CGAL::orient_by_contraction_visibility(
    points, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
              .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()));
#else
  CGAL::orient_by_contraction_visibility(
    points, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>()));
#endif
  return 0;
}
