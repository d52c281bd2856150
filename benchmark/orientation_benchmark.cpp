// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of CGAL::orient_by_contraction_visibility against CGAL::mst_orient_normals and, when
// Debian's python3-open3d is installed, Open3D's PointCloud.orient_normals_consistent_tangent_plane.
//
// Points are sampled on CGAL's meshes with their true normals, damaged (noise, uneven density,
// holes, sparsity, nearby sheets), given unoriented PCA or jet normals (k = 18), and the very same
// normals are oriented by every method. Reported: share of outward normals, share consistent up
// to one global sign, orientation time, peak memory, the distance to the true mesh of a Poisson
// reconstruction from each result, time and memory against the number of points, and pictures
// of a few cases.
//
// Isolation: each orientation (and each Poisson reconstruction) runs in a fresh process, this
// program re-executed as `orientation_benchmark --child TASK IN OUT`. The child reads its input,
// releases free heap pages (malloc_trim), resets its peak resident set size by writing "5" to
// /proc/self/clear_refs, reads VmRSS, runs the task alone, and reads VmHWM: memory = VmHWM - VmRSS
// (test/support/peak_memory.h), the extra resident memory of the task itself, measured in a
// process that ran nothing else.
// Open3D's child is `OPEN3D_PYTHON open3d_orient.py K IN OUT` instead: the script does the same
// steps in the Python process (malloc_trim through ctypes) once the input is loaded into an
// open3d PointCloud, so the interpreter, the open3d module and the input count no more than this
// program's own code and input do for the C++ methods; it answers in the same files.
// Times are wall-clock times of the call alone (every method may use the 2 cores).
// A child's address space is limited to the memory available when it starts (RLIMIT_AS), so a
// run too large for the machine is reported as failed instead of calling the OOM killer.
//
// Pictures: for a few cases, the unoriented normals and each method's oriented ones (the very
// normals scored in the tables) are written as PLY files into BENCHMARK_CASES_DIR and rendered
// by ORIENT_POINTS (`--normals input --method none --render`) into OUTPUT/images.
//
// Usage: orientation_benchmark [--quick] [--large] [--data DIR] [--output DIR]
//   --quick   a subset in a few minutes; prints Markdown tables on stdout; writes no file unless
//             --output is given, then only the pictures (into DIR/images)
//   (none)    everything; writes DIR/benchmark_results.md, PNG plots (gnuplot) and the pictures
//             into --output
//   --large   adds 10M points to the scale test
//   --data    folder holding meshes/*.off (default: CGAL_DATA_DIR of the build)
//   --output  folder for the results (default for the full run: the doc/ folder of the sources)

#include "ground_truth.h"
#include "orienters.h"
#include "peak_memory.h"

#include <CGAL/mst_orient_normals.h>
#include <CGAL/orient_by_contraction_visibility.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/poisson_surface_reconstruction.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/IO/write_ply_points.h>
#include <CGAL/Real_timer.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#ifndef CGAL_DATA_DIR
#define CGAL_DATA_DIR ""
#endif
#ifndef BENCHMARK_OUTPUT_DIR
#define BENCHMARK_OUTPUT_DIR "doc"
#endif
#ifndef BENCHMARK_CASES_DIR
#define BENCHMARK_CASES_DIR "benchmark_cases"
#endif
#ifndef ORIENT_POINTS
#define ORIENT_POINTS "orient_points"
#endif
#ifndef OPEN3D_PYTHON
#define OPEN3D_PYTHON "/usr/bin/python3"
#endif
#ifndef OPEN3D_SCRIPT
#define OPEN3D_SCRIPT "open3d_orient.py"
#endif

namespace gt = ground_truth;
using Point_3 = gt::Point_3;
using Vector_3 = gt::Vector_3;
using Mesh = gt::Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

const unsigned k_normals = 18;  // neighbours of the unoriented normal estimation and of MST

// ---------------------------------------------------------------------------------------------
// Child processes
// ---------------------------------------------------------------------------------------------

// Reads a "Name:   value kB" line of /proc/meminfo; -1 if absent.
long meminfo_kb(const char* name)
{
  std::ifstream in("/proc/meminfo");
  std::string line;
  const std::string key = std::string(name) + ":";
  while (std::getline(in, line))
    if (line.compare(0, key.size(), key) == 0) return std::atol(line.c_str() + key.size());
  return -1;
}

// Writes points and normals as: count, then x y z nx ny nz doubles per point.
bool write_input(const std::string& path, const std::vector<Point_3>& points, const std::vector<Vector_3>& normals)
{
  std::ofstream out(path, std::ios::binary);
  const std::uint64_t n = points.size();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  std::vector<double> buffer;
  buffer.reserve(6 * 65536);
  for (std::size_t i = 0; i < n; ++i) {
    const double v[6] = {points[i].x(), points[i].y(), points[i].z(), normals[i].x(), normals[i].y(), normals[i].z()};
    buffer.insert(buffer.end(), v, v + 6);
    if (buffer.size() == buffer.capacity() || i + 1 == n) {
      out.write(reinterpret_cast<const char*>(buffer.data()), std::streamsize(buffer.size() * sizeof(double)));
      buffer.clear();
    }
  }
  return bool(out);
}

using Entry = std::tuple<Point_3, Vector_3, std::size_t>;  // point, normal, input index
using Entry_point_map = CGAL::Nth_of_tuple_property_map<0, Entry>;
using Entry_normal_map = CGAL::Nth_of_tuple_property_map<1, Entry>;

// Reads the file of write_input() into entries indexed in input order.
bool read_input(const std::string& path, std::vector<Entry>& entries)
{
  std::ifstream in(path, std::ios::binary);
  std::uint64_t n = 0;
  if (!in.read(reinterpret_cast<char*>(&n), sizeof n)) return false;
  entries.resize(n);
  std::vector<double> v(6);
  for (std::size_t i = 0; i < n; ++i) {
    if (!in.read(reinterpret_cast<char*>(v.data()), 6 * sizeof(double))) return false;
    entries[i] = Entry(Point_3(v[0], v[1], v[2]), Vector_3(v[3], v[4], v[5]), i);
  }
  return true;
}

// When our orienter's stage observer saw a stage: seconds into the call, points it saw, name.
struct Stage_time {
  double seconds = 0.;
  std::size_t points = 0;
  std::string name;
};

