// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/orient_by_contraction_visibility.h>
#include <CGAL/property_map.h>
#include <CGAL/Real_timer.h>
#include <CGAL/IO/read_points.h>

#include <iostream>
#include <iterator>
#include <tuple>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;

// A point and two normals: one for each orienter.
typedef std::tuple<Point, Vector, Vector> Point_with_two_normals;
typedef CGAL::Nth_of_tuple_property_map<0, Point_with_two_normals> Point_map;
typedef CGAL::Nth_of_tuple_property_map<1, Point_with_two_normals> Mst_normal_map;
typedef CGAL::Nth_of_tuple_property_map<2, Point_with_two_normals> Cv_normal_map;

typedef CGAL::Parallel_if_available_tag Concurrency_tag;

int main(int argc, char* argv[])
{
  const std::string fname = (argc > 1) ? argv[1] : CGAL::data_file_path("points_3/kitten.xyz");

  std::vector<Point_with_two_normals> points;
  if (!CGAL::IO::read_points(fname, std::back_inserter(points), CGAL::parameters::point_map(Point_map())))
  {
    std::cerr << "Error: cannot read file " << fname << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "Read " << points.size() << " points" << std::endl;

  // The same unoriented normals for both.
  const int nb_neighbors = 18;
  CGAL::jet_estimate_normals<Concurrency_tag>(points, nb_neighbors,
                                              CGAL::parameters::point_map(Point_map()).normal_map(Mst_normal_map()));
  for (Point_with_two_normals& p : points)
    std::get<2>(p) = std::get<1>(p);

  // Each orienter writes its own normal map only.
  CGAL::Real_timer timer;
  timer.start();
  const auto cv_unoriented = CGAL::orient_by_contraction_visibility<Concurrency_tag>(
    points, CGAL::parameters::point_map(Point_map()).normal_map(Cv_normal_map()));
  timer.stop();
  const double cv_time = timer.time();
  const std::size_t cv_count = std::distance(points.begin(), cv_unoriented);

  // mst_orient_normals() moves the points it cannot orient to the end: the
  // first mst_count points are oriented by both.
  timer.reset();
  timer.start();
  const auto mst_unoriented = CGAL::mst_orient_normals(
    points, nb_neighbors, CGAL::parameters::point_map(Point_map()).normal_map(Mst_normal_map()));
  timer.stop();
  const double mst_time = timer.time();
  const std::size_t mst_count = std::distance(points.begin(), mst_unoriented);

  std::cout << "orient_by_contraction_visibility: " << cv_count << " oriented in " << cv_time << " s" << std::endl;
  std::cout << "mst_orient_normals:               " << mst_count << " oriented in " << mst_time << " s" << std::endl;

  // Only the signs differ: count the points on which the orienters disagree.
  std::size_t disagree = 0;
  for (auto it = points.begin(); it != mst_unoriented; ++it)
    if (std::get<1>(*it) * std::get<2>(*it) < 0)
      ++disagree;
  std::cout << "The orienters disagree on " << disagree << " of " << mst_count << " points" << std::endl;

  return EXIT_SUCCESS;
}
