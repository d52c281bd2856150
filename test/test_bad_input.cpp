// SPDX-License-Identifier: GPL-3.0-or-later
// Bad input gets the documented outcome: nothing lost, no exception from bad
// data, unit normals out, unorientable points packed at the end in order.

#include "orienters.h"
#include "shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using ground_truth::Point_3;
using ground_truth::Vector_3;
using orienters::Indexed_point;

namespace {

const double not_a_number = std::numeric_limits<double>::quiet_NaN();
const double infinity = std::numeric_limits<double>::infinity();

std::vector<orienters::Indexed_point>::iterator orient(std::vector<Indexed_point>& data)
{
  return CGAL::orient_by_contraction_visibility(
    data, CGAL::parameters::point_map(orienters::Point_map()).normal_map(orienters::Normal_map()));
}

bool is_unit(const Vector_3& n) { return std::abs(n.squared_length() - 1.) < 1e-12; }

void expect_unit_normals(std::vector<Indexed_point>::const_iterator first,
                         std::vector<Indexed_point>::const_iterator last)
{
  for (; first != last; ++first)
    EXPECT_TRUE(is_unit(std::get<1>(*first))) << std::get<1>(*first);
}

/// Every point got the same unit normal: one side for a degenerate set.
void expect_one_common_unit_normal(const std::vector<Vector_3>& oriented)
{
  ASSERT_FALSE(oriented.empty());
  EXPECT_TRUE(is_unit(oriented.front())) << oriented.front();
  for (const Vector_3& n : oriented)
    EXPECT_EQ(n, oriented.front());
}

/// Points with unoriented normals.
struct Unoriented_set
{
  std::vector<Point_3> points;
  std::vector<Vector_3> normals;
};

/// n copies of one point, every third normal -z, the others +z.
Unoriented_set identical_points(std::size_t n)
{
  Unoriented_set set{std::vector<Point_3>(n, Point_3(1, 2, 3)), std::vector<Vector_3>(n, Vector_3(0, 0, 1))};
  for (std::size_t i = 0; i < n; i += 3)
    set.normals[i] = Vector_3(0, 0, -1);
  return set;
}

/// 200 points on a line, their normals alternating +-z.
Unoriented_set collinear_points()
{
  Unoriented_set set;
  for (int i = 0; i < 200; ++i)
  {
    set.points.emplace_back(i, 2 * i, 0);
    set.normals.emplace_back(0, 0, i % 2 ? 1 : -1);
  }
  return set;
}

} // namespace

TEST(BadInput, EmptyRangeReturnsEnd)
{
  std::vector<Indexed_point> data;
  EXPECT_EQ(orient(data), data.end());
}

TEST(BadInput, TinySetsAreOrientedWithUnitNormals)
{
  for (std::size_t n = 1; n <= 12; ++n)
  {
    const shapes::Sample s = shapes::sphere(n, Point_3(0, 0, 0), 1., unsigned(n));
    std::vector<Indexed_point> data = orienters::indexed(s.points, s.true_normals);
    const auto first_unoriented = orient(data);
    EXPECT_EQ(first_unoriented, data.end()) << n;
    expect_unit_normals(data.begin(), data.end());
  }
}

