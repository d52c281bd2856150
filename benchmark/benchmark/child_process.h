// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Each orientation (and each Poisson reconstruction) of the benchmark runs in a fresh process,
// this program re-executed as `orientation_benchmark --child TASK IN OUT` (Open3D's as
// `OPEN3D_PYTHON open3d_orient.py K IN OUT`), so that its time and peak memory are its own.
// The parent writes IN, the child answers in OUT, OUT.signs or OUT.off and OUT.log.

#ifndef ORIENTATION_BENCHMARK_CHILD_PROCESS_H
#define ORIENTATION_BENCHMARK_CHILD_PROCESS_H

#include "ground_truth.h"
#include "orienters.h"
#include "peak_memory.h"

#include <CGAL/mst_orient_normals.h>
#include <CGAL/orient_by_contraction_visibility.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/poisson_surface_reconstruction.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Real_timer.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#ifndef OPEN3D_PYTHON
#define OPEN3D_PYTHON "/usr/bin/python3"
#endif
#ifndef OPEN3D_SCRIPT
#define OPEN3D_SCRIPT "open3d_orient.py"
#endif

namespace benchmark {

namespace gt = ground_truth;
using Point_3 = gt::Point_3;
using Vector_3 = gt::Vector_3;
using Mesh = gt::Mesh;

const unsigned k_normals = 18; // neighbours of the unoriented normal estimation and of MST

// The private folder for the files exchanged with children, and how many exchanges it has seen
// (each gets its own file names).
struct Exchange
{
  std::string folder;
  std::size_t count = 0;
};

// Writes points and normals as: count, then x y z nx ny nz doubles per point.
inline bool write_input(const std::string& path, const std::vector<Point_3>& points,
                        const std::vector<Vector_3>& normals)
{
  std::ofstream out(path, std::ios::binary);
  const std::uint64_t n = points.size();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  std::vector<double> buffer;
  buffer.reserve(6 * 65536);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double v[6] = {points[i].x(),  points[i].y(),  points[i].z(),
                         normals[i].x(), normals[i].y(), normals[i].z()};
    buffer.insert(buffer.end(), v, v + 6);
    if (buffer.size() == buffer.capacity() || i + 1 == n)
    {
      out.write(reinterpret_cast<const char*>(buffer.data()), std::streamsize(buffer.size() * sizeof(double)));
      buffer.clear();
    }
  }
  return bool(out);
}

// Reads the file of write_input() into entries indexed in input order.
inline bool read_input(const std::string& path, std::vector<orienters::Indexed_point>& entries)
{
  std::ifstream in(path, std::ios::binary);
  std::uint64_t n = 0;
  if (!in.read(reinterpret_cast<char*>(&n), sizeof n))
    return false;
  entries.resize(n);
  std::vector<double> v(6);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!in.read(reinterpret_cast<char*>(v.data()), 6 * sizeof(double)))
      return false;
    entries[i] = orienters::Indexed_point(Point_3(v[0], v[1], v[2]), Vector_3(v[3], v[4], v[5]), i);
  }
  return true;
}

