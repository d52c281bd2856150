// SPDX-License-Identifier: GPL-3.0-or-later
// Test checker of the *_example programs: reads what an example wrote and
// checks it. Prints one line; exit status 0 when every check holds.
//
//   examples_check points FILE COUNT [--min-outward F] [--min-up U] [--confidence VOTED]
//     FILE (any format CGAL::IO::read_point_set reads) holds COUNT points
//     with finite coordinates and unit normals; at least a fraction F
//     (default 0: not checked) of the normals point away from the centre of
//     the bounding box, at least a fraction U (default 0) of them up (z > 0).
//     With --confidence, FILE has the int property
//     "confidence" and exactly VOTED points have a non-zero one.
//   examples_check mesh MESH POINTS [--faces N] [--min-faces N] [--max-distance D]
//     MESH is a valid closed triangle mesh, outward oriented, with exactly N
//     (or at least N, default 100) faces; every vertex lies within D
//     (default 0.05) times the bounding-box diagonal of POINTS from the
//     nearest point of POINTS (spurious sheets of a badly oriented
//     reconstruction lie far from the points).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Point_set_3<Point, Vector> Point_set;
typedef CGAL::Surface_mesh<Point> Mesh;

namespace {

int fail(const std::string& what)
{
  std::cout << "FAIL: " << what << std::endl;
  return 1;
}

bool finite(const Point& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

double diagonal(const CGAL::Bbox_3& b)
{
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

int check_points(int argc, char** argv)
{
  if (argc < 4)
    return fail("usage: points FILE COUNT [--min-outward F] [--min-up U] [--confidence VOTED]");
  const std::string file = argv[2];
  const long count = std::atol(argv[3]);
  double min_outward = 0., min_up = 0.;
  long voted_expected = -1;
  for (int i = 4; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--min-outward" && i + 1 < argc)
      min_outward = std::atof(argv[++i]);
    else if (a == "--min-up" && i + 1 < argc)
      min_up = std::atof(argv[++i]);
    else if (a == "--confidence" && i + 1 < argc)
      voted_expected = std::atol(argv[++i]);
    else
      return fail("unknown argument " + a);
  }
  Point_set points;
  if (!CGAL::IO::read_point_set(file, points))
    return fail("cannot read " + file);
  if (long(points.size()) != count)
    return fail(file + " has " + std::to_string(points.size()) + " points, expected " + std::to_string(count));
  if (!points.has_normal_map())
    return fail(file + " has no normals");
  CGAL::Bbox_3 box;
  for (Point_set::Index i : points)
  {
    if (!finite(points.point(i)))
      return fail("a point with non-finite coordinates");
    box += points.point(i).bbox();
  }
  const Point centre((box.xmin() + box.xmax()) / 2, (box.ymin() + box.ymax()) / 2, (box.zmin() + box.zmax()) / 2);
  std::size_t outward = 0, up = 0;
  for (Point_set::Index i : points)
  {
    const Vector& n = points.normal(i);
    if (!(std::abs(n.squared_length() - 1.) < 1e-6))
      return fail("a normal of squared length " + std::to_string(n.squared_length()));
    outward += n * (points.point(i) - centre) > 0. ? 1 : 0;
    up += n.z() > 0. ? 1 : 0;
  }
  const double outward_share = points.empty() ? 1. : double(outward) / double(points.size());
  if (outward_share < min_outward)
    return fail("outward share " + std::to_string(outward_share) + " below " + std::to_string(min_outward));
  const double up_share = points.empty() ? 1. : double(up) / double(points.size());
  if (up_share < min_up)
    return fail("share of normals up " + std::to_string(up_share) + " below " + std::to_string(min_up));
  std::string votes;
  if (voted_expected >= 0)
  {
    Point_set::Property_map<int> confidence;
    bool found;
    std::tie(confidence, found) = points.property_map<int>("confidence");
    if (!found)
      return fail(file + " has no int property 'confidence'");
    long voted = 0;
    for (Point_set::Index i : points)
      voted += confidence[i] != 0 ? 1 : 0;
    if (voted != voted_expected)
      return fail(std::to_string(voted) + " non-zero votes, the example said " + std::to_string(voted_expected));
    votes = ", " + std::to_string(voted) + " non-zero votes";
  }
  std::cout << "OK: " << points.size() << " points, unit normals, outward " << outward_share << votes << std::endl;
  return 0;
}

int check_mesh(int argc, char** argv)
{
  if (argc < 4)
    return fail("usage: mesh MESH POINTS [--faces N] [--min-faces N] [--max-distance D]");
  const std::string file = argv[2], points_file = argv[3];
  long faces = -1, min_faces = 100;
  double max_distance = 0.05;
  for (int i = 4; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--faces" && i + 1 < argc)
      faces = std::atol(argv[++i]);
    else if (a == "--min-faces" && i + 1 < argc)
      min_faces = std::atol(argv[++i]);
    else if (a == "--max-distance" && i + 1 < argc)
      max_distance = std::atof(argv[++i]);
    else
      return fail("unknown argument " + a);
  }
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(file, mesh) || mesh.is_empty())
    return fail("cannot read " + file);
  if (!mesh.is_valid(false) || !CGAL::is_triangle_mesh(mesh) || !CGAL::is_closed(mesh))
    return fail(file + " is not a valid closed triangle mesh");
  const long f = long(mesh.number_of_faces());
  if (faces >= 0 ? f != faces : f < min_faces)
    return fail(file + " has " + std::to_string(f) + " faces");
  if (!CGAL::Polygon_mesh_processing::is_outward_oriented(mesh))
    return fail(file + " is oriented inwards");

  Point_set points;
  if (!CGAL::IO::read_point_set(points_file, points) || points.empty())
    return fail("cannot read " + points_file);
  typedef CGAL::Search_traits_3<K> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  Search::Tree tree(points.points().begin(), points.points().end());
  CGAL::Bbox_3 box;
  for (const Point& p : points.points())
    box += p.bbox();
  double farthest = 0.;
  for (Mesh::Vertex_index v : mesh.vertices())
  {
    Search search(tree, mesh.point(v), 1);
    farthest = (std::max)(farthest, std::sqrt(search.begin()->second));
  }
  const double relative = farthest / diagonal(box);
  if (relative > max_distance)
    return fail("a vertex lies " + std::to_string(relative) + " diagonals from the points, more than " +
                std::to_string(max_distance));
  std::cout << "OK: closed, outward, " << f << " faces, farthest vertex " << relative << " diagonals from the points"
            << std::endl;
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "points")
    return check_points(argc, argv);
  if (mode == "mesh")
    return check_mesh(argc, argv);
  return fail("usage: examples_check points|mesh ...");
}
