// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/jet_estimate_normals.h>
#include <CGAL/orient_by_contraction_visibility.h>
#include <CGAL/point_generators_3.h>

#include <boost/property_map/function_property_map.hpp>

#include <iostream>
#include <iterator>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;

// The user's own type, as a scanner's driver might hand it out: floats, and
// no CGAL type inside.
struct Scan_sample
{
  float position[3];
  float normal[3];
  int station; // which scanner position saw the sample
};

// A hand-written read-write property map: get() builds a CGAL vector from
// the floats, put() stores one back.
struct Scan_normal_map
{
  typedef Scan_sample key_type;
  typedef Vector value_type;
  typedef Vector reference;
  typedef boost::read_write_property_map_tag category;

  friend Vector get(const Scan_normal_map&, const Scan_sample& s)
  {
    return Vector(s.normal[0], s.normal[1], s.normal[2]);
  }
  friend void put(const Scan_normal_map&, Scan_sample& s, const Vector& n)
  {
    s.normal[0] = float(n.x());
    s.normal[1] = float(n.y());
    s.normal[2] = float(n.z());
  }
};

int main()
{
  // A ball of radius 2 m centred at (10, 20, 5), scanned from four stations
  // 6 m away, 1 m above its centre.
  const Point centre(10, 20, 5);
  const std::vector<Point> stations = {Point(16, 20, 6), Point(10, 26, 6), Point(4, 20, 6), Point(10, 14, 6)};
  std::vector<Scan_sample> samples;
  CGAL::Random random(7);
  CGAL::Random_points_on_sphere_3<Point> generator(2., random);
  for (int i = 0; i < 2000; ++i, ++generator)
  {
    const Point p = centre + (*generator - CGAL::ORIGIN);
    samples.push_back({{float(p.x()), float(p.y()), float(p.z())}, {0, 0, 0}, i % 4});
  }

  /// [Property maps]
  // A read-only point map from a lambda.
  auto point_map = boost::make_function_property_map<Scan_sample>(
    [](const Scan_sample& s) { return Point(s.position[0], s.position[1], s.position[2]); });
  Scan_normal_map normal_map;

  // CGAL's functions take the same maps: unoriented normals by jet fitting.
  CGAL::jet_estimate_normals<CGAL::Parallel_if_available_tag>(
    samples, 18, CGAL::parameters::point_map(point_map).normal_map(normal_map));
  /// [Property maps]

  /// [Viewpoints]
  // The scanner stations, in the points' own coordinates, as viewpoints
  // instead of the 14 default ones: what a station sees faces it.
  auto unoriented = CGAL::orient_by_contraction_visibility(
    samples, CGAL::parameters::viewpoints(stations).point_map(point_map).normal_map(normal_map));
  /// [Viewpoints]
  std::cout << std::distance(unoriented, samples.end()) << " samples could not be oriented" << std::endl;

  // The truth is known here: the normals of a ball point away from its centre.
  std::size_t outward = 0;
  for (const Scan_sample& s : samples)
    if (get(normal_map, s) * (get(point_map, s) - centre) > 0)
      ++outward;
  std::cout << outward << " of " << samples.size() << " normals point outwards" << std::endl;

  return EXIT_SUCCESS;
}
