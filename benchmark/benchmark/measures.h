// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The methods compared and what is measured of them: an orientation's accuracy (outward and
// consistent shares), time, memory and stages; a Poisson reconstruction's distances to the true
// mesh; and the rows of the accuracy, Poisson and scale tables that collect them.

#ifndef ORIENTATION_BENCHMARK_MEASURES_H
#define ORIENTATION_BENCHMARK_MEASURES_H

#include "child_process.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/distance.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace benchmark {

// An orienter of the comparison: its child task (also the name of its pictures), its name in
// table columns and its full name.
struct Method
{
  std::string task, label, title;
  double accuracy_timeout; // seconds per accuracy case before the child is killed ("timeout")
  double scale_timeout;    // the same for a scale row
};

// MST and ours, at these indices of Context::methods.
const std::size_t mst_index = 0, ours_index = 1;
inline std::vector<Method> compared_methods()
{
  return {{"mst", "MST", "mst_orient_normals", 1800, 7200},
          {"contraction_visibility", "ours", "orient_by_contraction_visibility", 1800, 7200}};
}
// Open3D takes minutes on flat sheets (145 s on the 30K-point plate, 808 s at 50K, where the
// others take seconds): capped so that the full run stays near an hour.
const double open3d_accuracy_timeout = 60, open3d_scale_timeout = 600;
// Open3D, compared when its module imports (see open3d_version()).
inline Method open3d_method()
{
  return {"open3d", "Open3D", "Open3D orient_normals_consistent_tangent_plane", open3d_accuracy_timeout,
          open3d_scale_timeout};
}
// Ours with every point solved (the paper's formulation, no subset), in the scale rows up to this size.
inline const Method all_solved_method = {"contraction_visibility_all", "ours, all solved",
                                         "orient_by_contraction_visibility, every point solved", 1800, 7200};
const std::size_t all_solved_up_to = 1000000;
// Ours as it was before the iterative solver and the views' samples, beside ours on the PCA rows.
inline const Method before_method = {"contraction_visibility_before", "ours before",
                                     "orient_by_contraction_visibility, direct solver, whole views", 1800, 7200};

// Open3D's version if OPEN3D_PYTHON imports open3d, else "".
inline std::string open3d_version()
{
  FILE* pipe = popen("'" OPEN3D_PYTHON "' -c 'import open3d; print(open3d.__version__)' 2>/dev/null", "r");
  if (!pipe)
    return "";
  char buffer[64] = "";
  const bool read = std::fgets(buffer, sizeof buffer, pipe) != nullptr;
  std::string version = pclose(pipe) == 0 && read ? buffer : "";
  while (!version.empty() && std::isspace(static_cast<unsigned char>(version.back())))
    version.pop_back();
  return version;
}

// What the runs share: the children's exchange folder and the methods of every row.
struct Context
{
  Exchange exchange;
  std::vector<Method> methods = compared_methods(); // main appends Open3D when its module imports
};

// Result of one orienter on one input.
struct Orientation
{
  bool ok = false;
  std::string error;
  double outward = 0., consistent = 0., seconds = 0., memory_mb = 0.;
  std::size_t unoriented = 0;
  std::vector<Stage_time> stages; // ours
  std::vector<Vector_3> normals;
};

// Orients normals with method in a child process and scores the result.
inline Orientation orient(Exchange& exchange, const Method& method, const gt::Sample& s,
                          const std::vector<Vector_3>& normals, double timeout)
{
  Child_result r = run_child(exchange, method.task, s.points, normals, timeout);
  Orientation o;
  o.ok = r.ok;
  o.error = r.error;
  if (!r.ok)
    return o;
  o.seconds = r.seconds;
  o.memory_mb = r.memory_mb;
  o.unoriented = r.unoriented;
  o.stages = r.stages;
  o.outward = gt::outward_share(r.normals, s.true_normals);
  o.consistent = gt::consistent_share(r.normals, s.true_normals);
  o.normals = std::move(r.normals);
  return o;
}

