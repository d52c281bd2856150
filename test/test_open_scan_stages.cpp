// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The stages for open scans, each on its own on analytic shapes: the facing
// votes of scanner positions and sensors, the pieces the viewcube sees from
// both sides and the choice between their two readings
// (test_visibility_stages.cpp has the stages before them).

#include "shapes.h"

#include <CGAL/orient_by_contraction_visibility.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace internal = CGAL::Orient_by_contraction_visibility::internal;
using internal::Point;
using internal::Vector;

TEST(ScannerVotes, APointSeenByAScannerVotesForItsSideFacingIt)
{
  const shapes::Sample sphere = shapes::sphere(3000, Point(0, 0, 0), 0.8, 5);
  std::vector<Vector> normals;
  for (std::size_t i = 0; i < sphere.points.size(); ++i)
    normals.push_back(i % 2 ? sphere.true_normals[i] : -sphere.true_normals[i]);
  std::vector<int> facing;
  ASSERT_TRUE(internal::facing_votes<CGAL::Sequential_tag>(
    sphere.points, normals, {Point(0, 0, 3)}, 1., [](std::size_t) { return true; }, facing));
  // Hidden point removal also sees a few points just past the horizon, at grazing angles.
  std::size_t seen = 0, right = 0;
  for (std::size_t i = 0; i < facing.size(); ++i)
  {
    if (facing[i] == 0)
      continue;
    ++seen;
    const Vector to_scanner = Point(0, 0, 3) - sphere.points[i];
    const double cosine = sphere.true_normals[i] * to_scanner / std::sqrt(to_scanner.squared_length());
    if (facing[i] == (i % 2 ? 1 : -1))
      ++right;
    else
      EXPECT_LT(cosine, 0.2) << i << " is not at a grazing angle";
  }
  EXPECT_GT(seen, sphere.points.size() / 4);
  EXPECT_GE(double(right), 0.9 * double(seen));

  // A sensor per point, on the outside: every side vote says outward, weighted.
  std::vector<Point> sensors;
  for (std::size_t i = 0; i < sphere.points.size(); ++i)
    sensors.push_back(sphere.points[i] + 2. * sphere.true_normals[i]);
  std::vector<double> side(sphere.points.size(), 0.);
  internal::add_facing_votes(internal::sensor_votes(normals, sphere.points, sensors), {}, 3., side);
  for (std::size_t i = 0; i < side.size(); ++i)
    EXPECT_EQ(side[i], i % 2 ? 3. : -3.) << i;
  // So the scanners' facing votes are not needed, unless a sensor gives no vote.
  EXPECT_FALSE(internal::some_point_lacks_a_sensor_vote(internal::sensor_votes(normals, sphere.points, sensors)));
  EXPECT_TRUE(internal::some_point_lacks_a_sensor_vote(internal::sensor_votes(normals, sphere.points, {})));
  EXPECT_FALSE(internal::some_point_lacks_a_sensor_vote(internal::sensor_votes({}, {}, {}))) << "no point";
  std::vector<Point> on_a_point(sensors);
  on_a_point[7] = sphere.points[7];
  const std::vector<int> own_on_a_point = internal::sensor_votes(normals, sphere.points, on_a_point);
  EXPECT_EQ(own_on_a_point[7], 0);
  EXPECT_TRUE(internal::some_point_lacks_a_sensor_vote(own_on_a_point));

  // Scanners that see each point from behind (a thin sheet) do not outvote the sensor that took it;
  // a point without a finite sensor position keeps their votes.
  std::vector<int> against(sphere.points.size());
  for (std::size_t i = 0; i < against.size(); ++i)
    against[i] = i % 2 ? -2 : 2;
  sensors[0] = Point(std::numeric_limits<double>::quiet_NaN(), 0., 0.);
  const std::vector<int> own = internal::sensor_votes(normals, sphere.points, sensors);
  EXPECT_EQ(own[0], 0);
  EXPECT_TRUE(internal::some_point_lacks_a_sensor_vote(own));
  side.assign(sphere.points.size(), 0.);
  internal::add_facing_votes(own, against, 3., side);
  EXPECT_EQ(side[0], 6.);
  for (std::size_t i = 1; i < side.size(); ++i)
    EXPECT_EQ(side[i], i % 2 ? 3. : -3.) << i;
}

