// SPDX-License-Identifier: GPL-3.0-or-later
// Properties of the orienter that hold for any input, checked on inputs drawn
// with random seeds. The seed of a run is printed; ORIENT_TEST_SEED=<seed>
// replays it.
//
// What is invariant, exactly (every point's sign):
// - translation and uniform scaling of the input: the normalized frame maps
//   the moved points onto the same normalized points (up to rounding);
// - the 48 symmetries of the cube (axis permutations and reflections) with a
//   translation: they map the bounding box onto itself and the default
//   viewpoints (the viewcube) onto themselves;
// - permutation of the input, and duplication of the whole set (also when
//   each view sees a sample of the points);
// - reruns, and Sequential_tag against Parallel_tag (bit-identical output).
// What is not: an arbitrary rotation changes the axis-aligned bounding box,
// hence the normalized frame and where the viewpoints are relative to the
// shape; the votes change, so only the correctness of the result is expected
// to survive it, and that is what is tested on closed surfaces.

#include "orienters.h"
#include "shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <numeric>
#include <random>

using ground_truth::Point_3;
using ground_truth::Vector_3;

namespace {

unsigned run_seed()
{
  static const unsigned seed = [] {
    const char* given = std::getenv("ORIENT_TEST_SEED");
    const unsigned s = given ? unsigned(std::strtoul(given, nullptr, 10)) : std::random_device()();
    std::cout << "property tests: ORIENT_TEST_SEED=" << s << std::endl;
    return s;
  }();
  return seed;
}

/// A torus, a sphere beside it and an open hemisphere: closed and open
/// pieces, placed and sized at random, with PCA normals; 5500 points times
/// `size_factor`.
struct Random_input
{
  shapes::Sample sample;
  std::vector<Vector_3> unoriented;
};

Random_input random_input(std::mt19937& random, std::size_t size_factor = 1)
{
  std::uniform_real_distribution<double> unit(-1., 1.);
  const Point_3 center(unit(random), unit(random), unit(random));
  Random_input input;
  input.sample = shapes::join(
    shapes::join(shapes::torus(3000 * size_factor, center, 1., 0.25 + 0.1 * unit(random), unsigned(random())),
                 shapes::sphere(1500 * size_factor, center + Vector_3(0, 0, 2), 0.6, unsigned(random()))),
    shapes::sphere(1000 * size_factor, center + Vector_3(2.5, 0, 0), 0.5, unsigned(random()), true));
  input.unoriented = ground_truth::pca_normals(input.sample.points, 18);
  return input;
}

/// Both normal sets point the same way at every point.
void expect_same_signs(const std::vector<Vector_3>& a, const std::vector<Vector_3>& b)
{
  EXPECT_EQ(orienters::sign_differences(a, b), 0u) << "of " << a.size() << " points";
}

/// A random signed permutation of the axes: one of the cube's 48 symmetries.
struct Cube_symmetry
{
  int axis[3];
  double sign[3];
  Vector_3 operator()(const Vector_3& v) const
  {
    return Vector_3(sign[0] * v[axis[0]], sign[1] * v[axis[1]], sign[2] * v[axis[2]]);
  }
};

Cube_symmetry random_cube_symmetry(std::mt19937& random)
{
  Cube_symmetry s{{0, 1, 2}, {1., 1., 1.}};
  std::shuffle(s.axis, s.axis + 3, random);
  for (double& sign : s.sign)
    sign = random() % 2 ? -1. : 1.;
  return s;
}

class Properties : public ::testing::Test
{
protected:
  std::mt19937 random{run_seed()};
};

} // namespace

TEST_F(Properties, TranslationAndUniformScalingChangeNoSign)
{
  const Random_input input = random_input(random);
  const std::vector<Vector_3> reference = orienters::contraction_visibility(input.sample.points, input.unoriented);
  std::uniform_real_distribution<double> exponent(-6., 6.), offset(-1e3, 1e3);
  for (int trial = 0; trial < 2; ++trial)
  {
    const double scale = std::pow(10., exponent(random));
    const Vector_3 translation(offset(random), offset(random), offset(random));
    std::vector<Point_3> moved;
    for (const Point_3& p : input.sample.points)
      moved.push_back(Point_3(0, 0, 0) + scale * (p - Point_3(0, 0, 0)) + translation);
    SCOPED_TRACE("scale " + std::to_string(scale));
    expect_same_signs(orienters::contraction_visibility(moved, input.unoriented), reference);
  }
}