TEST(BadInput, NonFiniteCoordinatesAndZeroNormalsArePackedAtTheEndUntouched)
{
  shapes::Sample s = shapes::sphere(2000, Point_3(0, 0, 0), 1., 1);
  std::vector<Vector_3> normals = ground_truth::pca_normals(s.points, 18);
  const std::vector<std::size_t> bad = {3, 100, 101, 500, 700, 1500, 1999};
  s.points[3] = Point_3(not_a_number, 0, 0);
  s.points[100] = Point_3(0, infinity, 0);
  normals[101] = Vector_3(0, 0, 0);
  // A NaN after the first coordinate too (std::max passes over it).
  normals[500] = Vector_3(1, not_a_number, 1);
  normals[700] = Vector_3(0, 1, not_a_number);
  normals[1500] = Vector_3(not_a_number, 1, 0);
  normals[1999] = Vector_3(0, -infinity, 0);
  std::vector<Indexed_point> data = orienters::indexed(s.points, normals);
  const auto first_unoriented = orient(data);
  ASSERT_EQ(std::size_t(data.end() - first_unoriented), bad.size());
  for (std::size_t b = 0; b < bad.size(); ++b)
  {
    const Indexed_point& p = *(first_unoriented + std::ptrdiff_t(b));
    EXPECT_EQ(std::get<2>(p), bad[b]) << "stable order";
    const Vector_3& n = std::get<1>(p);
    const Vector_3& before = normals[bad[b]];
    for (int a = 0; a < 3; ++a)
      EXPECT_TRUE(n[a] == before[a] || (std::isnan(n[a]) && std::isnan(before[a]))) << "normal untouched";
  }
  // Every other point is oriented, in its input order, outward.
  std::size_t previous = 0, outward = 0;
  for (auto it = data.begin(); it != first_unoriented; ++it)
  {
    EXPECT_GE(std::get<2>(*it), previous);
    previous = std::get<2>(*it);
    outward += std::get<1>(*it) * s.true_normals[std::get<2>(*it)] > 0.;
  }
  expect_unit_normals(data.begin(), first_unoriented);
  EXPECT_GE(double(outward), 0.999 * double(first_unoriented - data.begin()));
  // The documented idiom removes exactly those points.
  data.erase(first_unoriented, data.end());
  EXPECT_EQ(data.size(), s.points.size() - bad.size());
}

TEST(BadInput, AllUnorientableReturnsBeginAndChangesNothing)
{
  std::vector<Indexed_point> data = {Indexed_point(Point_3(0, 0, 0), Vector_3(0, 0, 0), 0),
                                     Indexed_point(Point_3(not_a_number, 0, 0), Vector_3(0, 0, 1), 1)};
  const std::vector<Indexed_point> before = data;
  EXPECT_EQ(orient(data), data.begin());
  EXPECT_EQ(std::get<2>(data[0]), 0u);
  EXPECT_EQ(std::get<1>(data[0]), std::get<1>(before[0]));
}

TEST(BadInput, NonUnitNormalsComeOutUnit)
{
  shapes::Sample s = shapes::sphere(3000, Point_3(0, 0, 0), 1., 2);
  std::vector<Vector_3> normals = ground_truth::pca_normals(s.points, 18);
  for (std::size_t i = 0; i < normals.size(); ++i)
    normals[i] = normals[i] * (i % 2 ? 1e-200 : 1e200);
  std::vector<Indexed_point> data = orienters::indexed(s.points, normals);
  EXPECT_EQ(orient(data), data.end());
  expect_unit_normals(data.begin(), data.end());
  EXPECT_GE(ground_truth::outward_share(orienters::in_input_order(data), s.true_normals), 0.999);
}

TEST(BadInput, ExactDuplicatesGetTheSameOrientationAsTheirTwin)
{
  const shapes::Sample one = shapes::sphere(4000, Point_3(0, 0, 0), 1., 3);
  const shapes::Sample twice = shapes::join(one, one);
  const std::vector<Vector_3> oriented =
    orienters::contraction_visibility(twice.points, ground_truth::pca_normals(twice.points, 18));
  EXPECT_GE(ground_truth::outward_share(oriented, twice.true_normals), 0.999);
  std::size_t twins_agree = 0;
  for (std::size_t i = 0; i < one.points.size(); ++i)
    twins_agree += oriented[i] * oriented[i + one.points.size()] > 0.;
  EXPECT_GE(double(twins_agree), 0.999 * double(one.points.size()));
}

TEST(BadInput, AllPointsIdentical)
{
  const Unoriented_set same = identical_points(50);
  std::size_t unoriented = 1;
  const std::vector<Vector_3> oriented = orienters::contraction_visibility(same.points, same.normals, &unoriented);
  EXPECT_EQ(unoriented, 0u);
  expect_one_common_unit_normal(oriented);
}

TEST(BadInput, CollinearPoints)
{
  const Unoriented_set line = collinear_points();
  std::size_t unoriented = 1;
  const std::vector<Vector_3> oriented = orienters::contraction_visibility(line.points, line.normals, &unoriented);
  EXPECT_EQ(unoriented, 0u);
  expect_one_common_unit_normal(oriented); // one line, one side
}

