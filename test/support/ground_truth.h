// SPDX-License-Identifier: GPL-3.0-or-later
// Ground truth for tests and benchmarks: points sampled on a mesh with the
// normal of the face they lie on, defects to apply to them (noise, uneven
// density, holes, sparsity), unoriented normal estimation and scores.
// Everything random takes a seed and is reproducible (std::mt19937).

#ifndef ORIENTATION_TEST_SUPPORT_GROUND_TRUTH_H
#define ORIENTATION_TEST_SUPPORT_GROUND_TRUTH_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/bounding_box.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace ground_truth {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Epick::Point_3;
using Vector_3 = Epick::Vector_3;
using Mesh = CGAL::Surface_mesh<Point_3>;

#ifdef CGAL_LINKED_WITH_TBB
using Concurrency_tag = CGAL::Parallel_tag;
#else
using Concurrency_tag = CGAL::Sequential_tag;
#endif

/// Points with their true outward unit normals, index by index.
struct Sample
{
  std::vector<Point_3> points;
  std::vector<Vector_3> true_normals;
};

/// Reads a polygon mesh (OFF, PLY, STL, OBJ...) and triangulates it; false on failure or empty mesh.
inline bool load_mesh(const std::string& path, Mesh& mesh)
{
  mesh.clear();
  if (!CGAL::IO::read_polygon_mesh(path, mesh) || num_faces(mesh) == 0)
    return false;
  if (!CGAL::is_triangle_mesh(mesh) && !CGAL::Polygon_mesh_processing::triangulate_faces(mesh))
    return false;
  return true;
}

/// Diagonal length of the bounding box of points.
inline double bbox_diagonal(const std::vector<Point_3>& points)
{
  if (points.empty())
    return 0.;
  const CGAL::Bbox_3 b = CGAL::bbox_3(points.begin(), points.end());
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

/// n points uniformly distributed by area on the triangles of mesh; true normal = face unit normal.
inline Sample sample_mesh(const Mesh& mesh, std::size_t n, unsigned seed)
{
  std::vector<Mesh::Face_index> faces;
  std::vector<double> cumulative; // cumulative face areas
  double total = 0.;
  for (Mesh::Face_index f : mesh.faces())
  {
    const auto h = mesh.halfedge(f);
    const double area = std::sqrt(CGAL::squared_area(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                                                     mesh.point(mesh.target(mesh.next(h)))));
    if (!(area > 0.))
      continue; // degenerate faces have no normal
    total += area;
    faces.push_back(f);
    cumulative.push_back(total);
  }
  Sample s;
  if (faces.empty())
    return s;
  std::vector<Vector_3> face_normal(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i)
    face_normal[i] = CGAL::Polygon_mesh_processing::compute_face_normal(faces[i], mesh);

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0., 1.);
  s.points.reserve(n);
  s.true_normals.reserve(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    const std::size_t i = std::min<std::size_t>(
      std::upper_bound(cumulative.begin(), cumulative.end(), u01(rng) * total) - cumulative.begin(),
      faces.size() - 1);
    const auto h = mesh.halfedge(faces[i]);
    const Point_3& a = mesh.point(mesh.source(h));
    const Point_3& b = mesh.point(mesh.target(h));
    const Point_3& c = mesh.point(mesh.target(mesh.next(h)));
    const double r1 = std::sqrt(u01(rng)), r2 = u01(rng); // uniform on the triangle
    s.points.push_back(a + r1 * (1. - r2) * (b - a) + r1 * r2 * (c - a));
    s.true_normals.push_back(face_normal[i]);
  }
  return s;
}

/// Moves every point by exactly fraction * bbox diagonal in a uniformly random direction (paper Fig. 6).
inline void add_fixed_distance_noise(Sample& s, double fraction_of_bbox_diagonal, unsigned seed)
{
  const double d = fraction_of_bbox_diagonal * bbox_diagonal(s.points);
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0., 1.);
  for (Point_3& p : s.points)
  {
    Vector_3 dir(g(rng), g(rng), g(rng));
    const double len = std::sqrt(dir.squared_length());
    if (!(len > 1e-12))
      dir = Vector_3(1, 0, 0);
    else
      dir = dir / len;
    p = p + d * dir;
  }
}

/// Keeps the points i for which keep[i] is true, in order.
inline void filter(Sample& s, const std::vector<bool>& keep)
{
  std::size_t j = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (keep[i])
    {
      s.points[j] = s.points[i];
      s.true_normals[j] = s.true_normals[i];
      ++j;
    }
  s.points.resize(j);
  s.true_normals.resize(j);
}

