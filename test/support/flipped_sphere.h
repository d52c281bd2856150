// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A sphere with some of its normals flipped, and what the tests of the
// screened systems measure on it: for the solvers (test_solvers.cpp,
// test_incomplete_cholesky.cpp) and the smoothing (test_smoothing_stages.cpp).

#ifndef ORIENT_TEST_FLIPPED_SPHERE_H
#define ORIENT_TEST_FLIPPED_SPHERE_H

#include "shapes.h"

#include <CGAL/orient_by_contraction_visibility.h>

#include <Eigen/Dense>
#include <vector>

namespace test_support {

namespace internal = CGAL::Orient_by_contraction_visibility::internal;

/// The package's solver traits with a factorisation: the reference result.
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > Direct_traits;

/// A sphere with its neighbour graph and its true normals flipped on a part.
struct Flipped_sphere
{
  shapes::Sample sphere;
  internal::Neighborhoods neighborhoods;
  std::vector<internal::Vector> normals;
};

/// n points on a sphere (radius 0.8), flipped where `flipped(point)`.
template <typename Flipped>
Flipped_sphere sphere_with_flipped_part(std::size_t n, unsigned seed, const Flipped& flipped)
{
  Flipped_sphere s;
  s.sphere = shapes::sphere(n, internal::Point(0, 0, 0), 0.8, seed);
  s.neighborhoods =
    internal::tangential_neighborhoods<CGAL::Sequential_tag>(s.sphere.points, s.sphere.true_normals, 10);
  for (std::size_t i = 0; i < s.sphere.points.size(); ++i)
    s.normals.push_back(flipped(s.sphere.points[i]) ? -s.sphere.true_normals[i] : s.sphere.true_normals[i]);
  return s;
}

/// Flipped on a cap (z > 0.6).
inline Flipped_sphere capped_sphere(std::size_t n, unsigned seed)
{
  return sphere_with_flipped_part(n, seed, [](const internal::Point& p) { return p.z() > 0.6; });
}

/// How many normals point to the sample's outside.
inline std::size_t outward(const std::vector<internal::Vector>& normals, const shapes::Sample& sample)
{
  std::size_t count = 0;
  for (std::size_t i = 0; i < normals.size(); ++i)
    count += normals[i] * sample.true_normals[i] > 0.;
  return count;
}

/// How many points `a` and `b` put on different sides of `reference`.
inline std::size_t sides_differing(const std::vector<internal::Vector>& a, const std::vector<internal::Vector>& b,
                                   const std::vector<internal::Vector>& reference)
{
  std::size_t count = 0;
  for (std::size_t i = 0; i < reference.size(); ++i)
    count += (a[i] * reference[i] > 0.) != (b[i] * reference[i] > 0.);
  return count;
}

} // namespace test_support

#endif