TEST(BadInput, TheEndsOfTheNormalsOrientDegenerateSetsAlike)
{
  // A positive normal_offset skips the contraction: identical, collinear and tiny sets still get one side.
  const auto ends = CGAL::parameters::normal_offset(0.25);
  for (std::size_t n : {1, 2, 5, 50})
  {
    const Unoriented_set same = identical_points(n);
    std::size_t unoriented = 1;
    expect_one_common_unit_normal(orienters::contraction_visibility(same.points, same.normals, &unoriented, ends));
    EXPECT_EQ(unoriented, 0u) << n;
  }
  const Unoriented_set line = collinear_points();
  std::size_t unoriented = 1;
  expect_one_common_unit_normal(orienters::contraction_visibility(line.points, line.normals, &unoriented, ends));
  EXPECT_EQ(unoriented, 0u);
}

TEST(BadInput, FarFromTheOriginGivesTheSameOrientation)
{
  const shapes::Sample s = shapes::sphere(5000, Point_3(0, 0, 0), 1., 4);
  const std::vector<Vector_3> normals = ground_truth::pca_normals(s.points, 18);
  const std::vector<Vector_3> at_origin = orienters::contraction_visibility(s.points, normals);
  for (double offset : {1e4, 1e8})
  {
    std::vector<Point_3> moved;
    for (const Point_3& p : s.points)
      moved.push_back(p + Vector_3(offset, -offset, offset));
    EXPECT_EQ(orienters::sign_differences(orienters::contraction_visibility(moved, normals), at_origin), 0u)
      << offset;
  }
}

TEST(BadInput, ImpossibleParametersThrowBeforeTouchingAnything)
{
  const shapes::Sample s = shapes::sphere(100, Point_3(0, 0, 0), 1., 5);
  std::vector<Indexed_point> data = orienters::indexed(s.points, s.true_normals);
  const std::vector<Indexed_point> before = data;
  const auto maps = [] {
    return CGAL::parameters::orientation_parameters()
      .point_map(orienters::Point_map())
      .normal_map(orienters::Normal_map());
  };
  EXPECT_THROW(CGAL::orient_by_contraction_visibility(data, maps().number_of_neighbors(0)), std::invalid_argument);
  EXPECT_THROW(CGAL::orient_by_contraction_visibility(data, maps().number_of_neighbors(-3)), std::invalid_argument);
  EXPECT_THROW(CGAL::orient_by_contraction_visibility(data, maps().maximum_number_of_solved_points(0)),
               std::invalid_argument);
  EXPECT_THROW(CGAL::orient_by_contraction_visibility(data, maps().maximum_number_of_solved_points(-5)),
               std::invalid_argument);
  EXPECT_THROW(CGAL::orient_by_contraction_visibility(data, maps().attraction_weight(0.)), std::invalid_argument);
  EXPECT_THROW(CGAL::orient_by_contraction_visibility(data, maps().contraction_weight(-1.)), std::invalid_argument);
  // Beyond 1e50 and 100 the views' squared distances could overflow: bunny00 came out 13 % outward (1e300, 400).
  for (double offset : {not_a_number, infinity, -0.25, 1e51, 1e300})
    EXPECT_THROW(CGAL::orient_by_contraction_visibility(data, maps().normal_offset(offset)), std::invalid_argument);
  for (double gamma : {not_a_number, 0., -1., infinity, 100.5, 400.})
    EXPECT_THROW(CGAL::orient_by_contraction_visibility(data, maps().hpr_radius_exponent(gamma)),
                 std::invalid_argument);
  EXPECT_THROW(CGAL::orient_by_contraction_visibility(data, maps().viewpoints(std::vector<Point_3>())),
               std::invalid_argument);
  EXPECT_THROW(
    CGAL::orient_by_contraction_visibility(data, maps().viewpoints(std::vector<Point_3>{Point_3(infinity, 0, 0)})),
    std::invalid_argument);
  for (int count : {0, 7, 27})
    EXPECT_THROW(CGAL::orient_by_contraction_visibility(data, maps().number_of_viewcube_viewpoints(count)),
                 std::invalid_argument);
  EXPECT_THROW(CGAL::orient_by_contraction_visibility(data, maps().confidence_weight_scales(std::vector<double>())),
               std::invalid_argument);
  EXPECT_THROW(
    CGAL::orient_by_contraction_visibility(data, maps().confidence_weight_scales(std::vector<double>{1., 0.})),
    std::invalid_argument);
  EXPECT_THROW(CGAL::orient_by_contraction_visibility(data, maps().viewpoint_agreement_threshold(1.5)),
               std::invalid_argument);
  EXPECT_THROW(CGAL::orient_by_contraction_visibility(data, maps().viewpoint_agreement_threshold(not_a_number)),
               std::invalid_argument);
  for (const double share : {0., -0.5, 1.5, not_a_number})
    EXPECT_THROW(CGAL::orient_by_contraction_visibility(data, maps().view_sample_share(share)),
                 std::invalid_argument)
      << share;
  EXPECT_EQ(data, before);
}