// Distance of a reconstruction to the true mesh, in % of the bbox diagonal of the true mesh.
struct Distance
{
  bool ok = false;
  std::string error;
  double to_truth = 0., from_truth = 0., mean = 0., seconds = 0.;
};

// Mean distance from points sampled on a to mesh b.
inline double mean_distance(const Mesh& a, const Mesh& b, std::size_t n)
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<gt::Epick, Primitive>>;
  Tree tree(faces(b).first, faces(b).second, b);
  tree.accelerate_distance_queries();
  const gt::Sample s = gt::sample_mesh(a, n, 7);
  double sum = 0.;
  for (const Point_3& p : s.points)
    sum += std::sqrt(tree.squared_distance(p));
  return s.points.empty() ? 0. : sum / double(s.points.size());
}

// Poisson reconstruction from points and normals in a child, then its distances to the true mesh.
inline Distance reconstruct(Exchange& exchange, const gt::Sample& s, const std::vector<Vector_3>& normals,
                            const Mesh& truth, double timeout)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  Distance d;
  Child_result r = run_child(exchange, "poisson", s.points, normals, timeout);
  d.seconds = r.seconds;
  if (!r.ok)
  {
    d.error = r.error;
    return d;
  }
  std::vector<Point_3> vertices(truth.points().begin(), truth.points().end());
  const double scale = 100. / gt::bbox_diagonal(vertices);
  const std::size_t samples = 20000;
  const auto np = CGAL::parameters::use_random_uniform_sampling(true).number_of_points_on_faces(samples);
  d.to_truth = scale * PMP::approximate_Hausdorff_distance<gt::Concurrency_tag>(r.mesh, truth, np);
  d.from_truth = scale * PMP::approximate_Hausdorff_distance<gt::Concurrency_tag>(truth, r.mesh, np);
  d.mean = scale * 0.5 * (mean_distance(r.mesh, truth, samples) + mean_distance(truth, r.mesh, samples));
  d.ok = true;
  return d;
}

// Unoriented normals by the named estimator ("PCA" or "jet").
inline std::vector<Vector_3> estimate(const std::string& estimator, const std::vector<Point_3>& points)
{
  return estimator == "jet" ? gt::jet_normals(points, k_normals) : gt::pca_normals(points, k_normals);
}

// One accuracy row: a case, a normal estimator, every method's orientation.
struct Accuracy_row
{
  std::string model, defect, estimator;
  std::size_t n = 0;
  double input_outward = 0.;        // outward share of the unoriented normals given to every method
  std::vector<Orientation> results; // one per Context::methods
  Orientation before;               // before_method; not ok (not run) but on PCA rows
  std::vector<double> time_ratios;  // ours s / MST s of each timing pair, the scored runs' first
};

// Cases of at least this many points time MST and ours in this many pairs (MST, ours, MST, ours, ...),
// the scored runs the first. In the full run of 2026-12-23 a single pair was 5 % off the median of
// three on an average case and 79 % on the worst; drift between whole runs is not removed.
const std::size_t paired_timing_from = 10000, timing_pairs = 3;

// The median of a row's time ratios, or a negative value without any.
inline double median_time_ratio(const Accuracy_row& row)
{
  std::vector<double> r = row.time_ratios;
  if (r.empty())
    return -1.;
  std::sort(r.begin(), r.end());
  return r.size() % 2 ? r[r.size() / 2] : 0.5 * (r[r.size() / 2 - 1] + r[r.size() / 2]);
}

// One Poisson row: distances of the reconstructions from the true normals and from each method's.
struct Poisson_row
{
  std::string name;
  std::size_t n = 0;
  Distance truth;
  std::vector<Distance> results; // one per Context::methods
};

// One scale row.
struct Scale_row
{
  std::size_t n = 0;
  double estimation_seconds = 0.;
  std::vector<Orientation> results; // one per Context::methods
  Orientation all_solved;           // all_solved_method; not ok (not run) above all_solved_up_to
  double agreement = 0.;            // share of points where ours and all_solved agree in sign
};

} // namespace benchmark

#endif // ORIENTATION_BENCHMARK_MEASURES_H
