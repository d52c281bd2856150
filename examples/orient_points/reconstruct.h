// SPDX-License-Identifier: GPL-3.0-or-later
// Surface reconstruction of the orient_points example: CGAL's Poisson
// reconstruction with the checks it lacks, trimming of the faces far from the
// points, and writing the mesh.

#ifndef ORIENT_POINTS_RECONSTRUCT_H
#define ORIENT_POINTS_RECONSTRUCT_H

#include "read_input.h" // Error, Kernel, Point, affine_dimension

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Random.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/poisson_surface_reconstruction.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace orient_points {

/// Fails unless `points` can go to Poisson: at least 10, around a volume
/// (CGAL's Poisson solver crashes on a flat point set).
inline void check_reconstructible(const std::vector<Point>& points, const std::string& which)
{
  if (points.size() < 10)
    throw Error("Poisson reconstruction needs at least 10 points, " + which + " has " +
                std::to_string(points.size()));
  if (internal::affine_dimension(points) < 3)
    throw Error(which + " is coplanar: Poisson reconstruction needs points around a volume");
}

/// CGAL::poisson_surface_reconstruction_delaunay() of CGAL 5.5, its
/// approximation distance `sm_distance` (times `spacing`) a parameter, plus
/// the check it lacks: when the surface mesher finds no facet, CGAL's
/// facets_in_complex_2_to_triangle_mesh() reads an empty set and crashes;
/// here the reconstruction fails instead. The mesher starts from random
/// points of CGAL's default generator, which is seeded by the clock: it is
/// seeded here, so that the same points give the same surface (the same
/// vertices and faces; the file may list the faces in another order).
template <typename PointRange, typename PointMap, typename NormalMap>
inline bool poisson_reconstruction(const PointRange& points, PointMap point_map, NormalMap normal_map,
                                   CGAL::Surface_mesh<Point>& mesh, double spacing, double sm_distance)
{
  typedef CGAL::Poisson_reconstruction_function<Kernel> Function;
  typedef CGAL::Surface_mesher::Surface_mesh_default_triangulation_3_generator<Kernel>::Type Triangulation;
  typedef CGAL::Surface_mesh_complex_2_in_triangulation_3<Triangulation> C2t3;
  typedef CGAL::Implicit_surface_3<Kernel, Function> Surface;
  const double sm_angle = 20., sm_radius = 30.; // CGAL's defaults

  Function function(points.begin(), points.end(), point_map, normal_map);
  if (!function.compute_implicit_function())
    return false;
  const Point inner_point = function.get_inner_point();
  const Kernel::Sphere_3 bounding_sphere = function.bounding_sphere();
  const double radius = std::sqrt(bounding_sphere.squared_radius());
  const double sm_sphere_radius = 5. * radius;
  const double sm_dichotomy_error = sm_distance * spacing / 1000.;
  const Surface surface(function, Kernel::Sphere_3(inner_point, sm_sphere_radius * sm_sphere_radius),
                        sm_dichotomy_error / sm_sphere_radius);
  const CGAL::Surface_mesh_default_criteria_3<Triangulation> criteria(sm_angle, sm_radius * spacing,
                                                                      sm_distance * spacing);
  Triangulation triangulation;
  C2t3 c2t3(triangulation);
  CGAL::get_default_random() = CGAL::Random(0);
  CGAL::make_surface_mesh(c2t3, surface, criteria, CGAL::Manifold_with_boundary_tag());
  if (triangulation.number_of_vertices() == 0 || c2t3.number_of_facets() == 0)
    return false;
  CGAL::facets_in_complex_2_to_triangle_mesh(c2t3, mesh);
  return true;
}

/// Keeps the faces of `mesh` whose centroid lies within `reach` of a point
/// of `points`: Poisson closes every surface, and where there are no points
/// (an open scan's far side, outliers) it balloons. The kept faces are
/// rebuilt into a manifold mesh (a vertex where two kept fans touch is
/// duplicated). Returns the number of faces removed and, in
/// `mean_distance`, the mean distance of the kept mesh's vertices to the points.
inline std::size_t trim_far_faces(CGAL::Surface_mesh<Point>& mesh, const std::vector<Point>& points, double reach,
                                  double& mean_distance)
{
  typedef CGAL::Search_traits_3<Kernel> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  Search::Tree tree(points.begin(), points.end());
  tree.build();
  const auto nearest_distance = [&tree](const Point& p) {
    Search search(tree, p, 1);
    return std::sqrt(search.begin()->second);
  };
  std::vector<Point> soup_points(mesh.points().begin(), mesh.points().end());
  std::vector<std::vector<std::size_t>> soup_faces;
  std::size_t removed = 0;
  for (const auto f : mesh.faces())
  {
    std::vector<std::size_t> face;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      face.push_back(std::size_t(v));
    if (reach > 0. &&
        nearest_distance(CGAL::centroid(soup_points[face[0]], soup_points[face[1]], soup_points[face[2]])) > reach)
      ++removed;
    else
      soup_faces.push_back(std::move(face));
  }
  if (removed > 0)
  {
    mesh.clear();
    CGAL::Polygon_mesh_processing::remove_isolated_points_in_polygon_soup(soup_points, soup_faces);
    CGAL::Polygon_mesh_processing::orient_polygon_soup(soup_points, soup_faces);
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup_points, soup_faces, mesh);
  }
  double sum = 0.;
  for (const auto v : mesh.vertices())
    sum += nearest_distance(mesh.point(v));
  mean_distance = mesh.number_of_vertices() > 0 ? sum / double(mesh.number_of_vertices()) : 0.;
  return removed;
}

template <typename Mesh>
inline void write_mesh(const std::string& path, const std::string& extension, const Mesh& mesh, bool ascii)
{
  std::ofstream os(path, std::ios::binary);
  bool ok = bool(os);
  if (ok)
  {
    if (extension == "off")
      ok = CGAL::IO::write_OFF(os, mesh, CGAL::parameters::stream_precision(17));
    else if (extension == "obj")
      ok = CGAL::IO::write_OBJ(os, mesh, CGAL::parameters::stream_precision(17));
    else
    {
      if (ascii)
        CGAL::IO::set_ascii_mode(os);
      else
        CGAL::IO::set_binary_mode(os);
      ok = CGAL::IO::write_PLY(os, mesh, CGAL::parameters::stream_precision(17));
    }
    os.close();
    ok = ok && bool(os);
  }
  if (!ok)
    throw Error("cannot write MESH: " + std::string(std::strerror(errno)));
}

} // namespace orient_points

#endif // ORIENT_POINTS_RECONSTRUCT_H