namespace {

/// Sides_seen of `points` with its viewcube votes, the contraction left out.
std::vector<char> open_pieces_of(const std::vector<Point>& points, const std::vector<Vector>& normals,
                                 std::vector<double>* upper_side_votes = nullptr)
{
  const std::vector<std::size_t> component(points.size(), 0);
  const std::vector<Point> viewpoints = internal::viewcube_viewpoints();
  const internal::Neighborhoods neighborhoods =
    internal::tangential_neighborhoods<CGAL::Sequential_tag>(points, normals, 10);
  internal::Sides_seen sides(points, normals, neighborhoods.graph, component, 1, viewpoints);
  std::vector<int> votes;
  EXPECT_TRUE(internal::visibility_votes<CGAL::Sequential_tag>(
    points, points, viewpoints, 1., 1., [](std::size_t) { return true; }, votes, {}, nullptr,
    [&](std::size_t view, const std::vector<char>& visible) { sides.add_view(view, visible); }));
  const std::vector<char> open =
    internal::pieces_above(sides.two_sided_shares(), internal::open_piece_two_sided_share);
  if (upper_side_votes)
  {
    upper_side_votes->assign(points.size(), 0.);
    sides.vote_from_upper_side(open, 2., *upper_side_votes);
  }
  return open;
}

} // namespace

TEST(OpenPieces, ASphereIsClosedAndASheetOpenAndVotedFromAbove)
{
  const shapes::Sample sphere = shapes::sphere(3000, Point(0, 0, 0), 0.8, 5);
  EXPECT_EQ(open_pieces_of(sphere.points, sphere.true_normals), std::vector<char>{0});

  const shapes::Sample sheet = shapes::wavy_sheet(3000, 0.1, 0., 2);
  std::vector<Vector> normals;
  for (std::size_t i = 0; i < sheet.points.size(); ++i)
    normals.push_back(i % 2 ? sheet.true_normals[i] : -sheet.true_normals[i]);
  std::vector<double> side;
  EXPECT_EQ(open_pieces_of(sheet.points, normals, &side), std::vector<char>{1});
  std::size_t voted = 0, up = 0;
  for (std::size_t i = 0; i < side.size(); ++i)
    if (side[i] != 0.)
    {
      ++voted;
      up += (side[i] > 0.) == (i % 2 == 1); // a positive vote keeps the input normal
    }
  EXPECT_GT(voted, sheet.points.size() * 9 / 10);
  EXPECT_GE(up, voted * 99 / 100) << "the views above the sheet vote for its upper side";
}

TEST(OpenPieces, AnOpenPieceIsTurnedToItsConvexSide)
{
  // A cap contracted toward its centre of curvature, oriented toward it: turned.
  const shapes::Sample cap = shapes::sphere(2000, Point(0, 0, 0), 1., 3, true);
  std::vector<Point> contracted;
  std::vector<Vector> inward;
  for (std::size_t i = 0; i < cap.points.size(); ++i)
  {
    contracted.push_back(CGAL::ORIGIN + 0.98 * (cap.points[i] - CGAL::ORIGIN));
    inward.push_back(-cap.true_normals[i]);
  }
  const std::vector<std::size_t> component(cap.points.size(), 0);
  std::vector<Vector> oriented = inward;
  internal::turn_to_convex_side(cap.points, contracted, component, {0}, oriented);
  EXPECT_EQ(oriented, inward) << "a closed piece is left as it is";
  internal::turn_to_convex_side(cap.points, contracted, component, {1}, oriented);
  for (std::size_t i = 0; i < oriented.size(); ++i)
    EXPECT_EQ(oriented[i], cap.true_normals[i]);
  internal::turn_to_convex_side(cap.points, contracted, component, {1}, oriented);
  EXPECT_EQ(oriented, cap.true_normals) << "the convex side stays";
}

TEST(OpenPieces, TheNeighboursCentroidsTurnAnOpenPieceToItsConvexSide)
{
  // Without a contraction: the centroids of a cap's neighbours lie toward its centre of curvature.
  const shapes::Sample cap = shapes::sphere(2000, Point(0, 0, 0), 1., 3, true);
  std::vector<Vector> inward;
  for (const Vector& n : cap.true_normals)
    inward.push_back(-n);
  const internal::Neighborhoods nb =
    internal::tangential_neighborhoods<CGAL::Sequential_tag>(cap.points, inward, 10);
  const std::vector<Point> centroids = internal::neighbour_centroids(nb.graph, cap.points);
  ASSERT_EQ(centroids.size(), cap.points.size());
  std::size_t inside = 0;
  for (const Point& c : centroids)
    inside += (c - CGAL::ORIGIN).squared_length() < 1.;
  EXPECT_GT(inside, cap.points.size() * 9 / 10);
  std::vector<Vector> oriented = inward;
  internal::turn_to_convex_side(cap.points, centroids, std::vector<std::size_t>(cap.points.size(), 0), {1},
                                oriented);
  EXPECT_EQ(oriented, cap.true_normals);
}