TEST_F(Properties, ViewpointsMovedWithThePointsChangeNoSign)
{
  // Viewpoints are given in the input's coordinates: the same similarity
  // applied to the points and the scanner positions gives the same signs.
  const Random_input input = random_input(random);
  const std::vector<Point_3> scanners = {Point_3(4, -3, 5), Point_3(-5, 2, -1)};
  const auto with_scanners = [](const std::vector<Point_3>& v) { return CGAL::parameters::viewpoints(v); };
  const std::vector<Vector_3> reference =
    orienters::contraction_visibility(input.sample.points, input.unoriented, nullptr, with_scanners(scanners));
  std::uniform_real_distribution<double> exponent(-6., 6.), offset(-1e3, 1e3);
  const double scale = std::pow(10., exponent(random));
  const Vector_3 translation(offset(random), offset(random), offset(random));
  const auto move = [&](const std::vector<Point_3>& points) {
    std::vector<Point_3> moved;
    for (const Point_3& p : points)
      moved.push_back(Point_3(0, 0, 0) + scale * (p - Point_3(0, 0, 0)) + translation);
    return moved;
  };
  SCOPED_TRACE("scale " + std::to_string(scale));
  expect_same_signs(orienters::contraction_visibility(move(input.sample.points), input.unoriented, nullptr,
                                                      with_scanners(move(scanners))),
                    reference);
}

TEST_F(Properties, CubeSymmetriesMapTheOrientationOntoItself)
{
  const Random_input input = random_input(random);
  const std::vector<Vector_3> reference = orienters::contraction_visibility(input.sample.points, input.unoriented);
  for (int trial = 0; trial < 2; ++trial)
  {
    const Cube_symmetry symmetry = random_cube_symmetry(random);
    std::vector<Point_3> moved;
    std::vector<Vector_3> moved_normals, expected;
    for (std::size_t i = 0; i < input.sample.points.size(); ++i)
    {
      moved.push_back(Point_3(0, 0, 0) + symmetry(input.sample.points[i] - Point_3(0, 0, 0)) + Vector_3(5, -3, 1));
      moved_normals.push_back(symmetry(input.unoriented[i]));
      expected.push_back(symmetry(reference[i]));
    }
    expect_same_signs(orienters::contraction_visibility(moved, moved_normals), expected);
  }
}

TEST_F(Properties, ArbitraryRotationsKeepClosedSurfacesOutward)
{
  const shapes::Sample torus = shapes::torus(6000, Point_3(0, 0, 0), 1., 0.3, unsigned(random()));
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 2; ++trial)
  {
    // A uniformly random rotation, from a random unit quaternion.
    double q[4] = {gauss(random), gauss(random), gauss(random), gauss(random)};
    const double length = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double& c : q)
      c /= length;
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    const auto rotate = [&](const Vector_3& v) {
      return Vector_3((1 - 2 * (y * y + z * z)) * v.x() + 2 * (x * y - w * z) * v.y() + 2 * (x * z + w * y) * v.z(),
                      2 * (x * y + w * z) * v.x() + (1 - 2 * (x * x + z * z)) * v.y() + 2 * (y * z - w * x) * v.z(),
                      2 * (x * z - w * y) * v.x() + 2 * (y * z + w * x) * v.y() + (1 - 2 * (x * x + y * y)) * v.z());
    };
    shapes::Sample rotated;
    for (std::size_t i = 0; i < torus.points.size(); ++i)
    {
      rotated.points.push_back(Point_3(0, 0, 0) + rotate(torus.points[i] - Point_3(0, 0, 0)));
      rotated.true_normals.push_back(rotate(torus.true_normals[i]));
    }
    const std::vector<Vector_3> oriented =
      orienters::contraction_visibility(rotated.points, ground_truth::pca_normals(rotated.points, 18));
    EXPECT_GE(ground_truth::outward_share(oriented, rotated.true_normals), 0.995);
  }
}

