// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/compute_average_spacing.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/orient_by_contraction_visibility.h>
#include <CGAL/poisson_surface_reconstruction.h>
#include <CGAL/property_map.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <utility> // defines std::pair
#include <vector>
#include <iostream>

// Types
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef std::pair<Point, Vector> Point_with_normal;
typedef CGAL::First_of_pair_property_map<Point_with_normal> Point_map;
typedef CGAL::Second_of_pair_property_map<Point_with_normal> Normal_map;
typedef CGAL::Surface_mesh<Point> Mesh;

typedef CGAL::Parallel_if_available_tag Concurrency_tag;

int main(int argc, char* argv[])
{
  const std::string fname = (argc > 1) ? argv[1] : CGAL::data_file_path("points_3/kitten.xyz");
  const std::string output_fname = (argc > 2) ? argv[2] : "reconstructed.off";

  // Reads the points only: a raw scan, without normals.
  std::vector<Point_with_normal> points;
  if (!CGAL::IO::read_points(fname, std::back_inserter(points), CGAL::parameters::point_map(Point_map())))
  {
    std::cerr << "Error: cannot read file " << fname << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "Read " << points.size() << " points" << std::endl;

  // Unoriented normals, then their orientation: what Poisson needs.
  CGAL::jet_estimate_normals<Concurrency_tag>(points, 18,
                                              CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()));

  /// [Orient then reconstruct]
  // Poisson reconstructs closed surfaces: saying so, no piece is read as an open sheet, and thin
  // parts under noise keep both their faces.
  const auto closed_surfaces = CGAL::parameters::orientation_parameters()
                                 .point_map(Point_map())
                                 .normal_map(Normal_map())
                                 .assume_closed_surfaces(true);
  points.erase(CGAL::orient_by_contraction_visibility<Concurrency_tag>(points, closed_surfaces), points.end());
  std::cout << points.size() << " points oriented" << std::endl;

  // Poisson with CGAL's default criteria; spacing over 6 neighbours (1 ring).
  const double spacing =
    CGAL::compute_average_spacing<Concurrency_tag>(points, 6, CGAL::parameters::point_map(Point_map()));

  Mesh mesh;
  if (!CGAL::poisson_surface_reconstruction_delaunay(points.begin(), points.end(), Point_map(), Normal_map(), mesh,
                                                     spacing))
  {
    std::cerr << "Error: the reconstruction failed" << std::endl;
    return EXIT_FAILURE;
  }
  /// [Orient then reconstruct]
  std::cout << "Reconstructed a mesh of " << mesh.number_of_vertices() << " vertices and " << mesh.number_of_faces()
            << " faces" << std::endl;

  if (!CGAL::IO::write_polygon_mesh(output_fname, mesh, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Error: cannot write file " << output_fname << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "Wrote " << output_fname << std::endl;

  return EXIT_SUCCESS;
}