// Body of `--child TASK IN OUT`. Writes OUT (text: seconds, memory kB, unoriented count, then
// for our orienter one line per stage: the seconds since the call began when the stage observer
// saw it, and its name) and, for orientations, OUT.signs (one signed char per input point: +1
// kept, -1 flipped, 0 not oriented); for "poisson", OUT.off. Tasks: "mst", "contraction_visibility"
// (its defaults), "contraction_visibility_all" (every point solved, no subset),
// "contraction_visibility_before" (the settings before the speed work: every system factorised by
// SimplicialLDLT, every view seeing every point), "poisson".
// Returns the exit code.
int child_main(const std::string& task, const std::string& in_path, const std::string& out_path)
{
  std::vector<Entry> entries;
  if (!read_input(in_path, entries)) { std::cerr << "child: cannot read " << in_path << std::endl; return 3; }
  std::vector<Vector_3> input_normals(entries.size());
  for (const Entry& e : entries) input_normals[std::get<2>(e)] = std::get<1>(e);

  const long base_kb = peak_memory::start();
  const auto np = CGAL::parameters::point_map(Entry_point_map()).normal_map(Entry_normal_map());

  CGAL::Real_timer timer;
  std::vector<Stage_time> stages;
  const CGAL::Orient_by_contraction_visibility::internal::Stage_observer observe(
      [&](const char* stage, const std::vector<Point_3>& points, const std::vector<Vector_3>&) {
        stages.push_back({timer.time(), points.size(), stage});
      });
  const auto ours_np = CGAL::parameters::stage_observer(observe).point_map(Entry_point_map()).normal_map(Entry_normal_map());
  timer.start();
  std::vector<Entry>::iterator unoriented = entries.end();
  Mesh reconstruction;
  bool ok = true;
  if (task == "mst") {
    unoriented = CGAL::mst_orient_normals(entries, k_normals, np);
  } else if (task == "contraction_visibility") {
    unoriented = CGAL::orient_by_contraction_visibility(entries, ours_np);
  } else if (task == "contraction_visibility_all") {
    unoriented = CGAL::orient_by_contraction_visibility(
        entries, ours_np.maximum_number_of_solved_points(std::numeric_limits<std::size_t>::max()));
  } else if (task == "contraction_visibility_before") {
    CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> direct;
    unoriented = CGAL::orient_by_contraction_visibility(entries,
                                                        ours_np.sparse_linear_solver(direct).view_sample_share(1.));
  } else if (task == "poisson") {
    const double spacing = CGAL::compute_average_spacing<gt::Concurrency_tag>(entries, 6, np);
    ok = CGAL::poisson_surface_reconstruction_delaunay(entries.begin(), entries.end(), Entry_point_map(),
                                                       Entry_normal_map(), reconstruction, spacing);
  } else {
    std::cerr << "child: unknown task " << task << std::endl;
    return 2;
  }
  timer.stop();
  const long extra_kb = peak_memory::extra_kb(base_kb);

  std::ofstream out(out_path);
  out << timer.time() << ' ' << extra_kb << ' ' << (entries.end() - unoriented) << '\n';
  for (const Stage_time& stage : stages) out << stage.seconds << ' ' << stage.points << ' ' << stage.name << '\n';
  if (task == "poisson") {
    if (!ok || !CGAL::IO::write_polygon_mesh(out_path + ".off", reconstruction, CGAL::parameters::stream_precision(17)))
      return 4;
  } else {
    std::vector<signed char> signs(entries.size(), 0);
    for (auto it = entries.begin(); it != entries.end(); ++it) {
      const std::size_t i = std::get<2>(*it);
      signs[i] = it >= unoriented ? 0 : (std::get<1>(*it) * input_normals[i] < 0. ? -1 : 1);
    }
    std::ofstream s(out_path + ".signs", std::ios::binary);
    s.write(reinterpret_cast<const char*>(signs.data()), std::streamsize(signs.size()));
  }
  return out ? 0 : 4;
}

std::string g_temp_dir;  // private folder for the files exchanged with children

// What a child reports.
struct Child_result {
  bool ok = false;
  std::string error;
  double seconds = 0.;
  double memory_mb = 0.;
  std::size_t unoriented = 0;
  std::vector<Stage_time> stages;  // ours
  std::vector<Vector_3> normals;  // orientations: the oriented normals in input order
  Mesh mesh;                      // poisson: the reconstruction
};

// ": <last line>" of a child's message log that explains a failure (CGAL's "Explanation:" first), or "".
std::string last_message(const std::string& path)
{
  std::ifstream in(path);
  std::string line, last, explanation;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    last = line;
    if (line.compare(0, 12, "Explanation:") == 0) explanation = line.substr(12);
  }
  const std::string m = explanation.empty() ? last : explanation;
  return m.empty() ? "" : ": " + m.substr(m.find_first_not_of(' '), 80);
}