TEST(BadInput, MoreNeighboursThanPoints)
{
  const shapes::Sample s = shapes::sphere(30, Point_3(0, 0, 0), 1., 6);
  std::size_t unoriented = 1;
  const std::vector<Vector_3> oriented = orienters::contraction_visibility(
    s.points, s.true_normals, &unoriented, CGAL::parameters::number_of_neighbors(1000));
  EXPECT_EQ(unoriented, 0u);
  for (const Vector_3& n : oriented)
    EXPECT_TRUE(is_unit(n));
}

// Hostile inputs: each gets its documented outcome (README, "Bad input").

TEST(Hostile, AMillionCopiesOfOnePointAreOrientedAlike)
{
  std::vector<Indexed_point> data;
  data.reserve(1000000);
  for (std::size_t i = 0; i < 1000000; ++i)
    data.emplace_back(Point_3(1, 2, 3), Vector_3(0, 0, i % 3 ? 2. : -1.), i);
  const auto first_unoriented = orient(data);
  EXPECT_EQ(first_unoriented, data.end());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < data.size(); ++i)
    differ += !(std::get<1>(data[i]) == std::get<1>(data[0])) || std::get<2>(data[i]) != i;
  EXPECT_EQ(differ, 0u) << "every copy gets the first copy's orientation, in input order";
  EXPECT_TRUE(is_unit(std::get<1>(data[0])));
}

TEST(Hostile, TwoParallelPlanesCloserThanTheSamplingAreOneSheet)
{
  // Closer than any neighbour distance, the planes are one sheet to the method:
  // all normals come out on one side.
  std::mt19937 random(21);
  std::uniform_real_distribution<double> unit(-1., 1.);
  std::vector<Point_3> points;
  std::vector<Vector_3> normals;
  for (int i = 0; i < 4000; ++i)
  {
    points.emplace_back(unit(random), unit(random), i % 2 ? 1e-9 : 0.);
    normals.emplace_back(0, 0, random() % 2 ? 1. : -1.);
  }
  std::size_t unoriented = 1;
  const std::vector<Vector_3> oriented = orienters::contraction_visibility(points, normals, &unoriented);
  EXPECT_EQ(unoriented, 0u);
  expect_one_common_unit_normal(oriented);
}

TEST(Hostile, ThreePointsAreOrientedAlike)
{
  std::vector<Indexed_point> data = {Indexed_point(Point_3(0, 0, 0), Vector_3(0, 0, 1), 0),
                                     Indexed_point(Point_3(1, 0, 0), Vector_3(0, 0, -1), 1),
                                     Indexed_point(Point_3(0, 1, 0), Vector_3(0, 0, 3), 2)};
  EXPECT_EQ(orient(data), data.end());
  for (const Indexed_point& p : data)
    EXPECT_EQ(std::get<1>(p), std::get<1>(data[0])) << "a plane of three points: one side";
  EXPECT_TRUE(is_unit(std::get<1>(data[0])));
}

