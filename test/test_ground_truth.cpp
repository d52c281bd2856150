// SPDX-License-Identifier: GPL-3.0-or-later
// Checks test/support/ground_truth.h: sampling bunny00.off gives points whose
// PCA and jet normals agree with the true face normals up to sign, sampling is
// reproducible, and the defects do what they say.
// Usage: test_ground_truth [data folder holding meshes/], default CGAL_DATA_DIR.

#include "ground_truth.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

#ifndef CGAL_DATA_DIR
#define CGAL_DATA_DIR ""
#endif

namespace gt = ground_truth;

static int failures = 0;

// Prints and counts a failed check.
static void check(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok:   " : "FAIL: ") << what << std::endl;
  if (!ok)
    ++failures;
}

// Share of i with |a_i . b_i| > threshold.
static double share_aligned(const std::vector<gt::Vector_3>& a, const std::vector<gt::Vector_3>& b, double threshold)
{
  std::size_t good = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] * b[i]) > threshold)
      ++good;
  return a.empty() ? 0. : double(good) / double(a.size());
}

int main(int argc, char** argv)
{
  const std::string data = argc > 1 ? argv[1] : CGAL_DATA_DIR;
  const std::string path = data + "/meshes/bunny00.off";
  gt::Mesh mesh;
  if (!gt::load_mesh(path, mesh))
  {
    std::cerr << "error: cannot read " << path << std::endl;
    return EXIT_FAILURE;
  }
  check(CGAL::is_triangle_mesh(mesh), "loaded mesh is triangulated");

  const std::size_t n = 20000;
  gt::Sample s = gt::sample_mesh(mesh, n, 1);
  check(s.points.size() == n && s.true_normals.size() == n, "sample has n points and n normals");
  bool unit = true;
  for (const auto& t : s.true_normals)
    unit = unit && std::abs(t.squared_length() - 1.) < 1e-6;
  check(unit, "true normals are unit");

  const gt::Sample again = gt::sample_mesh(mesh, n, 1);
  check(again.points == s.points, "same seed gives the same sample");
  check(gt::sample_mesh(mesh, n, 2).points != s.points, "another seed gives another sample");

  const auto pca = gt::pca_normals(s.points, 18);
  const double pca_aligned = share_aligned(pca, s.true_normals, 0.9);
  std::cout << "      PCA |dot| > 0.9 for " << 100. * pca_aligned << " %" << std::endl;
  check(pca_aligned > 0.9, "PCA normals agree with true normals up to sign");
  const auto jet = gt::jet_normals(s.points, 18);
  const double jet_aligned = share_aligned(jet, s.true_normals, 0.9);
  std::cout << "      jet |dot| > 0.9 for " << 100. * jet_aligned << " %" << std::endl;
  check(jet_aligned > 0.9, "jet normals agree with true normals up to sign");

  check(gt::outward_share(s.true_normals, s.true_normals) == 1., "outward share of the truth is 1");
  std::vector<gt::Vector_3> flipped;
  for (const auto& t : s.true_normals)
    flipped.push_back(-t);
  check(gt::outward_share(flipped, s.true_normals) == 0. && gt::consistent_share(flipped, s.true_normals) == 1.,
        "flipped truth: outward 0, consistent 1");

  gt::Sample noisy = s;
  gt::add_fixed_distance_noise(noisy, 0.01, 3);
  const double d = 0.01 * gt::bbox_diagonal(s.points);
  bool exact = true;
  for (std::size_t i = 0; i < n; ++i)
    exact = exact && std::abs(std::sqrt(CGAL::squared_distance(noisy.points[i], s.points[i])) - d) < 1e-9 * (1. + d);
  check(exact, "noise moves every point by the fixed distance");

  gt::Sample sparse = s;
  gt::subsample(sparse, 3000, 4);
  check(sparse.points.size() == 3000 && sparse.true_normals.size() == 3000, "subsample keeps n points");

  gt::Sample uneven = s;
  gt::make_nonuniform(uneven, 5);
  check(uneven.points.size() > n / 10 && uneven.points.size() < n * 3 / 4, "non-uniform density drops many points");

  gt::Sample holed = s;
  gt::cut_holes(holed, 5, 0.05, 6);
  check(holed.points.size() < n && holed.points.size() > n / 2, "holes remove some points");

  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
