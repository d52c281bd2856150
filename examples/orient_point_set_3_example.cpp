// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <CGAL/jet_estimate_normals.h>
#include <CGAL/orient_by_contraction_visibility.h>

#include <iostream>
#include <tuple>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;

typedef CGAL::Point_set_3<Point, Vector> Point_set;

int main(int argc, char* argv[])
{
  const std::string fname = (argc > 1) ? argv[1] : CGAL::data_file_path("points_3/sphere_1k.xyz");
  const std::string output_fname = (argc > 2) ? argv[2] : "oriented_point_set.ply";

  Point_set point_set;
  if (!CGAL::IO::read_point_set(fname, point_set))
  {
    std::cerr << "Error: cannot read file " << fname << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "Read " << point_set.size() << " points" << std::endl;

  // Add normal property and estimate unoriented normals
  point_set.add_normal_map();
  CGAL::jet_estimate_normals<CGAL::Parallel_if_available_tag>(point_set,
                                                              18, // Number of neighbors
                                                              point_set.parameters());

  // Add a property that receives each point's visibility vote
  /// [Confidence]
  Point_set::Property_map<int> confidence;
  bool created;
  std::tie(confidence, created) = point_set.add_property_map<int>("confidence", 0);

  // This package's parameters (confidence_map) continue CGAL's chain once it
  // goes through CGAL::parameters::orientation_parameters().
  Point_set::iterator unoriented_begin = CGAL::orient_by_contraction_visibility(
    point_set, CGAL::parameters::orientation_parameters(point_set.parameters()).confidence_map(confidence));
  /// [Confidence]

  // Point_set_3 keeps removed points in its garbage until collect_garbage()
  point_set.remove(unoriented_begin, point_set.end());
  std::cout << point_set.number_of_removed_points() << " points could not be oriented" << std::endl;
  point_set.collect_garbage();

  // The votes: positive or negative when a point was seen, 0 when never seen
  std::size_t voted = 0;
  for (Point_set::Index idx : point_set)
    if (confidence[idx] != 0)
      ++voted;
  std::cout << point_set.size() << " points oriented, " << voted << " with a non-zero vote" << std::endl;

  // The PLY file keeps every property: x y z nx ny nz confidence
  if (!CGAL::IO::write_point_set(output_fname, point_set, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Error: cannot write file " << output_fname << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "Wrote " << output_fname << std::endl;

  return EXIT_SUCCESS;
}