TEST(Hostile, HugeAndTinyCoordinatesGiveTheSameOrientation)
{
  const shapes::Sample s = shapes::sphere(4000, Point_3(0, 0, 0), 1., 22);
  const std::vector<Vector_3> normals = ground_truth::pca_normals(s.points, 18);
  const std::vector<Vector_3> unit_sphere = orienters::contraction_visibility(s.points, normals);
  for (double scale : {1e300, 1e-300})
  {
    std::vector<Point_3> scaled;
    for (const Point_3& p : s.points)
      scaled.push_back(Point_3(scale * p.x(), scale * p.y(), scale * p.z()));
    std::size_t unoriented = 1;
    const std::vector<Vector_3> oriented = orienters::contraction_visibility(scaled, normals, &unoriented);
    EXPECT_EQ(unoriented, 0u) << scale;
    EXPECT_EQ(orienters::sign_differences(oriented, unit_sphere), 0u) << scale;
  }
}

TEST(Hostile, NaNInEveryNormalLeavesEverythingUnoriented)
{
  const shapes::Sample s = shapes::sphere(500, Point_3(0, 0, 0), 1., 23);
  std::vector<Indexed_point> data =
    orienters::indexed(s.points, std::vector<Vector_3>(s.points.size(), Vector_3(not_a_number, 0, 0)));
  EXPECT_EQ(orient(data), data.begin());
  for (std::size_t i = 0; i < data.size(); ++i)
  {
    EXPECT_EQ(std::get<2>(data[i]), i);
    EXPECT_TRUE(std::isnan(std::get<1>(data[i]).x()));
  }
}

TEST(Hostile, ViewpointsInsideTheShapeOrOnAPointStillOrientEveryPoint)
{
  // From inside, visibility says nothing about the outside: every point is
  // still oriented (unit normal, one of its two signs) and the result is
  // consistent, facing the viewpoint or away from it.
  const shapes::Sample s = shapes::sphere(3000, Point_3(0, 0, 0), 1., 24);
  const std::vector<Vector_3> normals = ground_truth::pca_normals(s.points, 18);
  // The centre, a point inside and exactly the place of the first sample.
  for (const Point_3& viewpoint : {Point_3(0, 0, 0), Point_3(0.2, -0.4, 0.2), s.points[0]})
  {
    std::size_t unoriented = 1;
    const std::vector<Vector_3> oriented = orienters::contraction_visibility(
      s.points, normals, &unoriented, CGAL::parameters::viewpoints(std::vector<Point_3>{viewpoint}));
    EXPECT_EQ(unoriented, 0u) << viewpoint;
    for (std::size_t i = 0; i < oriented.size(); ++i)
    {
      EXPECT_TRUE(is_unit(oriented[i]));
      EXPECT_NEAR(std::abs(oriented[i] * normals[i]), 1., 1e-9);
    }
    EXPECT_GE(ground_truth::consistent_share(oriented, s.true_normals), 0.99) << viewpoint;
  }
}

TEST(Hostile, TheAgreementCheckWithOneOrTwoViewpointsStillOrientsEveryPoint)
{
  // One viewpoint: no second group, the check does nothing. Two: each group is
  // a single view and the groups may disagree; every point is still oriented
  // with a unit normal of one of its two signs.
  const shapes::Sample s = shapes::sphere(3000, Point_3(0, 0, 0), 1., 25);
  const std::vector<Vector_3> normals = ground_truth::pca_normals(s.points, 18);
  const std::vector<Point_3> one = {Point_3(1, 1, 1)};
  std::size_t unoriented = 1;
  EXPECT_EQ(orienters::contraction_visibility(s.points, normals, &unoriented,
                                              CGAL::parameters::viewpoints(one).viewpoint_agreement_threshold(1.)),
            orienters::contraction_visibility(s.points, normals, nullptr, CGAL::parameters::viewpoints(one)));
  EXPECT_EQ(unoriented, 0u);
  const std::vector<Point_3> two = {Point_3(1, 1, 1), Point_3(-1, -1, -1)};
  const std::vector<Vector_3> oriented = orienters::contraction_visibility(
    s.points, normals, &unoriented, CGAL::parameters::viewpoints(two).viewpoint_agreement_threshold(1.));
  EXPECT_EQ(unoriented, 0u);
  for (std::size_t i = 0; i < oriented.size(); ++i)
  {
    EXPECT_TRUE(is_unit(oriented[i]));
    EXPECT_NEAR(std::abs(oriented[i] * normals[i]), 1., 1e-9);
  }
}