// When our orienter's stage observer saw a stage: seconds into the call, points it saw, name.
struct Stage_time
{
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
// The orienters are called here directly, not through orienters.h, whose copies of the input
// would count in the time and memory measured. Returns the exit code.
inline int child_main(const std::string& task, const std::string& in_path, const std::string& out_path)
{
  using orienters::Indexed_point;
  using orienters::Point_map;
  using orienters::Normal_map;
  std::vector<Indexed_point> entries;
  if (!read_input(in_path, entries))
  {
    std::cerr << "child: cannot read " << in_path << std::endl;
    return 3;
  }
  std::vector<Vector_3> input_normals(entries.size());
  for (const Indexed_point& e : entries)
    input_normals[std::get<2>(e)] = std::get<1>(e);

  const long base_kb = peak_memory::start();
  const auto np = CGAL::parameters::point_map(Point_map()).normal_map(Normal_map());

  CGAL::Real_timer timer;
  std::vector<Stage_time> stages;
  const CGAL::Orient_by_contraction_visibility::internal::Stage_observer observe(
    [&](const char* stage, const std::vector<Point_3>& points, const std::vector<Vector_3>&) {
      stages.push_back({timer.time(), points.size(), stage});
    });
  const auto ours_np = CGAL::parameters::stage_observer(observe).point_map(Point_map()).normal_map(Normal_map());
  timer.start();
  std::vector<Indexed_point>::iterator unoriented = entries.end();
  Mesh reconstruction;
  bool ok = true;
  if (task == "mst")
  {
    unoriented = CGAL::mst_orient_normals(entries, k_normals, np);
  }
  else if (task == "contraction_visibility")
  {
    unoriented = CGAL::orient_by_contraction_visibility(entries, ours_np);
  }
  else if (task == "contraction_visibility_all")
  {
    unoriented = CGAL::orient_by_contraction_visibility(
      entries, ours_np.maximum_number_of_solved_points(std::numeric_limits<std::size_t>::max()));
  }
  else if (task == "contraction_visibility_before")
  {
    CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> direct;
    unoriented =
      CGAL::orient_by_contraction_visibility(entries, ours_np.sparse_linear_solver(direct).view_sample_share(1.));
  }
  else if (task == "poisson")
  {
    const double spacing = CGAL::compute_average_spacing<gt::Concurrency_tag>(entries, 6, np);
    ok = CGAL::poisson_surface_reconstruction_delaunay(entries.begin(), entries.end(), Point_map(), Normal_map(),
                                                       reconstruction, spacing);
  }
  else
  {
    std::cerr << "child: unknown task " << task << std::endl;
    return 2;
  }
  timer.stop();
  const long extra_kb = peak_memory::extra_kb(base_kb);

  std::ofstream out(out_path);
  out << timer.time() << ' ' << extra_kb << ' ' << (entries.end() - unoriented) << '\n';
  for (const Stage_time& stage : stages)
    out << stage.seconds << ' ' << stage.points << ' ' << stage.name << '\n';
  if (task == "poisson")
  {
    if (!ok ||
        !CGAL::IO::write_polygon_mesh(out_path + ".off", reconstruction, CGAL::parameters::stream_precision(17)))
      return 4;
  }
  else
  {
    std::vector<signed char> signs(entries.size(), 0);
    for (auto it = entries.begin(); it != entries.end(); ++it)
    {
      const std::size_t i = std::get<2>(*it);
      signs[i] = it >= unoriented ? 0 : (std::get<1>(*it) * input_normals[i] < 0. ? -1 : 1);
    }
    std::ofstream s(out_path + ".signs", std::ios::binary);
    s.write(reinterpret_cast<const char*>(signs.data()), std::streamsize(signs.size()));
  }
  return out ? 0 : 4;
}

// What a child reports.
struct Child_result
{
  bool ok = false;
  std::string error;
  double seconds = 0.;
  double memory_mb = 0.;
  std::size_t unoriented = 0;
  std::vector<Stage_time> stages; // ours
  std::vector<Vector_3> normals;  // orientations: the oriented normals in input order
  Mesh mesh;                      // poisson: the reconstruction
};

// ": <last line>" of a child's message log that explains a failure (CGAL's "Explanation:" first), or "".
inline std::string last_message(const std::string& path)
{
  std::ifstream in(path);
  std::string line, last, explanation;
  while (std::getline(in, line))
  {
    if (line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    last = line;
    if (line.compare(0, 12, "Explanation:") == 0)
      explanation = line.substr(12);
  }
  const std::string m = explanation.empty() ? last : explanation;
  return m.empty() ? "" : ": " + m.substr(m.find_first_not_of(' '), 80);
}

// Runs `this program --child task` (Open3D's script for "open3d") on points and normals; kills it
// after timeout seconds.
inline Child_result run_child(Exchange& exchange, const std::string& task, const std::vector<Point_3>& points,
                              const std::vector<Vector_3>& normals, double timeout)
{
  Child_result r;
  const std::string in = exchange.folder + "/in" + std::to_string(exchange.count) + ".bin";
  const std::string out = exchange.folder + "/out" + std::to_string(exchange.count++) + ".txt";
  if (!write_input(in, points, normals))
  {
    r.error = "cannot write " + in;
    return r;
  }
  // A child may not use more than the memory available now: a 10M-point run fails cleanly
  // (bad_alloc) instead of waking the OOM killer on a machine shared with others.
  const long available_kb = peak_memory::proc_kb("/proc/meminfo", "MemAvailable");
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0)
  {
    r.error = "fork failed";
    return r;
  }
  if (pid == 0)
  {
    const int log = open((out + ".log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600); // child's messages
    if (log >= 0)
      dup2(log, 2);
    if (available_kb > 0)
    {
      const rlim_t limit = rlim_t(available_kb) * 1024 * 9 / 10 + (rlim_t(1) << 30); // + 1 GB of address space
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
  while (waitpid(pid, &status, WNOHANG) == 0)
  {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout && !killed)
    {
      kill(pid, SIGKILL);
      killed = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::remove(in.c_str());
  if (killed)
    r.error = "timeout";
  else if (WIFSIGNALED(status))
    r.error = "crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
  else if (WEXITSTATUS(status) != 0)
    r.error = "exit code " + std::to_string(WEXITSTATUS(status));
  if (!r.error.empty())
    r.error += last_message(out + ".log");
  std::ifstream summary(out);
  double kb = 0.;
  if (r.error.empty() && !(summary >> r.seconds >> kb >> r.unoriented))
    r.error = "no result";
  for (Stage_time stage; summary >> stage.seconds >> stage.points && std::getline(summary >> std::ws, stage.name);)
    r.stages.push_back(stage);
  r.memory_mb = kb / 1024.;
  if (r.error.empty() && task == "poisson")
  {
    if (!gt::load_mesh(out + ".off", r.mesh))
      r.error = "empty reconstruction";
  }
  else if (r.error.empty())
  {
    std::vector<signed char> signs(points.size());
    std::ifstream s(out + ".signs", std::ios::binary);
    if (!s.read(reinterpret_cast<char*>(signs.data()), std::streamsize(signs.size())))
      r.error = "no signs";
    r.normals.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      r.normals[i] = signs[i] < 0 ? -normals[i] : normals[i];
  }
  std::remove(out.c_str());
  std::remove((out + ".off").c_str());
  std::remove((out + ".signs").c_str());
  std::remove((out + ".log").c_str());
  r.ok = r.error.empty();
  return r;
}

} // namespace benchmark

#endif // ORIENTATION_BENCHMARK_CHILD_PROCESS_H