// Runs `this program --child task` (Open3D's script for "open3d") on points and normals; kills it
// after timeout seconds.
Child_result run_child(const std::string& task, const std::vector<Point_3>& points,
                       const std::vector<Vector_3>& normals, double timeout)
{
  Child_result r;
  static int counter = 0;
  const std::string in = g_temp_dir + "/in" + std::to_string(counter) + ".bin";
  const std::string out = g_temp_dir + "/out" + std::to_string(counter++) + ".txt";
  if (!write_input(in, points, normals)) { r.error = "cannot write " + in; return r; }
  // A child may not use more than the memory available now: a 10M-point run fails cleanly
  // (bad_alloc) instead of waking the OOM killer on a machine shared with others.
  const long available_kb = meminfo_kb("MemAvailable");
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0) { r.error = "fork failed"; return r; }
  if (pid == 0) {
    const int log = open((out + ".log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);  // child's messages
    if (log >= 0) dup2(log, 2);
    if (available_kb > 0) {
      const rlim_t limit = rlim_t(available_kb) * 1024 * 9 / 10 + (rlim_t(1) << 30);  // + 1 GB of address space
      const struct rlimit rl = {limit, limit};
      setrlimit(RLIMIT_AS, &rl);
    }
    if (task == "open3d")
      execl(OPEN3D_PYTHON, OPEN3D_PYTHON, OPEN3D_SCRIPT, std::to_string(k_normals).c_str(), in.c_str(), out.c_str(),
            static_cast<char*>(nullptr));
    else
      execl("/proc/self/exe", "orientation_benchmark", "--child", task.c_str(), in.c_str(), out.c_str(),
            static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  const auto start = std::chrono::steady_clock::now();
  bool killed = false;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout && !killed) {
      kill(pid, SIGKILL);
      killed = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::remove(in.c_str());
  if (killed) r.error = "timeout";
  else if (WIFSIGNALED(status)) r.error = "crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
  else if (WEXITSTATUS(status) != 0) r.error = "exit code " + std::to_string(WEXITSTATUS(status));
  if (!r.error.empty()) r.error += last_message(out + ".log");
  std::ifstream summary(out);
  double kb = 0.;
  if (r.error.empty() && !(summary >> r.seconds >> kb >> r.unoriented)) r.error = "no result";
  for (Stage_time stage; summary >> stage.seconds >> stage.points && std::getline(summary >> std::ws, stage.name);)
    r.stages.push_back(stage);
  r.memory_mb = kb / 1024.;
  if (r.error.empty() && task == "poisson") {
    if (!gt::load_mesh(out + ".off", r.mesh)) r.error = "empty reconstruction";
  } else if (r.error.empty()) {
    std::vector<signed char> signs(points.size());
    std::ifstream s(out + ".signs", std::ios::binary);
    if (!s.read(reinterpret_cast<char*>(signs.data()), std::streamsize(signs.size()))) r.error = "no signs";
    r.normals.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) r.normals[i] = signs[i] < 0 ? -normals[i] : normals[i];
  }
  std::remove(out.c_str());
  std::remove((out + ".off").c_str());
  std::remove((out + ".signs").c_str());
  std::remove((out + ".log").c_str());
  r.ok = r.error.empty();
  return r;
}

// ---------------------------------------------------------------------------------------------
// Models and cases
// ---------------------------------------------------------------------------------------------

// A mesh with its name and a few facts.
struct Model {
  std::string name;
  Mesh mesh;
  bool closed = false;
  std::size_t components = 0;
};

// Thin closed box 1 x 1 x thickness: two parallel sheets close together.
Mesh make_plate(double thickness)
{
  Mesh m;
  const double t = thickness;
  CGAL::make_hexahedron(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1, 1, 0), Point_3(0, 1, 0),
                        Point_3(0, 1, t), Point_3(0, 0, t), Point_3(1, 0, t), Point_3(1, 1, t), m);
  PMP::triangulate_faces(m);
  return m;
}

// Loads a model of the data folder (or builds "plate"); makes closed meshes outward oriented.
bool load_model(const std::string& data, const std::string& name, Model& model)
{
  model.name = name;
  if (name == "plate") model.mesh = make_plate(0.02);
  else if (!gt::load_mesh(data + "/meshes/" + name + ".off", model.mesh)) return false;
  model.closed = CGAL::is_closed(model.mesh);
  if (model.closed && !PMP::is_outward_oriented(model.mesh)) {
    std::cerr << "note: " << name << " is inward oriented; reversing it" << std::endl;
    PMP::reverse_face_orientations(model.mesh);
  }
  auto fcc = model.mesh.add_property_map<Mesh::Face_index, std::size_t>("f:cc").first;
  model.components = PMP::connected_components(model.mesh, fcc);
  model.mesh.remove_property_map(fcc);
  return true;
}

// One benchmark input: a damaged sample of a model.
struct Case {
  std::string model, defect;
  const Model* source = nullptr;
  gt::Sample sample;
  std::string name() const { return model + " " + defect; }
};

// Samples model with n points and applies defect ("clean", "noise X%", "non-uniform", "holes", "sparse").
Case make_case(const Model& model, const std::string& defect, std::size_t n, unsigned seed)
{
  Case c;
  c.model = model.name;
  c.defect = defect;
  c.source = &model;
  const std::size_t sparse_n = 3000;
  c.sample = gt::sample_mesh(model.mesh, defect == "sparse" ? sparse_n : n, seed);
  if (defect.compare(0, 6, "noise ") == 0) gt::add_fixed_distance_noise(c.sample, std::atof(defect.c_str() + 6) / 100., seed + 1);
  else if (defect == "non-uniform") gt::make_nonuniform(c.sample, seed + 1);
  else if (defect == "holes") gt::cut_holes(c.sample, 8, 0.04, seed + 1);
  return c;
}

// ---------------------------------------------------------------------------------------------
// Measures
// ---------------------------------------------------------------------------------------------

// Result of one orienter on one input.
struct Orientation {
  bool ok = false;
  std::string error;
  double outward = 0., consistent = 0., seconds = 0., memory_mb = 0.;
  std::size_t unoriented = 0;
  std::vector<Stage_time> stages;  // ours
  std::vector<Vector_3> normals;
};

// An orienter of the comparison: its child task (also the name of its pictures), its name in
// table columns and its full name.
struct Method {
  std::string task, label, title;
  double accuracy_timeout;  // seconds per accuracy case before the child is killed ("timeout")
  double scale_timeout;     // the same for a scale row
};

// MST and ours, at the indices below in every row; main appends Open3D when its module imports.
std::vector<Method> g_methods = {{"mst", "MST", "mst_orient_normals", 1800, 7200},
                                 {"contraction_visibility", "ours", "orient_by_contraction_visibility", 1800, 7200}};
// Open3D takes minutes on flat sheets (145 s on the 30K-point plate, 808 s at 50K, where the
// others take seconds): capped so that the full run stays near an hour.
const double open3d_accuracy_timeout = 60, open3d_scale_timeout = 600;
// Ours with every point solved (the paper's formulation, no subset), in the scale rows up to this size.
const Method g_all_solved = {"contraction_visibility_all", "ours, all solved",
                             "orient_by_contraction_visibility, every point solved", 1800, 7200};
const std::size_t all_solved_up_to = 1000000;
// Ours as it was before the iterative solver and the views' samples, beside ours on the PCA rows.
const Method g_before = {"contraction_visibility_before", "ours before",
                         "orient_by_contraction_visibility, direct solver, whole views", 1800, 7200};
const std::size_t mst_index = 0, ours_index = 1;

// Orients normals with method in a child process and scores the result.
Orientation orient(const Method& method, const gt::Sample& s, const std::vector<Vector_3>& normals, double timeout)
{
  Child_result r = run_child(method.task, s.points, normals, timeout);
  Orientation o;
  o.ok = r.ok;
  o.error = r.error;
  if (!r.ok) return o;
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
struct Distance {
  bool ok = false;
  std::string error;
  double to_truth = 0., from_truth = 0., mean = 0., seconds = 0.;
};

// Mean distance from points sampled on a to mesh b.
double mean_distance(const Mesh& a, const Mesh& b, std::size_t n)
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<gt::Epick, Primitive>>;
  Tree tree(faces(b).first, faces(b).second, b);
  tree.accelerate_distance_queries();
  const gt::Sample s = gt::sample_mesh(a, n, 7);
  double sum = 0.;
  for (const Point_3& p : s.points) sum += std::sqrt(tree.squared_distance(p));
  return s.points.empty() ? 0. : sum / double(s.points.size());
}

// Poisson reconstruction from points and normals in a child, then its distances to the true mesh.
Distance reconstruct(const gt::Sample& s, const std::vector<Vector_3>& normals, const Mesh& truth, double timeout)
{
  Distance d;
  Child_result r = run_child("poisson", s.points, normals, timeout);
  d.seconds = r.seconds;
  if (!r.ok) { d.error = r.error; return d; }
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

// ---------------------------------------------------------------------------------------------
// Formatting
// ---------------------------------------------------------------------------------------------

std::string fixed(double v, int digits)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// An error without its explanation (the part before ':'), for table cells.
std::string short_error(const std::string& e) { return e.substr(0, e.find(':')); }

std::string percent(const Orientation& o, double share) { return o.ok ? fixed(100. * share, 2) : "fail"; }

std::string seconds(const Orientation& o) { return o.ok ? fixed(o.seconds, o.seconds < 10 ? 2 : 1) : short_error(o.error); }

std::string megabytes(const Orientation& o) { return o.ok ? fixed(o.memory_mb, 0) : "-"; }

std::string distances(const Distance& d)
{
  if (!d.ok) return short_error(d.error) + " | | ";
  return fixed(d.to_truth, 2) + " | " + fixed(d.from_truth, 2) + " | " + fixed(d.mean, 3);
}

// Appends " (k unoriented)" when an orienter left points unoriented.
std::string unoriented_note(const Orientation& o)
{
  return o.ok && o.unoriented > 0 ? " (" + std::to_string(o.unoriented) + " unoriented)" : "";
}

// ---------------------------------------------------------------------------------------------
// Benchmarks
// ---------------------------------------------------------------------------------------------

struct Options {
  bool quick = false, large = false, output_given = false;
  std::string data = CGAL_DATA_DIR, output = BENCHMARK_OUTPUT_DIR;
};

// One accuracy row: a case, a normal estimator, every method's orientation.
struct Accuracy_row {
  std::string model, defect, estimator;
  std::size_t n = 0;
  double input_outward = 0.;         // outward share of the unoriented normals given to every method
  std::vector<Orientation> results;  // one per g_methods
  Orientation before;                // g_before; not ok (not run) but on PCA rows
};

// Our time over MST's in the same row, or "-".
std::string time_ratio(const Orientation& ours, const Orientation& mst)
{
  return ours.ok && mst.ok && mst.seconds > 0. ? fixed(ours.seconds / mst.seconds, 2) : "-";
}

// One Poisson row: distances of the reconstructions from the true normals and from each method's.
struct Poisson_row {
  std::string name;
  std::size_t n = 0;
  Distance truth;
  std::vector<Distance> results;  // one per g_methods
};

// One scale row.
struct Scale_row {
  std::size_t n = 0;
  double estimation_seconds = 0.;
  std::vector<Orientation> results;  // one per g_methods
  Orientation all_solved;            // g_all_solved; not ok (not run) above all_solved_up_to
  double agreement = 0.;             // share of points where ours and all_solved agree in sign
};

std::vector<Vector_3> estimate(const std::string& estimator, const std::vector<Point_3>& points)
{
  return estimator == "jet" ? gt::jet_normals(points, k_normals) : gt::pca_normals(points, k_normals);
}

bool contains(const std::vector<std::string>& list, const std::string& item)
{
  return std::find(list.begin(), list.end(), item) != list.end();
}

// "blade noise 1%" -> "blade_noise_1": a case name as a file name.
std::string file_name(const std::string& name)
{
  std::string f;
  for (const char ch : name)
    if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '.') f += ch;
    else if (!f.empty() && f.back() != '_') f += '_';
  while (!f.empty() && f.back() == '_') f.pop_back();
  return f;
}

// Writes points with normals as binary PLY, for orient_points.
bool write_ply(const std::string& path, const std::vector<Point_3>& points, const std::vector<Vector_3>& normals)
{
  using Pwn = std::pair<Point_3, Vector_3>;
  std::vector<Pwn> pwn(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) pwn[i] = Pwn(points[i], normals[i]);
  return CGAL::IO::write_PLY(path, pwn, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Pwn>())
                                            .normal_map(CGAL::Second_of_pair_property_map<Pwn>()));
}

