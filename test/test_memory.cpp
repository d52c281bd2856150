// SPDX-License-Identifier: GPL-3.0-or-later
// The orienter's memory is bounded by a documented number of bytes per point
// (README, "Memory"): measured at one million points, a ceiling and not a
// time limit. The points are a sphere with its true normals given random
// signs: memory depends on the number of points, not on the normals' quality.

#include "orienters.h"
#include "peak_memory.h"
#include "shapes.h"

#include <gtest/gtest.h>

#include <iostream>
#include <limits>
#include <random>

namespace {

/// The documented ceilings of the extra peak memory per input point: with the
/// default solved subset, and with every point solved (the paper's formulation).
constexpr double bytes_per_point_ceiling = 450.;
constexpr double bytes_per_point_ceiling_all_solved = 2500.;

/// Orients a million points of a sphere with `np` and checks the ceiling.
template <typename NamedParameters>
void expect_bytes_per_point_at_most(double ceiling, const NamedParameters& np)
{
  const std::size_t n = 1000000;
  const shapes::Sample s = shapes::sphere(n, ground_truth::Point_3(0, 0, 0), 1., 31);
  std::mt19937 random(32);
  std::vector<ground_truth::Vector_3> unoriented;
  for (const ground_truth::Vector_3& t : s.true_normals)
    unoriented.push_back(random() % 2 ? t : -t);
  std::vector<orienters::Indexed_point> data = orienters::indexed(s.points, unoriented);

  const long base_kb = peak_memory::start();
  ASSERT_GE(base_kb, 0) << "this test needs Linux's /proc/self/clear_refs";
  const auto first_unoriented = CGAL::orient_by_contraction_visibility(
    data, np.point_map(orienters::Point_map()).normal_map(orienters::Normal_map()));
  const double bytes_per_point = 1024. * double(peak_memory::extra_kb(base_kb)) / double(n);
  std::cout << "extra peak memory: " << bytes_per_point << " bytes per point at " << n << " points" << std::endl;

  EXPECT_EQ(first_unoriented, data.end());
  EXPECT_LE(bytes_per_point, ceiling);
  EXPECT_GE(ground_truth::outward_share(orienters::in_input_order(data), s.true_normals), 0.999);
}

} // namespace

TEST(Memory, AMillionPointsStayUnderTheDocumentedBytesPerPoint)
{
  expect_bytes_per_point_at_most(bytes_per_point_ceiling, CGAL::parameters::orientation_parameters());
}

TEST(Memory, AMillionPointsAllSolvedStayUnderTheDocumentedBytesPerPoint)
{
  expect_bytes_per_point_at_most(
    bytes_per_point_ceiling_all_solved,
    CGAL::parameters::maximum_number_of_solved_points((std::numeric_limits<std::size_t>::max)()));
}
