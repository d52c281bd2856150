// SPDX-License-Identifier: GPL-3.0-or-later
// Accuracy of orient_by_contraction_visibility for one setting of its
// parameters, beside mst_orient_normals, on CGAL meshes sampled with their
// face normals as truth and PCA (k = 18) normals. Used to choose defaults
// (doc/tuning.md).
//
// Usage: parameter_sweep MESH[,MESH...] NOISE POINTS [GAMMA] [SCALES] [SOLVER]
//   NOISE  fixed displacement as a fraction of the bounding-box diagonal
//   SCALES comma-separated confidence weight scales, e.g. 1,0.01
//   SOLVER "default" (the package's choice) or "direct" (Eigen::SimplicialLDLT
//          for every system, the default before conjugate gradients)
// Prints one line per mesh: outward shares (n . n_true > 0) and times.

#include "ground_truth.h"
#include "orienters.h"

#include <CGAL/Real_timer.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#ifndef CGAL_DATA_DIR
#define CGAL_DATA_DIR ""
#endif

namespace {

std::vector<std::string> split(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');)
    items.push_back(item);
  return items;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 4)
  {
    std::fprintf(stderr, "usage: parameter_sweep MESH[,MESH...] NOISE POINTS [GAMMA] [SCALES] [default|direct]\n");
    return 2;
  }
  const double noise = std::atof(argv[2]);
  const std::size_t n = std::size_t(std::atol(argv[3]));
  const double gamma =
    argc > 4 ? std::atof(argv[4]) : CGAL::Orient_by_contraction_visibility::Defaults::hpr_radius_exponent;
  std::vector<double> scales = CGAL::Orient_by_contraction_visibility::Defaults::confidence_weight_scales();
  if (argc > 5)
  {
    scales.clear();
    for (const std::string& s : split(argv[5]))
      scales.push_back(std::atof(s.c_str()));
  }
  const std::string solver = argc > 6 ? argv[6] : "default";
  if (solver != "default" && solver != "direct")
  {
    std::fprintf(stderr, "parameter_sweep: SOLVER must be default or direct, not %s\n", solver.c_str());
    return 2;
  }
  for (const std::string& name : split(argv[1]))
  {
    ground_truth::Mesh mesh;
    if (!ground_truth::load_mesh(std::string(CGAL_DATA_DIR) + "/meshes/" + name + ".off", mesh))
    {
      std::fprintf(stderr, "parameter_sweep: cannot read mesh %s\n", name.c_str());
      return 1;
    }
    ground_truth::Sample s = ground_truth::sample_mesh(mesh, n, 7);
    if (noise > 0.)
      ground_truth::add_fixed_distance_noise(s, noise, 11);
    const std::vector<ground_truth::Vector_3> unoriented = ground_truth::pca_normals(s.points, 18);
    CGAL::Real_timer ours_timer, mst_timer;
    ours_timer.start();
    const auto np = CGAL::parameters::hpr_radius_exponent(gamma).confidence_weight_scales(scales);
    const CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > direct;
    const auto ours = solver == "direct" ? orienters::contraction_visibility(s.points, unoriented, nullptr,
                                                                             np.sparse_linear_solver(direct))
                                         : orienters::contraction_visibility(s.points, unoriented, nullptr, np);
    ours_timer.stop();
    mst_timer.start();
    const auto mst = orienters::mst(s.points, unoriented, 18);
    mst_timer.stop();
    std::printf("%-12s n=%zu gamma=%.2f noise=%.3f ours %.2f%% (%.2fs)  mst %.2f%% (%.2fs)\n", name.c_str(),
                s.points.size(), gamma, noise, 100. * ground_truth::outward_share(ours, s.true_normals),
                ours_timer.time(), 100. * ground_truth::outward_share(mst, s.true_normals), mst_timer.time());
  }
  return 0;
}
