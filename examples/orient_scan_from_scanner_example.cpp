// SPDX-License-Identifier: GPL-3.0-or-later
//
// Orients the normals of an open scan from the position of its scanner,
// given in the scan's own coordinates. By default: CGAL's airborne LIDAR scan
// points_3/b9_training.ply, scanned from above.
//
// Usage: orient_scan_from_scanner_example [input [output [x y z]]]
// Without x y z the scanner is taken above the middle of the scan, higher
// than its top by half its bounding box diagonal, as an airborne scanner is.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/bounding_box.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/orient_by_contraction_visibility.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef CGAL::Point_set_3<Point, Vector> Point_set;

typedef CGAL::Parallel_if_available_tag Concurrency_tag;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("points_3/b9_training.ply");
  const std::string output = argc > 2 ? argv[2] : "oriented_scan.ply";
  if (argc != 1 && argc != 2 && argc != 3 && argc != 6)
  {
    std::cerr << "Usage: " << argv[0] << " [input [output [x y z]]]" << std::endl;
    return EXIT_FAILURE;
  }

  Point_set points;
  if (!CGAL::IO::read_point_set(input, points) || points.empty())
  {
    std::cerr << "Error: cannot read file " << input << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "Read " << points.size() << " points" << std::endl;

  // Where the scanner stood, in the scan's coordinates.
  Point scanner;
  if (argc == 6)
  {
    double c[3];
    for (int i = 0; i < 3; ++i)
    {
      char* end = nullptr;
      c[i] = std::strtod(argv[3 + i], &end);
      if (end == argv[3 + i] || *end != '\0' || !std::isfinite(c[i]))
      {
        std::cerr << "Error: the scanner position must be three finite numbers" << std::endl;
        return EXIT_FAILURE;
      }
    }
    scanner = Point(c[0], c[1], c[2]);
  }
  else
  {
    const Kernel::Iso_cuboid_3 box = CGAL::bounding_box(points.points().begin(), points.points().end());
    const double half_diagonal = std::sqrt(CGAL::squared_distance(box.min(), box.max())) / 2.;
    scanner = Point((box.xmin() + box.xmax()) / 2., (box.ymin() + box.ymax()) / 2., box.zmax() + half_diagonal);
  }
  std::cout << "Scanner at " << scanner << std::endl;

  // Unoriented normals, as CGAL's point set processing estimates them.
  points.add_normal_map();
  CGAL::jet_estimate_normals<Concurrency_tag>(points, 18, points.parameters());

  /// [Scanner]
  // The scanner position replaces the default viewpoints (a cube around the
  // points): a point it sees gets the side of its normal that faces it.
  // A scan that stores a sensor position per point passes it as
  // viewpoint_map(map) instead.
  const std::vector<Point> scanners(1, scanner);
  Point_set::iterator unoriented;
  try
  {
    unoriented = CGAL::orient_by_contraction_visibility<Concurrency_tag>(
      points, CGAL::parameters::orientation_parameters(points.parameters()).viewpoints(scanners));
  }
  catch (const std::invalid_argument& error) // a scanner too far from the points to be mapped
  {
    std::cerr << "Error: " << error.what() << std::endl;
    return EXIT_FAILURE;
  }
  /// [Scanner]
  const std::size_t number_unoriented = std::distance(unoriented, points.end());
  std::cout << points.size() - number_unoriented << " points oriented, " << number_unoriented << " unoriented"
            << std::endl;

  // What an airborne scan should show: normals up, walls aside.
  std::size_t up = 0;
  for (Point_set::Index i : points)
    if (points.normal(i).z() > 0.)
      ++up;
  std::cout << up << " of " << points.size() << " normals point up" << std::endl;

  if (!CGAL::IO::write_point_set(output, points, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Error: cannot write file " << output << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "Wrote " << output << std::endl;
  return EXIT_SUCCESS;
}