// A case to picture: orient_points' --size, and a picture per view: file name suffix and --view
// direction ("": orient_points' automatic view).
struct Picture_case {
  std::string name, size;
  std::vector<std::pair<std::string, std::string>> views;
};

// Pictures of case c: its unoriented normals and each method's oriented ones, the very normals
// scored in row. They are written as PLY files into BENCHMARK_CASES_DIR (to render them again)
// and rendered by orient_points into output_dir/images/benchmark_<case>_<method><view>.png.
// Returns their Markdown, links relative to output_dir; ok becomes false if a picture failed.
std::string render_case(const Case& c, const Picture_case& how, const Accuracy_row& row,
                        const std::vector<Vector_3>& input, const std::string& output_dir, bool& ok)
{
  struct Picture {
    std::string name, caption;
    const std::vector<Vector_3>* normals;  // nullptr: the method failed, nothing to draw
  };
  std::vector<Picture> pictures = {
      {"unoriented", "unoriented " + row.estimator + " normals: " + fixed(100. * row.input_outward, 2) + " % outward",
       &input}};
  for (std::size_t m = 0; m < g_methods.size(); ++m) {
    const Orientation& o = row.results[m];
    pictures.push_back({g_methods[m].task,
                        g_methods[m].title + ": " +
                            (o.ok ? fixed(100. * o.outward, 2) + " % outward" + unoriented_note(o)
                                  : "failed (" + short_error(o.error) + ")"),
                        o.ok ? &o.normals : nullptr});
  }
  const std::string stem = "benchmark_" + file_name(c.name()), rendered = g_temp_dir + "/rendered.ply";
  std::string images = "|", alignment = "|", captions = "|";
  for (const Picture& p : pictures) {
    const std::string ply = std::string(BENCHMARK_CASES_DIR) + "/" + stem + "_" + p.name + ".ply";
    std::string cell;
    if (p.normals && !write_ply(ply, c.sample.points, *p.normals)) {
      std::cerr << "orientation_benchmark: error: cannot write " << ply << std::endl;
      ok = false;
    } else if (p.normals) {
      for (const auto& [suffix, direction] : how.views) {
        const std::string png = "images/" + stem + "_" + p.name + suffix + ".png";
        const std::string command = "'" ORIENT_POINTS "' '" + ply + "' -o '" + rendered +
                                    "' --normals input --method none --quiet --size " + how.size +
                                    (direction.empty() ? "" : " --view " + direction) + " --render '" +
                                    output_dir + "/" + png + "'";
        if (std::system(command.c_str()) == 0) {
          cell += " ![" + c.name() + ", " + p.name + suffix + "](" + png + ")";
        } else {
          std::cerr << "orientation_benchmark: error: cannot render " << ply << " into " << output_dir << "/"
                    << png << std::endl;
          ok = false;
        }
        std::remove(rendered.c_str());
      }
    }
    images += cell + " |";
    alignment += ":---:|";
    captions += " " + p.caption + " |";
  }
  return "**" + c.name() + "** (" + row.estimator + " normals, " + std::to_string(row.n) + " points)\n\n" + images +
         "\n" + alignment + "\n" + captions + "\n";
}

// Scores every method on every case with every estimator. With the first estimator, reconstructs
// the cases named in poisson_cases and, unless output_dir is empty, renders those named in
// picture_cases into it, appending their Markdown to pictures_md. False if a picture failed.
bool run_accuracy(const std::vector<Case>& cases, const std::vector<std::string>& estimators,
                  const std::vector<std::string>& poisson_cases, const std::vector<Picture_case>& picture_cases,
                  const std::string& output_dir, std::vector<Accuracy_row>& rows, std::vector<Poisson_row>& poisson,
                  std::string& pictures_md)
{
  bool pictures_ok = true;
  std::size_t done = 0;
  for (const Case& c : cases) {
    for (const std::string& estimator : estimators) {
      ++done;
      Accuracy_row row;
      row.model = c.model;
      row.defect = c.defect;
      row.estimator = estimator;
      row.n = c.sample.points.size();
      const std::vector<Vector_3> normals = estimate(estimator, c.sample.points);
      row.input_outward = gt::outward_share(normals, c.sample.true_normals);
      for (const Method& m : g_methods) row.results.push_back(orient(m, c.sample, normals, m.accuracy_timeout));
      if (estimator == "PCA") row.before = orient(g_before, c.sample, normals, g_before.accuracy_timeout);
      else row.before.error = "not run";
      std::cerr << "[" << done << "/" << cases.size() * estimators.size() << "] " << c.name() << " " << estimator
                << " n=" << row.n << ":";
      for (std::size_t m = 0; m < g_methods.size(); ++m) {
        const Orientation& o = row.results[m];
        std::cerr << (m == 0 ? " " : ", ") << g_methods[m].label << " " << percent(o, o.outward) << " % in "
                  << seconds(o) << " s";
      }
      if (row.before.ok)
        std::cerr << ", " << g_before.label << " " << percent(row.before, row.before.outward) << " % in "
                  << seconds(row.before) << " s";
      std::cerr << std::endl;
      for (std::size_t m = 0; m < g_methods.size(); ++m)
        if (!row.results[m].ok) std::cerr << "    " << g_methods[m].label << " failed: " << row.results[m].error << std::endl;
      const bool first = estimator == estimators.front();
      if (first && contains(poisson_cases, c.name())) {
        Poisson_row p;
        p.name = c.name() + " " + estimator;
        p.n = row.n;
        p.truth = reconstruct(c.sample, c.sample.true_normals, c.source->mesh, 900);
        for (const Orientation& o : row.results) {
          Distance d;
          if (o.ok) d = reconstruct(c.sample, o.normals, c.source->mesh, 900);
          else d.error = "no normals";
          p.results.push_back(d);
        }
        const auto mean = [](const Distance& d) { return d.ok ? fixed(d.mean, 3) : d.error; };
        double reconstruction_seconds = p.truth.seconds;
        std::cerr << "    Poisson mean distance (% diag): truth " << mean(p.truth);
        for (std::size_t m = 0; m < g_methods.size(); ++m) {
          std::cerr << ", " << g_methods[m].label << " " << mean(p.results[m]);
          reconstruction_seconds += p.results[m].seconds;
        }
        std::cerr << " (reconstructions " << fixed(reconstruction_seconds, 1) << " s)" << std::endl;
        poisson.push_back(std::move(p));
      }
      const auto pictured = std::find_if(picture_cases.begin(), picture_cases.end(),
                                         [&](const Picture_case& p) { return p.name == c.name(); });
      if (first && !output_dir.empty() && pictured != picture_cases.end())
        pictures_md += "\n" + render_case(c, *pictured, row, normals, output_dir, pictures_ok);
      for (Orientation& o : row.results) {
        o.normals.clear();
        o.normals.shrink_to_fit();
      }
      row.before.normals.clear();
      rows.push_back(std::move(row));
    }
  }
  return pictures_ok;
}