/// Orients `input` and a random permutation of it with `np`: the same signs.
template <typename NamedParameters>
void expect_permutation_invariance(const Random_input& input, std::mt19937& random, const NamedParameters& np)
{
  const std::vector<Vector_3> reference =
    orienters::contraction_visibility(input.sample.points, input.unoriented, nullptr, np);
  std::vector<std::size_t> order(input.sample.points.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::shuffle(order.begin(), order.end(), random);
  std::vector<Point_3> shuffled;
  std::vector<Vector_3> shuffled_normals;
  for (std::size_t i : order)
  {
    shuffled.push_back(input.sample.points[i]);
    shuffled_normals.push_back(input.unoriented[i]);
  }
  const std::vector<Vector_3> oriented = orienters::contraction_visibility(shuffled, shuffled_normals, nullptr, np);
  std::vector<Vector_3> unshuffled(oriented.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    unshuffled[order[k]] = oriented[k];
  expect_same_signs(unshuffled, reference);
}

TEST_F(Properties, PermutingTheInputPermutesTheOutput)
{
  expect_permutation_invariance(random_input(random), random, CGAL::parameters::orientation_parameters());
}

TEST_F(Properties, PermutingTheInputPermutesTheOutputWhenASubsetIsSolved)
{
  // The solved subset is chosen by coordinates, not by position in the range.
  expect_permutation_invariance(random_input(random), random,
                                CGAL::parameters::maximum_number_of_solved_points(1500));
}

TEST_F(Properties, PermutingTheInputPermutesTheOutputWhenViewsSeeSamples)
{
  // Each view's sample is chosen by coordinates too (16,500 points: above the
  // 10,000 that every view sees whole).
  expect_permutation_invariance(random_input(random, 3), random, CGAL::parameters::view_sample_share(0.3));
}

TEST_F(Properties, DuplicatingTheSetGivesEveryCopyItsTwinsNormal)
{
  const Random_input input = random_input(random);
  std::vector<Point_3> twice(input.sample.points);
  std::vector<Vector_3> twice_normals(input.unoriented);
  const std::size_t n = input.sample.points.size();
  twice.insert(twice.end(), input.sample.points.begin(), input.sample.points.end());
  // The twins' unoriented normals point either way.
  for (std::size_t i = 0; i < n; ++i)
    twice_normals.push_back(random() % 2 ? input.unoriented[i] : -input.unoriented[i]);
  const std::vector<Vector_3> oriented = orienters::contraction_visibility(twice, twice_normals);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < n; ++i)
    differ += !(oriented[i] == oriented[i + n]);
  EXPECT_EQ(differ, 0u);
  expect_same_signs(std::vector<Vector_3>(oriented.begin(), oriented.begin() + std::ptrdiff_t(n)),
                    orienters::contraction_visibility(input.sample.points, input.unoriented));
}

TEST_F(Properties, RerunsAndBothConcurrencyTagsGiveBitIdenticalOutput)
{
  const Random_input input = random_input(random);
  const std::vector<Vector_3> sequential =
    orienters::contraction_visibility<CGAL::Sequential_tag>(input.sample.points, input.unoriented);
  EXPECT_EQ(sequential,
            orienters::contraction_visibility<CGAL::Sequential_tag>(input.sample.points, input.unoriented));
#ifdef CGAL_LINKED_WITH_TBB
  const std::vector<Vector_3> parallel =
    orienters::contraction_visibility<CGAL::Parallel_tag>(input.sample.points, input.unoriented);
  EXPECT_EQ(sequential, parallel);
  EXPECT_EQ(parallel, orienters::contraction_visibility<CGAL::Parallel_tag>(input.sample.points, input.unoriented));
#endif
}

TEST_F(Properties, WithTheEndsOfTheNormalsBothConcurrencyTagsAndAPermutationGiveTheSameOutput)
{
  // Without a contraction the factor's analysis runs beside the views: on a second thread or not, the same signs.
  const Random_input input = random_input(random);
  const auto ends = CGAL::parameters::normal_offset(0.25);
  const std::vector<Vector_3> sequential =
    orienters::contraction_visibility<CGAL::Sequential_tag>(input.sample.points, input.unoriented, nullptr, ends);
#ifdef CGAL_LINKED_WITH_TBB
  EXPECT_EQ(sequential, orienters::contraction_visibility<CGAL::Parallel_tag>(input.sample.points, input.unoriented,
                                                                              nullptr, ends));
#endif
  expect_permutation_invariance(input, random, ends);
}
