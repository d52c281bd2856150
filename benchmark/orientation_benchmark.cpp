// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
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
// The parts, in benchmark/benchmark: child_process.h (the children), cases.h (what is run),
// measures.h (the methods and what is measured), runs.h, pictures.h, tables.h, plots.h and
// report.h (the Markdown, from the templates of benchmark/templates).
//
// Usage: orientation_benchmark [--quick] [--large] [--data DIR] [--output DIR]
//   --quick   a subset in a few minutes; prints Markdown tables on stdout; writes no file unless
//             --output is given, then only the pictures (into DIR/images)
//   (none)    everything; writes DIR/benchmark_results.md, PNG plots (gnuplot) and the pictures
//             into --output
//   --large   adds 10M points to the scale test
//   --data    folder holding meshes/*.off (default: CGAL_DATA_DIR of the build)
//   --output  folder for the results (default for the full run: the doc/ folder of the sources)

#include "benchmark/cases.h"
#include "benchmark/child_process.h"
#include "benchmark/measures.h"
#include "benchmark/plots.h"
#include "benchmark/report.h"
#include "benchmark/runs.h"
#include "benchmark/tables.h"

#include <CGAL/Real_timer.h>

#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#ifndef CGAL_DATA_DIR
#define CGAL_DATA_DIR ""
#endif
#ifndef BENCHMARK_OUTPUT_DIR
#define BENCHMARK_OUTPUT_DIR "doc"
#endif

namespace {

using namespace benchmark;

struct Options
{
  bool quick = false, large = false, output_given = false;
  std::string data = CGAL_DATA_DIR, output = BENCHMARK_OUTPUT_DIR;
};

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

// The named models of the data folder, or fails.
std::map<std::string, Model> load_models(const std::string& data, const std::vector<std::string>& names)
{
  std::map<std::string, Model> models;
  for (const std::string& name : names)
  {
    if (!load_model(data, name, models[name]))
      fail("cannot read mesh '" + data + "/meshes/" + name + ".off'");
    const Model& m = models[name];
    std::cerr << "model " << name << ": " << num_faces(m.mesh) << " triangles, " << (m.closed ? "closed" : "open")
              << ", " << m.components << " component(s)" << std::endl;
  }
  return models;
}

Options parse_options(int argc, char** argv)
{
  const std::string usage = "usage: orientation_benchmark [--quick] [--large] [--data DIR] [--output DIR]";
  Options opt;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--quick")
      opt.quick = true;
    else if (a == "--large")
      opt.large = true;
    else if (a == "--data" && i + 1 < argc)
      opt.data = argv[++i];
    else if (a == "--output" && i + 1 < argc)
    {
      opt.output = argv[++i];
      opt.output_given = true;
    }
    else if (a == "--help" || a == "-h")
    {
      std::cout << usage << "\n";
      std::exit(0);
    }
    else
      fail("bad option '" + a + "' (" + usage + ")");
  }
  return opt;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc == 5 && std::string(argv[1]) == "--child")
    return child_main(argv[2], argv[3], argv[4]);

  const Options opt = parse_options(argc, argv);
  if (opt.data.empty())
    fail("no data folder: pass --data DIR (CGAL's data, holding meshes/)");
  if (!is_directory(opt.data + "/meshes"))
    fail("no meshes/ folder in data folder '" + opt.data + "'");
  const bool pictures = !opt.quick || opt.output_given; // --quick writes files only when asked to
  if (pictures)
  {
    if (!is_directory(opt.output))
      fail("output folder '" + opt.output + "' does not exist");
    for (const std::string& dir : {opt.output + "/images", std::string(BENCHMARK_CASES_DIR)})
      if (!is_directory(dir) && mkdir(dir.c_str(), 0777) != 0)
        fail("cannot create folder '" + dir + "'");
  }

  Templates templates;
  std::string error;
  if (!read_templates(opt.quick, templates, error))
    fail(error);

  Context context;
  char temp[] = "/tmp/orientation_benchmark.XXXXXX";
  if (!mkdtemp(temp))
    fail("cannot create a temporary folder in /tmp");
  context.exchange.folder = temp;

  const std::string open3d = open3d_version(), note = open3d_note(open3d);
  if (!open3d.empty())
    context.methods.push_back(open3d_method());
  std::cerr << note;

  const Case_lists lists = case_lists(opt.quick, opt.large);
  const std::map<std::string, Model> models = load_models(opt.data, lists.models);
  const std::vector<Case> cases = make_cases(lists, models, opt.quick);

  CGAL::Real_timer total;
  total.start();
  const Accuracy_results accuracy = run_accuracy(context, cases, lists, pictures ? opt.output : std::string());
  int status = accuracy.pictures_ok ? 0 : 1;
  Model scale_source;
  if (!load_model(opt.data, lists.scale_model, scale_source))
    fail("cannot read mesh '" + lists.scale_model + "'");
  const std::vector<Scale_row> scale = run_scale(context, scale_source, lists.sizes);
  total.stop();

  std::cerr << "cases where ours is more than 0.5 points below MST:\n"
            << below_mst(accuracy.rows) << "cases of at least 10000 points where ours took longer than MST: "
            << slower_than_mst(accuracy.rows, 10000);
  const Results results = {context, lists, accuracy, scale, note};
  std::string text;
  if (opt.quick)
  {
    if (!quick_results(templates, results, pictures ? opt.output : std::string(), text, error))
      fail(error);
    std::cout << text;
  }
  else
  {
    const Run_facts facts = {!open3d.empty(),
                             opt.large,
                             today(),
                             std::thread::hardware_concurrency(),
                             total.time() / 60.,
                             models_table(lists.models, models)};
    if (!results_page(templates, results, facts, text, error))
      fail(error);
    const std::string md_path = opt.output + "/benchmark_results.md";
    std::ofstream md(md_path);
    md << text;
    if (!md)
      fail("cannot write " + md_path);
    std::cerr << "wrote " << md_path << std::endl;
    if (!plot(context, opt.output, accuracy.rows, lists.models, scale, lists.scale_model))
    {
      std::cerr << "orientation_benchmark: error: gnuplot failed or is missing (apt-get install gnuplot-nox)"
                << std::endl;
      status = 1;
    }
    else
    {
      std::cerr << "wrote " << opt.output
                << "/benchmark_accuracy_noise.png, benchmark_time_noise.png and benchmark_scale.png" << std::endl;
    }
  }
  rmdir(context.exchange.folder.c_str());
  return status;
}