// Time and memory of every method on one model at several sizes (PCA normals, clean).
std::vector<Scale_row> run_scale(const Model& model, const std::vector<std::size_t>& sizes)
{
  std::vector<Scale_row> rows;
  for (std::size_t n : sizes) {
    Scale_row row;
    row.n = n;
    const gt::Sample s = gt::sample_mesh(model.mesh, n, 11);
    CGAL::Real_timer timer;
    timer.start();
    const std::vector<Vector_3> normals = gt::pca_normals(s.points, k_normals);
    timer.stop();
    row.estimation_seconds = timer.time();
    std::cerr << "[scale] " << model.name << " n=" << n << ":";
    for (const Method& m : g_methods) {
      row.results.push_back(orient(m, s, normals, m.scale_timeout));
      const Orientation& o = row.results.back();
      std::cerr << " " << m.label << " " << seconds(o) << " s " << megabytes(o) << " MB " << percent(o, o.outward) << " %";
    }
    if (n <= all_solved_up_to) {
      row.all_solved = orient(g_all_solved, s, normals, g_all_solved.scale_timeout);
      const Orientation &all = row.all_solved, &ours = row.results[ours_index];
      if (all.ok && ours.ok) row.agreement = 1. - double(orienters::sign_differences(all.normals, ours.normals)) / double(n);
      std::cerr << " " << g_all_solved.label << " " << seconds(all) << " s " << megabytes(all) << " MB "
                << percent(all, all.outward) << " %";
    } else {
      row.all_solved.error = "not run";
    }
    std::cerr << std::endl;
    for (Orientation& o : row.results) {
      o.normals.clear();
      o.normals.shrink_to_fit();
    }
    row.all_solved.normals.clear();
    rows.push_back(std::move(row));
  }
  return rows;
}

// Column headers: for each method, its label before each of the given headers.
std::string method_columns(const std::vector<std::string>& headers)
{
  std::string t;
  for (const Method& m : g_methods)
    for (const std::string& h : headers) t += " " + m.label + " " + h + " |";
  return t;
}

// The Markdown alignment row of a table with left columns then right-aligned numeric ones.
std::string rule(std::size_t left, std::size_t right)
{
  std::string t = "|";
  for (std::size_t i = 0; i < left; ++i) t += "---|";
  for (std::size_t i = 0; i < right; ++i) t += "---:|";
  return t + "\n";
}

std::string accuracy_table(const std::vector<Accuracy_row>& rows, bool full)
{
  std::ostringstream t;
  if (full) {
    t << "| case | normals | n | input outward % |"
      << method_columns({"outward %", "consistent %", "s", "MB"}) << " ours s / MST s | " << g_before.label
      << " outward % | " << g_before.label << " s |\n" << rule(2, 5 + 4 * g_methods.size());
    for (const auto& r : rows) {
      t << "| " << r.model << " " << r.defect << " | " << r.estimator << " | " << r.n << " | "
        << fixed(100. * r.input_outward, 2) << " |";
      for (const Orientation& o : r.results)
        t << " " << percent(o, o.outward) << unoriented_note(o) << " | " << percent(o, o.consistent) << " | "
          << seconds(o) << " | " << megabytes(o) << " |";
      t << " " << time_ratio(r.results[ours_index], r.results[mst_index]) << " | "
        << (r.before.ok ? percent(r.before, r.before.outward) : "-") << " | " << (r.before.ok ? seconds(r.before) : "-")
        << " |\n";
    }
  } else {
    t << "| case | n |" << method_columns({"outward %", "consistent %", "s"}) << " ours s / MST s | "
      << g_before.label << " outward % | " << g_before.label << " s |\n" << rule(1, 4 + 3 * g_methods.size());
    for (const auto& r : rows) {
      t << "| " << r.model << " " << r.defect << " " << r.estimator << " | " << r.n << " |";
      for (const Orientation& o : r.results)
        t << " " << percent(o, o.outward) << unoriented_note(o) << " | " << percent(o, o.consistent) << " | "
          << seconds(o) << " |";
      t << " " << time_ratio(r.results[ours_index], r.results[mst_index]) << " | "
        << (r.before.ok ? percent(r.before, r.before.outward) : "-") << " | " << (r.before.ok ? seconds(r.before) : "-")
        << " |\n";
    }
  }
  return t.str();
}

std::string poisson_table(const std::vector<Poisson_row>& rows)
{
  std::ostringstream t;
  t << "| case | n | true normals: rec→mesh | mesh→rec | mean |";
  for (const Method& m : g_methods) t << " " << m.label << ": rec→mesh | mesh→rec | mean |";
  t << "\n" << rule(1, 4 + 3 * g_methods.size());
  for (const auto& r : rows) {
    t << "| " << r.name << " | " << r.n << " | " << distances(r.truth) << " |";
    for (const Distance& d : r.results) t << " " << distances(d) << " |";
    t << "\n";
  }
  return t.str();
}

// Mean outward % over models for each defect and estimator.
std::string summary_table(const std::vector<Accuracy_row>& rows, const std::vector<std::string>& defects,
                          const std::vector<std::string>& estimators)
{
  std::ostringstream t;
  t << "| defect | normals | models |" << method_columns({"mean outward %", "worst %"}) << " "
    << g_before.label << " mean outward % | ours s / MST s: mean | worst |\n" << rule(2, 4 + 2 * g_methods.size());
  for (const std::string& d : defects)
    for (const std::string& e : estimators) {
      std::vector<double> sum(g_methods.size(), 0.), worst(g_methods.size(), 1.);
      double before_sum = 0., ratio_sum = 0., worst_ratio = 0.;
      std::size_t count = 0, before_count = 0, ratio_count = 0;
      for (const auto& r : rows)
        if (r.defect == d && r.estimator == e) {
          ++count;
          for (std::size_t m = 0; m < g_methods.size(); ++m) {
            const double share = r.results[m].ok ? r.results[m].outward : 0.;  // failure = 0 %
            sum[m] += share;
            worst[m] = std::min(worst[m], share);
          }
          if (r.before.error != "not run") {
            ++before_count;
            before_sum += r.before.ok ? r.before.outward : 0.;
          }
          const Orientation &ours = r.results[ours_index], &mst = r.results[mst_index];
          if (ours.ok && mst.ok && mst.seconds > 0.) {
            ++ratio_count;
            ratio_sum += ours.seconds / mst.seconds;
            worst_ratio = std::max(worst_ratio, ours.seconds / mst.seconds);
          }
        }
      if (count == 0) continue;
      t << "| " << d << " | " << e << " | " << count << " |";
      for (std::size_t m = 0; m < g_methods.size(); ++m)
        t << " " << fixed(100. * sum[m] / count, 2) << " | " << fixed(100. * worst[m], 2) << " |";
      t << " " << (before_count ? fixed(100. * before_sum / before_count, 2) : "-") << " | "
        << (ratio_count ? fixed(ratio_sum / ratio_count, 2) : "-") << " | "
        << (ratio_count ? fixed(worst_ratio, 2) : "-") << " |\n";
    }
  return t.str();
}

// Rows where our outward share is more than 0.5 points below MST's (or ours failed), as a Markdown list.
std::string below_mst(const std::vector<Accuracy_row>& rows)
{
  std::ostringstream t;
  for (const auto& r : rows) {
    const Orientation &mst = r.results[mst_index], &ours = r.results[ours_index];
    if (mst.ok && (!ours.ok || ours.outward < mst.outward - 0.005))
      t << "- " << r.model << " " << r.defect << " " << r.estimator << ": ours "
        << (ours.ok ? fixed(100. * ours.outward, 2) + " %" : ours.error) << ", MST " << fixed(100. * mst.outward, 2)
        << " %\n";
  }
  const std::string list = t.str();
  return list.empty() ? "none\n" : list;
}

// Cases of at least min_points points where ours took longer than MST, as a Markdown list.
std::string slower_than_mst(const std::vector<Accuracy_row>& rows, std::size_t min_points)
{
  std::ostringstream t;
  std::size_t cases = 0, slower = 0;
  for (const auto& r : rows) {
    const Orientation &mst = r.results[mst_index], &ours = r.results[ours_index];
    if (r.n < min_points || !mst.ok) continue;
    ++cases;
    if (!ours.ok || ours.seconds > mst.seconds) {
      ++slower;
      t << "- " << r.model << " " << r.defect << " " << r.estimator << ": " << seconds(ours) << " s, MST "
        << seconds(mst) << " s (" << time_ratio(ours, mst) << "x)\n";
    }
  }
  return std::to_string(slower) + " of " + std::to_string(cases) + " cases:\n\n" + t.str();
}