/// Strongly varying density: keeps a point with probability 0.02 + 0.98 t^2, t in [0,1] along x.
inline void make_nonuniform(Sample& s, unsigned seed)
{
  if (s.points.empty())
    return;
  const CGAL::Bbox_3 b = CGAL::bbox_3(s.points.begin(), s.points.end());
  const double w = std::max(b.xmax() - b.xmin(), 1e-300);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0., 1.);
  std::vector<bool> keep(s.points.size());
  for (std::size_t i = 0; i < s.points.size(); ++i)
  {
    const double t = (s.points[i].x() - b.xmin()) / w;
    keep[i] = u01(rng) < 0.02 + 0.98 * t * t;
  }
  filter(s, keep);
}

/// Removes every point within radius_fraction * bbox diagonal of one of count random sample points.
inline void cut_holes(Sample& s, std::size_t count, double radius_fraction, unsigned seed)
{
  if (s.points.empty())
    return;
  const double r2 = CGAL::square(radius_fraction * bbox_diagonal(s.points));
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, s.points.size() - 1);
  std::vector<Point_3> centres;
  for (std::size_t c = 0; c < count; ++c)
    centres.push_back(s.points[pick(rng)]);
  std::vector<bool> keep(s.points.size(), true);
  for (std::size_t i = 0; i < s.points.size(); ++i)
    for (const Point_3& c : centres)
      if (CGAL::squared_distance(s.points[i], c) < r2)
      {
        keep[i] = false;
        break;
      }
  filter(s, keep);
}

/// Keeps n points chosen at random (all if n >= size), in their original order.
inline void subsample(Sample& s, std::size_t n, unsigned seed)
{
  if (n >= s.points.size())
    return;
  std::vector<std::size_t> idx(s.points.size());
  for (std::size_t i = 0; i < idx.size(); ++i)
    idx[i] = i;
  std::mt19937 rng(seed);
  for (std::size_t i = 0; i < n; ++i) // partial Fisher-Yates
    std::swap(idx[i], idx[std::uniform_int_distribution<std::size_t>(i, idx.size() - 1)(rng)]);
  std::vector<bool> keep(s.points.size(), false);
  for (std::size_t i = 0; i < n; ++i)
    keep[idx[i]] = true;
  filter(s, keep);
}

namespace internal {
using Point_with_normal = std::pair<Point_3, Vector_3>;

/// Runs an unoriented normal estimator on points and returns the normals in point order.
template <typename Estimate>
std::vector<Vector_3> estimate(const std::vector<Point_3>& points, Estimate estimate_normals)
{
  std::vector<Point_with_normal> pwn(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    pwn[i].first = points[i];
  estimate_normals(pwn, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                          .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()));
  std::vector<Vector_3> normals(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    normals[i] = pwn[i].second;
  return normals;
}
} // namespace internal

/// Unoriented unit normals by CGAL::pca_estimate_normals over k neighbours, in point order.
inline std::vector<Vector_3> pca_normals(const std::vector<Point_3>& points, unsigned k)
{
  return internal::estimate(
    points, [k](auto& pwn, const auto& np) { CGAL::pca_estimate_normals<Concurrency_tag>(pwn, k, np); });
}

/// Unoriented unit normals by CGAL::jet_estimate_normals over k neighbours, in point order.
inline std::vector<Vector_3> jet_normals(const std::vector<Point_3>& points, unsigned k)
{
  return internal::estimate(
    points, [k](auto& pwn, const auto& np) { CGAL::jet_estimate_normals<Concurrency_tag>(pwn, k, np); });
}

/// Share of i with normals[i] . true_normals[i] > 0 (0 for empty input).
inline double outward_share(const std::vector<Vector_3>& normals, const std::vector<Vector_3>& true_normals)
{
  const std::size_t n = std::min(normals.size(), true_normals.size());
  if (n == 0)
    return 0.;
  std::size_t good = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (normals[i] * true_normals[i] > 0.)
      ++good;
  return double(good) / double(n);
}

/// Share of agreement up to one global sign: max(outward, inward) share (a zero dot product counts for neither).
inline double consistent_share(const std::vector<Vector_3>& normals, const std::vector<Vector_3>& true_normals)
{
  const std::size_t n = std::min(normals.size(), true_normals.size());
  if (n == 0)
    return 0.;
  std::size_t pos = 0, neg = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double d = normals[i] * true_normals[i];
    if (d > 0.)
      ++pos;
    else if (d < 0.)
      ++neg;
  }
  return double(std::max(pos, neg)) / double(n);
}

} // namespace ground_truth

#endif // ORIENTATION_TEST_SUPPORT_GROUND_TRUTH_H
