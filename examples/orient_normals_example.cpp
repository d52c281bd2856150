// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/jet_estimate_normals.h>
#include <CGAL/orient_by_contraction_visibility.h>
#include <CGAL/property_map.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/IO/write_points.h>

#include <utility> // defines std::pair
#include <list>
#include <iterator>
#include <iostream>

// Types
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;

// Point with normal vector stored in a std::pair.
typedef std::pair<Point, Vector> PointVectorPair;

// Concurrency
typedef CGAL::Parallel_if_available_tag Concurrency_tag;

int main(int argc, char* argv[])
{
  const std::string fname = (argc > 1) ? argv[1] : CGAL::data_file_path("points_3/sphere_1k.xyz");
  const std::string output_fname = (argc > 2) ? argv[2] : "oriented_normals.ply";

  // Reads a point set file in points[].
  std::list<PointVectorPair> points;
  if (!CGAL::IO::read_points(fname, std::back_inserter(points),
                             CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PointVectorPair>())))
  {
    std::cerr << "Error: cannot read file " << fname << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "Read " << points.size() << " points" << std::endl;

  // Estimates normals direction.
  // Note: jet_estimate_normals() requires a range of points
  // as well as property maps to access each point's position and normal.
  const int nb_neighbors = 18; // K-nearest neighbors = 3 rings

  CGAL::jet_estimate_normals<Concurrency_tag>(
    points, nb_neighbors,
    CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PointVectorPair>())
      .normal_map(CGAL::Second_of_pair_property_map<PointVectorPair>()));

  // Orients normals.
  // Note: orient_by_contraction_visibility() requires a range of points
  // as well as property maps to access each point's position and normal.
  // It replaces CGAL::mst_orient_normals(points, nb_neighbors, ...): same
  // range, same property maps, same return value.
  /// [Orient]
  std::list<PointVectorPair>::iterator unoriented_points_begin =
    CGAL::orient_by_contraction_visibility<Concurrency_tag>(
      points, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PointVectorPair>())
                .normal_map(CGAL::Second_of_pair_property_map<PointVectorPair>()));
  /// [Orient]

  // Optional: delete points with an unoriented normal
  // if you plan to call a reconstruction algorithm that expects oriented normals.
  const std::size_t nb_unoriented = std::distance(unoriented_points_begin, points.end());
  points.erase(unoriented_points_begin, points.end());
  std::cout << points.size() << " points oriented, " << nb_unoriented << " unoriented" << std::endl;

  // Saves the oriented points.
  if (!CGAL::IO::write_points(output_fname, points,
                              CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PointVectorPair>())
                                .normal_map(CGAL::Second_of_pair_property_map<PointVectorPair>())
                                .stream_precision(17)))
  {
    std::cerr << "Error: cannot write file " << output_fname << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "Wrote " << output_fname << std::endl;

  return EXIT_SUCCESS;
}