std::string scale_table(const std::vector<Scale_row>& rows)
{
  std::ostringstream t;
  t << "| n | PCA normals s |" << method_columns({"s", "MB", "outward %"}) << "\n"
    << rule(0, 2 + 3 * g_methods.size());
  for (const auto& r : rows) {
    t << "| " << r.n << " | " << fixed(r.estimation_seconds, 2) << " |";
    for (const Orientation& o : r.results)
      t << " " << seconds(o) << " | " << megabytes(o) << " | " << percent(o, o.outward) << " |";
    t << "\n";
  }
  return t.str();
}

// Seconds from stage `from` to stage `to` as the stage observer saw them; "" is the start of the
// call as `from` and its end as `to`.
std::string stage_interval(const Orientation& o, const std::string& from, const std::string& to)
{
  const auto at = [&](const std::string& name, double call_boundary) {
    if (name.empty()) return call_boundary;
    for (const Stage_time& s : o.stages)
      if (s.name == name) return s.seconds;
    return std::numeric_limits<double>::quiet_NaN();
  };
  const double begin = at(from, 0.), end = at(to, o.seconds);
  return o.ok && !std::isnan(begin) && !std::isnan(end) ? fixed(end - begin, 2) : "-";
}

std::size_t solved_points(const Orientation& o)
{
  for (const Stage_time& s : o.stages)
    if (s.name == "solved") return s.points;
  return 0;
}

std::string microseconds_per_point(const Orientation& o, std::size_t n)
{
  return o.ok ? fixed(1e6 * o.seconds / double(n), 2) : "-";
}

// Our orienter's time per stage, with and without a solved subset, beside MST's total.
std::string stage_table(const std::vector<Scale_row>& rows)
{
  const Orientation* none = nullptr;
  std::ostringstream t;
  t << "| n | run | solved points | prepare | neighbours + contraction | visibility votes | smoothings | "
       "carrying signs | writing | total s | µs / point | MST s | MST µs / point | time / MST | memory / MST | "
       "outward % | agreement with all solved % |\n"
    << rule(2, 15);
  for (const auto& r : rows) {
    const Orientation& mst = r.results[mst_index];
    for (const Orientation* o : {&r.results[ours_index], r.all_solved.ok ? &r.all_solved : none}) {
      if (!o) continue;
      const bool ratios = o->ok && mst.ok && mst.seconds > 0. && mst.memory_mb > 0.;
      t << "| " << r.n << " | " << (o == &r.all_solved ? g_all_solved.label : std::string("ours")) << " | "
        << solved_points(*o) << " | " << stage_interval(*o, "", "input") << " | "
        << stage_interval(*o, "input", "contracted") << " | " << stage_interval(*o, "contracted", "voted") << " | "
        << stage_interval(*o, "voted", "solved") << " | " << stage_interval(*o, "solved", "output") << " | "
        << stage_interval(*o, "output", "") << " | " << seconds(*o) << " | " << microseconds_per_point(*o, r.n)
        << " | " << seconds(mst) << " | " << microseconds_per_point(mst, r.n) << " | "
        << (ratios ? fixed(o->seconds / mst.seconds, 2) : "-") << " | "
        << (ratios ? fixed(o->memory_mb / mst.memory_mb, 2) : "-") << " | " << percent(*o, o->outward) << " | "
        << (o == &r.all_solved ? "" : r.all_solved.ok ? fixed(100. * r.agreement, 2) : "-") << " |\n";
    }
  }
  return t.str();
}

// Writes data files and runs gnuplot for the two figures; false if gnuplot failed or is missing.
bool plot(const std::string& dir, const std::vector<Accuracy_row>& rows, const std::vector<std::string>& noise_models,
          const std::vector<Scale_row>& scale, const std::string& scale_model)
{
  const auto value = [](const Orientation& o, double v) { return o.ok ? v : NAN; };
  // accuracy against noise: one block per model, columns noise %, then each method's outward %
  const std::string noise_dat = g_temp_dir + "/noise.dat";
  {
    std::ofstream d(noise_dat);
    for (const std::string& m : noise_models) {
      d << "\"" << m << "\"\n";
      for (const std::string level : {"clean", "noise 0.5%", "noise 1%", "noise 3%"})
        for (const auto& r : rows)
          if (r.model == m && r.defect == level && r.estimator == "PCA") {
            d << (level == "clean" ? 0. : std::atof(level.c_str() + 6));
            for (const Orientation& o : r.results) d << ' ' << value(o, 100. * o.outward);
            d << '\n';
          }
      d << "\n\n";
    }
  }
  // time against noise: columns noise %, each method's mean seconds over the models, then ours before
  const std::string time_dat = g_temp_dir + "/time_noise.dat";
  {
    std::ofstream d(time_dat);
    for (const std::string level : {"clean", "noise 0.5%", "noise 1%", "noise 3%"}) {
      std::vector<double> sum(g_methods.size() + 1, 0.);
      std::vector<std::size_t> count(g_methods.size() + 1, 0);
      for (const auto& r : rows)
        if (r.defect == level && r.estimator == "PCA")
          for (std::size_t m = 0; m <= g_methods.size(); ++m) {
            const Orientation& o = m < g_methods.size() ? r.results[m] : r.before;
            if (o.ok) {
              sum[m] += o.seconds;
              ++count[m];
            }
          }
      d << (level == "clean" ? 0. : std::atof(level.c_str() + 6));
      for (std::size_t m = 0; m <= g_methods.size(); ++m) d << ' ' << (count[m] ? sum[m] / double(count[m]) : NAN);
      d << '\n';
    }
  }
  // cost against size: columns n, each method's seconds, each method's MB
  const std::string scale_dat = g_temp_dir + "/scale.dat";
  {
    std::ofstream d(scale_dat);
    for (const auto& r : scale) {
      d << r.n;
      for (const Orientation& o : r.results) d << ' ' << value(o, o.seconds);
      for (const Orientation& o : r.results) d << ' ' << value(o, o.memory_mb);
      d << '\n';
    }
  }
  const std::size_t methods = g_methods.size();
  // gnuplot plot command: one line per method, its column first_column + method index
  const auto lines = [&](std::size_t first_column) {
    std::string p = "plot '" + scale_dat + "'";
    for (std::size_t m = 0; m < methods; ++m)
      p += (m == 0 ? "" : ", ''") + std::string(" using 1:") + std::to_string(first_column + m) +
           " with linespoints title '" + g_methods[m].title + "'";
    return p + "\n";
  };
  const std::string script = g_temp_dir + "/plots.gp";
  {
    std::ofstream g(script);
    g << "set terminal pngcairo size " << 600 * methods << ",500 font ',10' noenhanced\n"
      << "set output '" << dir << "/benchmark_accuracy_noise.png'\n"
      << "set multiplot layout 1," << methods << " title 'Share of outward normals against noise (PCA normals, k = 18)'\n"
      << "set xlabel 'noise: displacement in % of the bounding-box diagonal'\nset ylabel 'outward %'\n"
      << "set yrange [0:100]\nset xrange [-0.1:3.1]\nset grid\nset key bottom left\n";
    for (std::size_t m = 0; m < methods; ++m)
      g << "set title '" << g_methods[m].title << "'\n"
        << "plot for [i=0:" << noise_models.size() - 1 << "] '" << noise_dat << "' index i using 1:" << 2 + m
        << " with linespoints title columnheader(1)\n";
    g << "unset multiplot\n"
      << "set terminal pngcairo size 800,500 font ',10' noenhanced\n"
      << "set output '" << dir << "/benchmark_time_noise.png'\n"
      << "set title 'Orientation time against noise: mean over " << noise_models.size()
      << " models, PCA normals (k = 18)'\n"
      << "set xlabel 'noise: displacement in % of the bounding-box diagonal'\nset ylabel 'seconds'\n"
      << "set logscale y\nset yrange [*:*]\nset xrange [-0.1:3.1]\nset grid\nset key top left\n"
      << "plot '" << time_dat << "'";
    for (std::size_t m = 0; m <= methods; ++m)
      g << (m == 0 ? "" : ", ''") << " using 1:" << 2 + m << " with linespoints title '"
        << (m < methods ? g_methods[m].title : g_before.title) << "'";
    g << "\nunset logscale y\n"
      << "set terminal pngcairo size 1200,500 font ',10' noenhanced\n"
      << "set output '" << dir << "/benchmark_scale.png'\n"
      << "set multiplot layout 1,2 title 'Cost against size (" << scale_model << ", PCA normals)'\n"
      << "set logscale xy\nset xrange [*:*]\nset yrange [*:*]\nset grid\nset key top left\nset xlabel 'points'\n"
      << "set title 'orientation time'\nset ylabel 'seconds'\n" << lines(2)
      << "set title 'peak memory (extra resident set)'\nset ylabel 'MB'\n" << lines(2 + methods)
      << "unset multiplot\n";
  }
  return std::system(("gnuplot '" + script + "'").c_str()) == 0;
}