TEST(OpenPieces, APieceReadBothWaysKeepsTheReadingOfFewerDisagreements)
{
  EXPECT_EQ(internal::pieces_above({0.1, 0.15, 0.2}, internal::open_piece_candidate_share),
            (std::vector<char>{0, 0, 1}));
  // Three pieces of two points, each joined by a reliable edge; the candidate agrees on each, the result on none.
  const std::vector<std::pair<std::size_t, std::size_t> > edges{{0, 1}, {2, 3}, {4, 5}};
  const std::vector<std::size_t> component{0, 0, 1, 1, 2, 2};
  const Vector up(0, 0, 1);
  const std::vector<Vector> candidate(6, up);
  std::vector<Vector> oriented{up, -up, up, -up, up, up};
  internal::keep_fewer_disagreements(edges, component, {1, 0, 1}, candidate, 1., oriented);
  EXPECT_EQ(oriented, (std::vector<Vector>{up, up, up, -up, up, up}))
    << "the flagged piece that disagrees takes the candidate, the piece not flagged keeps its result";
  const std::vector<Vector> flipped(6, -up);
  internal::keep_fewer_disagreements(edges, component, {1, 1, 1}, flipped, 1., oriented);
  EXPECT_EQ(oriented, (std::vector<Vector>{up, up, -up, -up, up, up}))
    << "as many disagreements (none) keep the result";
}

TEST(OpenPieces, AFlatPieceInOneLayerIsFoundAndAThinClosedPlateIsNot)
{
  // Piece 0: a noisy wavy sheet, flat and in one layer. Piece 1: a closed plate 0.02 thick, flatter
  // still, whose two faces stand over each other. Piece 2: a sphere, not flat.
  const shapes::Sample sheet = shapes::wavy_sheet(3000, 0.1, 0.01, 3), plate = shapes::plate(3000, 0.02, 9);
  const shapes::Sample sphere = shapes::sphere(3000, Point(5, 5, 5), 0.8, 5);
  const shapes::Sample all = shapes::join(shapes::join(sheet, plate), sphere);
  std::vector<std::size_t> component(all.points.size(), 0);
  for (std::size_t i = sheet.points.size(); i < all.points.size(); ++i)
    component[i] = i < sheet.points.size() + plate.points.size() ? 1 : 2;
  const std::vector<internal::Piece_plane> planes = internal::piece_planes(all.points, component, 3);
  ASSERT_EQ(planes.size(), 3u);
  EXPECT_LT(planes[0].thinness, internal::flat_piece_thinness);
  EXPECT_LT(planes[1].thinness, planes[0].thinness);
  EXPECT_GT(planes[2].thinness, 0.9);
  EXPECT_NEAR(std::abs(planes[1].normal.z()), 1., 1e-6) << "the plate's mean plane is z = 0";
  const double extent =
    internal::tangential_neighborhoods<CGAL::Sequential_tag>(sheet.points, sheet.true_normals, 10).mean_extent;
  EXPECT_EQ(internal::single_layer_pieces(all.points, component, planes, extent), (std::vector<char>{1, 0, 0}));
}

TEST(OpenPieces, AFewPointsTellNothingAboutTheirLayers)
{
  // 40 points of a plane: fewer cells of enough points than layer_cells_enough.
  std::vector<Point> points;
  for (int k = 0; k < 40; ++k)
    points.emplace_back(0.1 * (k % 8), 0.1 * (k / 8), 0.);
  const std::vector<std::size_t> component(points.size(), 0);
  const std::vector<internal::Piece_plane> planes = internal::piece_planes(points, component, 1);
  EXPECT_EQ(planes[0].thinness, 0.);
  EXPECT_EQ(internal::single_layer_pieces(points, component, planes, 0.1), std::vector<char>{0});
  EXPECT_EQ(internal::single_layer_pieces(points, component, planes, 0.), std::vector<char>{0}) << "no extent";
  EXPECT_EQ(internal::single_layer_pieces(points, component, planes, 1e-300), std::vector<char>{0})
    << "cells far too many to number: a few clamped cells";
}

TEST(OpenPieces, ACandidateMustDisagreeFactorTimesLessToBeKept)
{
  // One piece: the result disagrees on 80 edges (one edge listed 80 times), the candidate on 1.
  std::vector<std::pair<std::size_t, std::size_t> > edges(80, {0, 1});
  edges.emplace_back(2, 3);
  const std::vector<std::size_t> component(4, 0);
  const Vector up(0, 0, 1);
  const std::vector<Vector> result{up, -up, up, up}, candidate{up, up, up, -up};
  std::vector<Vector> oriented = result;
  internal::keep_fewer_disagreements(edges, component, {1}, candidate, 80., oriented);
  EXPECT_EQ(oriented, result) << "80 times 1 is not fewer than 80";
  internal::keep_fewer_disagreements(edges, component, {1}, candidate, 40., oriented);
  EXPECT_EQ(oriented, candidate);
}