// Open3D's version if OPEN3D_PYTHON imports open3d, else "".
std::string open3d_version()
{
  FILE* pipe = popen("'" OPEN3D_PYTHON "' -c 'import open3d; print(open3d.__version__)' 2>/dev/null", "r");
  if (!pipe) return "";
  char buffer[64] = "";
  const bool read = std::fgets(buffer, sizeof buffer, pipe) != nullptr;
  std::string version = pclose(pipe) == 0 && read ? buffer : "";
  while (!version.empty() && std::isspace(static_cast<unsigned char>(version.back()))) version.pop_back();
  return version;
}

// A one-line error and a non-zero exit.
[[noreturn]] void fail(const std::string& message)
{
  std::cerr << "orientation_benchmark: error: " << message << std::endl;
  std::exit(2);
}

bool is_directory(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string today()
{
  char buffer[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d", std::localtime(&t));
  return buffer;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc == 5 && std::string(argv[1]) == "--child") return child_main(argv[2], argv[3], argv[4]);

  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") opt.quick = true;
    else if (a == "--large") opt.large = true;
    else if (a == "--data" && i + 1 < argc) opt.data = argv[++i];
    else if (a == "--output" && i + 1 < argc) {
      opt.output = argv[++i];
      opt.output_given = true;
    } else if (a == "--help" || a == "-h") {
      std::cout << "usage: orientation_benchmark [--quick] [--large] [--data DIR] [--output DIR]\n";
      return 0;
    } else fail("bad option '" + a + "' (usage: orientation_benchmark [--quick] [--large] [--data DIR] [--output DIR])");
  }
  if (opt.data.empty()) fail("no data folder: pass --data DIR (CGAL's data, holding meshes/)");
  if (!is_directory(opt.data + "/meshes")) fail("no meshes/ folder in data folder '" + opt.data + "'");
  const bool pictures = !opt.quick || opt.output_given;  // --quick writes files only when asked to
  if (pictures) {
    if (!is_directory(opt.output)) fail("output folder '" + opt.output + "' does not exist");
    for (const std::string& dir : {opt.output + "/images", std::string(BENCHMARK_CASES_DIR)})
      if (!is_directory(dir) && mkdir(dir.c_str(), 0777) != 0) fail("cannot create folder '" + dir + "'");
  }

  char temp[] = "/tmp/orientation_benchmark.XXXXXX";
  if (!mkdtemp(temp)) fail("cannot create a temporary folder in /tmp");
  g_temp_dir = temp;

  const std::string open3d = open3d_version();
  if (!open3d.empty())
    g_methods.push_back({"open3d", "Open3D", "Open3D orient_normals_consistent_tangent_plane", open3d_accuracy_timeout,
                         open3d_scale_timeout});
  const std::string open3d_note =
      open3d.empty() ? "Open3D was not installed (`" OPEN3D_PYTHON " -c \"import open3d\"` failed; Debian: "
                       "python3-open3d): no Open3D column.\n"
                     : "Open3D " + open3d + ": `PointCloud.orient_normals_consistent_tangent_plane(" +
                           std::to_string(k_normals) + ")` run by benchmark/open3d_orient.py, stopped after " +
                           fixed(open3d_accuracy_timeout, 0) + " s per accuracy case (\"timeout\").\n";
  std::cerr << open3d_note;

  // Models: closed and open, thin parts (blade), several components (blobby_3cc), nearby sheets (plate).
  const std::vector<std::string> model_names =
      opt.quick ? std::vector<std::string>{"bunny00", "blade", "man", "blobby_3cc", "plate"}
                : std::vector<std::string>{"bunny00", "armadillo", "blade", "man", "lion", "dino",
                                           "elephant", "blobby_3cc", "plate"};
  std::map<std::string, Model> models;
  std::ostringstream models_table;
  models_table << "| model | triangles | closed | components |\n|---|---:|---|---:|\n";
  for (const std::string& name : model_names) {
    if (!load_model(opt.data, name, models[name])) fail("cannot read mesh '" + opt.data + "/meshes/" + name + ".off'");
    const Model& m = models[name];
    std::cerr << "model " << name << ": " << num_faces(m.mesh) << " triangles, " << (m.closed ? "closed" : "open")
              << ", " << m.components << " component(s)" << std::endl;
    models_table << "| " << name << " | " << num_faces(m.mesh) << " | " << (m.closed ? "yes" : "no") << " | "
                 << m.components << " |\n";
  }

  const std::size_t n = opt.quick ? 30000 : 50000;
  std::vector<std::string> defects = {"clean", "noise 0.5%", "noise 1%", "noise 3%", "non-uniform", "holes", "sparse"};
  std::vector<Case> cases;
  unsigned seed = 1;
  for (const std::string& name : model_names) {
    seed += 10;
    if (opt.quick) {
      for (const std::string& d : {"clean", "noise 1%"}) cases.push_back(make_case(models[name], d, n, seed));
      if (name == "bunny00")
        for (const std::string& d : {"non-uniform", "holes", "sparse"}) cases.push_back(make_case(models[name], d, n, seed));
    } else {
      for (const std::string& d : defects) cases.push_back(make_case(models[name], d, n, seed));
    }
  }
  const std::vector<std::string> estimators = opt.quick ? std::vector<std::string>{"PCA"}
                                                        : std::vector<std::string>{"PCA", "jet"};
  std::vector<std::string> poisson_cases;
  if (opt.quick) poisson_cases = {"bunny00 clean", "blade noise 1%"};
  else
    for (const std::string& name : model_names)
      for (const std::string& d : {"clean", "noise 1%"}) poisson_cases.push_back(name + " " + d);
  // Every method right; MST right on one side of the thin blade only (seen from behind), and the
  // blade under noise. The blade, long along y and thin along z, is shown from both sides.
  const std::vector<std::pair<std::string, std::string>> both_sides = {{"_front", "0.3,0,1"}, {"_back", "-0.3,0,-1"}};
  const std::vector<Picture_case> picture_cases = {
      {"bunny00 clean", "400x400", {{"", ""}}},
      {"blade clean", "120x500", both_sides},
      {"blade noise 1%", "120x500", both_sides}};

  CGAL::Real_timer total;
  total.start();
  std::vector<Accuracy_row> accuracy;
  std::vector<Poisson_row> poisson;
  std::string pictures_md;
  int status = 0;
  if (!run_accuracy(cases, estimators, poisson_cases, picture_cases, pictures ? opt.output : std::string(), accuracy,
                    poisson, pictures_md))
    status = 1;

  const std::string scale_model = "armadillo";
  Model scale_source;
  if (!load_model(opt.data, scale_model, scale_source)) fail("cannot read mesh '" + scale_model + "'");
  std::vector<std::size_t> sizes = opt.quick ? std::vector<std::size_t>{10000, 100000}
                                             : std::vector<std::size_t>{10000, 100000, 1000000};
  if (opt.large) sizes.push_back(10000000);
  const std::vector<Scale_row> scale = run_scale(scale_source, sizes);
  total.stop();

  const std::string accuracy_md = accuracy_table(accuracy, !opt.quick);
  const std::string poisson_md = poisson_table(poisson);
  const std::string scale_md = scale_table(scale);
  const std::string stage_md = stage_table(scale);
  const std::string models_md = models_table.str();
  const std::string pictures_legend =
      "The very normals scored above, rendered by `orient_points --normals input --method none --render`: "
      "orange where the normal points towards the eye, black where it points away, so outward normals show "
      "orange and flipped ones black. The blade, a thin shell, is shown from its front and from its back.\n";
  std::cerr << "cases where ours is more than 0.5 points below MST:\n" << below_mst(accuracy)
            << "cases of at least 10000 points where ours took longer than MST: " << slower_than_mst(accuracy, 10000);
  if (opt.quick) {
    std::cout << open3d_note << "\n## Orientation (" << n << " points unless sparse, PCA normals k = " << k_normals
              << ")\n\n" << summary_table(accuracy, defects, estimators) << "\n" << accuracy_md
              << "\n## Poisson reconstruction: distance to the true mesh, % of its bbox diagonal\n\n" << poisson_md
              << "\n## Scale (" << scale_model << ", clean)\n\n" << scale_md << "\n" << stage_md;
    if (pictures) std::cout << "\n## Pictures (in " << opt.output << ")\n\n" << pictures_legend << pictures_md;
  } else {
    const std::string md_path = opt.output + "/benchmark_results.md";
    std::ofstream md(md_path);
    md << "# Benchmark: orient_by_contraction_visibility against mst_orient_normals"
       << (open3d.empty() ? "" : " and Open3D") << "\n\n"
       << "Generated by `build/bin/orientation_benchmark`" << (opt.large ? " --large" : "") << " on " << today()
       << " (" << std::thread::hardware_concurrency() << " hardware threads), in " << fixed(total.time() / 60., 1)
       << " min.\n\n"
       << "Points are sampled uniformly by area on CGAL's meshes (data/meshes) with the face normal as truth; "
       << "`plate` is a closed 1 x 1 x 0.02 box (two sheets 0.02 apart). Defects: fixed-distance noise (every "
       << "point moved by exactly that share of the bounding-box diagonal in a random direction, paper Fig. 6), "
       << "non-uniform density (a point kept with probability 0.02 + 0.98 t^2 along x), 8 holes of radius 4 % of "
       << "the diagonal, sparse (3000 points). All orienters get the very same unoriented normals (PCA or jet, "
       << "k = " << k_normals << "); `mst_orient_normals` uses k = " << k_normals
       << ", `orient_by_contraction_visibility` its defaults. " << open3d_note << "\n"
       << "Outward %: share of normals with n . n_true > 0. Consistent %: the same up to one global sign. "
       << "Input outward %: the same for the unoriented normals given to all (what doing nothing scores). "
       << "\"k unoriented\": points an orienter reported as not oriented (their normals are left as given). "
       << "Time: wall-clock time of the orientation call alone. Memory: extra peak resident memory of the call, "
       << "measured in a fresh process per call (VmHWM after the call minus VmRSS before it, the peak reset "
       << "through /proc/self/clear_refs), so no orienter sees another's memory; Open3D's Python process "
       << "measures itself the same way once its input is loaded, so neither the interpreter nor the open3d "
       << "module count. A process may use at "
       << "most the memory available when it starts (RLIMIT_AS): beyond, the run is reported as failed.\n\n"
       << "## Models\n\n" << models_md
       << "\n## Summary: mean over models\n\n"
       << "A failed or timed-out run counts as 0 % outward in the mean and the worst case (the tables below "
       << "say which runs failed).\n\n" << summary_table(accuracy, defects, estimators)
       << "\n\"" << g_before.label << "\": " << g_before.title << " (`sparse_linear_solver` "
       << "`Eigen::SimplicialLDLT`, `view_sample_share(1)`), the defaults before the speed work, run on the PCA "
       << "rows. \"ours s / MST s\": our time over mst_orient_normals' in the same row.\n"
       << "\nCases where orient_by_contraction_visibility is more than 0.5 points below mst_orient_normals:\n\n" << below_mst(accuracy)
       << "\nCases of at least 10,000 points where orient_by_contraction_visibility took longer than "
       << "mst_orient_normals: " << slower_than_mst(accuracy, 10000)
       << "\n## Orientation accuracy\n\n" << accuracy_md
       << "\n![accuracy against noise](benchmark_accuracy_noise.png)\n\n"
       << "![time against noise](benchmark_time_noise.png)\n\n"
       << "## What flipped normals cost: Poisson reconstruction\n\n"
       << "`poisson_surface_reconstruction_delaunay` (default parameters, spacing = average spacing over 6 "
       << "neighbours) from the true normals and from each orienter's normals (PCA). Distances in % of the true "
       << "mesh's bounding-box diagonal: approximate Hausdorff distance from the reconstruction to the mesh and "
       << "from the mesh to the reconstruction (`PMP::approximate_Hausdorff_distance`, 20000 random points), and "
       << "the mean of both mean point-to-surface distances. Open meshes (blade, blobby_3cc) cost even true "
       << "normals some distance: Poisson closes them.\n\n"
       << poisson_md << "\n## Scale\n\n" << scale_model << ", clean samples, PCA normals (k = " << k_normals
       << ").\n\n" << scale_md << "\n![time and memory against size](benchmark_scale.png)\n\n"
       << "### Time per stage of orient_by_contraction_visibility\n\n"
       << "Seconds between the calls of its `stage_observer` in the same runs: prepare (reading the range, "
       << "merging duplicates, the normalized frame, choosing the solved subset), neighbours + contraction "
       << "(kNN, eq. 3, the Laplacian's symbolic analysis, the contraction's solve), visibility votes "
       << "(hidden point removal from 14 viewpoints, each on its sample of the points), smoothings (eq. 4 and 5 for each confidence scale), "
       << "carrying signs (every point not solved, one kNN query each), writing (normals back into the range). "
       << "\"" << g_all_solved.label << "\": the same input with `maximum_number_of_solved_points` unlimited "
       << "(the paper's formulation), up to " << all_solved_up_to << " points; agreement: share of points "
       << "oriented alike by both runs. Ratios: ours over mst_orient_normals in the same row.\n\n"
       << stage_md
       << "\n## Pictures\n\n" << pictures_legend << pictures_md;
    if (!md) fail("cannot write " + md_path);
    std::cerr << "wrote " << md_path << std::endl;
    std::vector<std::string> noise_models(model_names.begin(), model_names.end());
    if (!plot(opt.output, accuracy, noise_models, scale, scale_model)) {
      std::cerr << "orientation_benchmark: error: gnuplot failed or is missing (apt-get install gnuplot-nox)" << std::endl;
      status = 1;
    } else {
      std::cerr << "wrote " << opt.output << "/benchmark_accuracy_noise.png, benchmark_time_noise.png and benchmark_scale.png"
                << std::endl;
    }
  }
  std::remove((g_temp_dir + "/noise.dat").c_str());
  std::remove((g_temp_dir + "/scale.dat").c_str());
  std::remove((g_temp_dir + "/time_noise.dat").c_str());
  std::remove((g_temp_dir + "/plots.gp").c_str());
  rmdir(g_temp_dir.c_str());
  return status;
}
