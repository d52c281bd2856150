// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The stages up to the visibility votes, each on its own on analytic shapes:
// the merge of exact duplicates, normalization, neighbourhoods, Laplacian, contraction and the normals'
// ends, hidden point removal, visibility votes, and the viewpoint groups'
// votes of undecided pieces (test_open_scan_stages.cpp has the scanners' votes
// and the pieces seen from both sides, test_smoothing_stages.cpp the stages
// after the votes).

#include "normalized_points.h"
#include "shapes.h"

#include <CGAL/orient_by_contraction_visibility.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>

namespace internal = CGAL::Orient_by_contraction_visibility::internal;
using internal::Point;
using internal::Vector;
using test_support::normalized;
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > Solver_traits;

namespace {

/// Points with a vote, and those of them that the votes orient outward.
struct Voted_points
{
  std::size_t voted = 0, right = 0;
};

/// A sphere with an idealised contraction (every point moved 2 % toward the
/// centre) and unoriented normals flipped on every other point.
struct Contracted_sphere
{
  shapes::Sample sphere;
  std::vector<Point> contracted;
  std::vector<Vector> unoriented;

  Voted_points count_voted(const std::vector<int>& votes) const
  {
    const std::vector<Vector> oriented =
      internal::orient_by_side_votes(unoriented, internal::side_votes(unoriented, sphere.points, contracted, votes));
    Voted_points count;
    for (std::size_t i = 0; i < votes.size(); ++i)
      if (votes[i] != 0)
      {
        ++count.voted;
        count.right += oriented[i] * sphere.true_normals[i] > 0.;
      }
    return count;
  }
};

Contracted_sphere contracted_sphere()
{
  Contracted_sphere s;
  s.sphere = shapes::sphere(3000, Point(0, 0, 0), 0.8, 5);
  for (std::size_t i = 0; i < s.sphere.points.size(); ++i)
  {
    s.contracted.push_back(CGAL::ORIGIN + 0.98 * (s.sphere.points[i] - CGAL::ORIGIN));
    s.unoriented.push_back(i % 2 ? s.sphere.true_normals[i] : -s.sphere.true_normals[i]);
  }
  return s;
}

double bbox_diagonal(const std::vector<Point>& points)
{
  const CGAL::Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
  return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                   CGAL::square(box.zmax() - box.zmin()));
}

} // namespace

TEST(UniquePoints, LocationsAreNumberedInOrderOfFirstAppearance)
{
  // 20,000 points on 2,197 locations, a zero of either sign (the same
  // location), and a reference that numbers each location when it first meets it.
  std::mt19937 random(12);
  std::uniform_int_distribution<int> grid(-6, 6);
  std::vector<std::array<double, 3> > coordinates;
  for (int t = 0; t < 20000; ++t)
  {
    std::array<double, 3> c = {{0.25 * grid(random), 0.5 * grid(random), double(grid(random))}};
    if (c[0] == 0. && t % 2)
      c[0] = -0.;
    coordinates.push_back(c);
  }
  std::map<std::array<double, 3>, std::size_t> location_of;
  std::vector<std::size_t> expected;
  for (const std::array<double, 3>& c : coordinates)
    expected.push_back(location_of.emplace(c, location_of.size()).first->second);
  ASSERT_LT(location_of.size(), coordinates.size() / 2) << "the grid must repeat locations";
  for (bool parallel : {false, true})
  {
    std::vector<std::size_t> representative;
    const std::size_t locations = parallel
                                    ? internal::merge_duplicates<CGAL::Parallel_tag>(coordinates, representative)
                                    : internal::merge_duplicates<CGAL::Sequential_tag>(coordinates, representative);
    EXPECT_EQ(locations, location_of.size());
    EXPECT_EQ(representative, expected);
  }
}

TEST(Normalization, CentresTheBoxAndScalesItsDiagonalTo1_6)
{
  for (double offset : {0., 1e6, -3e12})
    for (double size : {1e-300, 1e-3, 1., 1e300})
    {
      const std::vector<Point> points = {Point(offset, offset, offset),
                                         Point(offset + size, offset + 2 * size, offset),
                                         Point(offset + size / 2, offset, offset + 3 * size)};
      if (offset != 0. && size < 1e-3 * std::abs(offset))
        continue; // not representable around that offset
      const std::vector<Point> frame = normalized(points);
      const CGAL::Bbox_3 box = CGAL::bbox_3(frame.begin(), frame.end());
      EXPECT_NEAR(bbox_diagonal(frame), internal::normalized_diagonal, 1e-9) << offset << " " << size;
      EXPECT_NEAR(box.xmin() + box.xmax(), 0., 1e-9);
      EXPECT_NEAR(box.ymin() + box.ymax(), 0., 1e-9);
      EXPECT_NEAR(box.zmin() + box.zmax(), 0., 1e-9);
    }
}

TEST(Normalization, IdenticalPointsStayFinite)
{
  const std::vector<Point> frame = normalized(std::vector<Point>(5, Point(7, 7, 7)));
  for (const Point& p : frame)
    EXPECT_EQ(p, CGAL::ORIGIN);
}

TEST(Neighborhoods, TangentialDistanceFavoursTheTangentPlane)
{
  const Vector up(0, 0, 1);
  // Same distance, one neighbour in the tangent plane, one straight above.
  const double tangential = internal::tangential_distance(Point(0, 0, 0), up, Point(0.01, 0, 0), up);
  const double across = internal::tangential_distance(Point(0, 0, 0), up, Point(0, 0, 0.01), up);
  EXPECT_LT(tangential, across);
  // Signs of the normals do not matter.
  EXPECT_DOUBLE_EQ(tangential, internal::tangential_distance(Point(0, 0, 0), up, Point(0.01, 0, 0), -up));
}

TEST(Neighborhoods, Eq3FilterDropsNeighboursOnANearbySheet)
{
  // Two parallel sheets closer than the sampling step along x: plain kNN links them, eq. 3 mostly does not.
  std::vector<Point> points;
  std::vector<Vector> normals;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j)
      for (double z : {0., 0.012})
      {
        points.emplace_back(i * 0.02, j * 0.01, z);
        normals.emplace_back(0, 0, 1);
      }
  const internal::Neighborhoods nb = internal::tangential_neighborhoods<CGAL::Sequential_tag>(points, normals, 10);
  std::size_t across = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (const std::size_t* j = nb.graph.begin(i); j != nb.graph.end(i); ++j)
      if (points[i].z() != points[*j].z())
        ++across;
  EXPECT_LT(double(across), 0.02 * double(nb.graph.neighbors.size()));
  EXPECT_GT(nb.mean_extent, 0.);
}

TEST(Neighborhoods, GraphIsSymmetricAndComponentsAreSeparated)
{
  shapes::Sample two =
    shapes::join(shapes::sphere(800, Point(0, 0, 0), 1., 1), shapes::sphere(800, Point(5, 0, 0), 1., 2));
  const internal::Neighborhoods nb =
    internal::tangential_neighborhoods<CGAL::Sequential_tag>(two.points, two.true_normals, 10);
  for (std::size_t i = 0; i < two.points.size(); ++i)
  {
    EXPECT_GE(nb.graph.degree(i), internal::kept_neighbors(10));
    for (const std::size_t* j = nb.graph.begin(i); j != nb.graph.end(i); ++j)
    {
      EXPECT_NE(*j, i);
      EXPECT_TRUE(std::binary_search(nb.graph.begin(*j), nb.graph.end(*j), i));
    }
  }
  std::size_t count = 0;
  const std::vector<std::size_t> component = internal::label_components(
    nb.graph, [](std::size_t, std::size_t) { return true; }, count);
  EXPECT_EQ(count, 2u);
  EXPECT_NE(component.front(), component.back());
}

TEST(Neighborhoods, TheGraphOfSomePiecesKeepsTheirEdgesRenumbered)
{
  // Three spheres, the middle one left out: the graph of the other two is theirs, numbered by rank.
  shapes::Sample three = shapes::join(
    shapes::join(shapes::sphere(500, Point(0, 0, 0), 1., 1), shapes::sphere(500, Point(5, 0, 0), 1., 2)),
    shapes::sphere(500, Point(10, 0, 0), 1., 3));
  const internal::Neighborhoods nb =
    internal::tangential_neighborhoods<CGAL::Sequential_tag>(three.points, three.true_normals, 10);
  std::size_t count = 0;
  const std::vector<std::size_t> component = internal::label_components(
    nb.graph, [](std::size_t, std::size_t) { return true; }, count);
  ASSERT_EQ(count, 3u);
  std::vector<char> pieces(3, 1);
  pieces[component[500]] = 0;
  const internal::Graph_of_pieces sub = internal::graph_of_pieces(nb.graph, component, pieces);
  ASSERT_EQ(sub.points.size(), 1000u);
  ASSERT_EQ(sub.graph.number_of_points(), 1000u);
  for (std::size_t t = 0; t < sub.points.size(); ++t)
  {
    const std::size_t i = sub.points[t];
    EXPECT_NE(component[i], component[500]);
    ASSERT_EQ(sub.graph.degree(t), nb.graph.degree(i));
    for (std::size_t k = 0; k < sub.graph.degree(t); ++k)
      EXPECT_EQ(sub.points[sub.graph.begin(t)[k]], nb.graph.begin(i)[k]);
  }
  // No piece: no point, an empty graph.
  const internal::Graph_of_pieces none = internal::graph_of_pieces(nb.graph, component, std::vector<char>(3, 0));
  EXPECT_TRUE(none.points.empty());
  EXPECT_EQ(none.graph.number_of_points(), 0u);
}

TEST(Contraction, MovesSpherePointsInwardOnAverage)
{
  const shapes::Sample sphere = shapes::sphere(4000, Point(0, 0, 0), 1., 3);
  const std::vector<Point> points = normalized(sphere.points);
  const internal::Neighborhoods nb =
    internal::tangential_neighborhoods<CGAL::Sequential_tag>(points, sphere.true_normals, 10);
  internal::Screened_laplacian_solver<Solver_traits> solver(internal::combinatorial_laplacian(nb.graph),
                                                            Solver_traits());
  std::vector<Point> contracted;
  ASSERT_TRUE(internal::contract_points(solver, points, 1. / (5. * nb.mean_extent), 2., contracted));
  double radial_shift = 0.;
  for (std::size_t i = 0; i < points.size(); ++i)
    radial_shift += std::sqrt((points[i] - CGAL::ORIGIN).squared_length()) -
                    std::sqrt((contracted[i] - CGAL::ORIGIN).squared_length());
  EXPECT_GT(radial_shift / double(points.size()), 0.);
}

TEST(HiddenPointRemoval, SeesTheNearHemisphereOnly)
{
  const shapes::Sample sphere = shapes::sphere(3000, Point(0, 0, 0), 0.5, 4);
  std::vector<char> visible;
  ASSERT_TRUE(internal::mark_visible_points(sphere.points, Point(0, 0, 3), 1., visible));
  std::size_t near_seen = 0, near = 0, far_seen = 0;
  for (std::size_t i = 0; i < sphere.points.size(); ++i)
  {
    const double z = sphere.points[i].z();
    if (z > 0.25)
    {
      ++near;
      near_seen += visible[i];
    }
    if (z < -0.1)
      far_seen += visible[i];
  }
  EXPECT_GT(double(near_seen), 0.9 * double(near));
  EXPECT_EQ(far_seen, 0u);
}

TEST(HiddenPointRemoval, BuffersKeptFromAnotherViewChangeNothing)
{
  // Buffers last used on a larger set from another viewpoint, then on a
  // degenerate one, see what fresh buffers see.
  const shapes::Sample large = shapes::sphere(5000, Point(0.1, 0, 0), 0.6, 5);
  const shapes::Sample sphere = shapes::sphere(3000, Point(0, 0, 0), 0.5, 4);
  internal::Hull_buffers buffers;
  std::vector<char> fresh, kept;
  ASSERT_TRUE(internal::mark_visible_points(large.points, Point(2, 1, -1), 1., kept, buffers));
  EXPECT_FALSE(
    internal::mark_visible_points(std::vector<Point>(4, Point(1, 1, 1)), Point(1, 1, 1), 1., kept, buffers));
  for (const Point& viewpoint : {Point(0, 0, 3), Point(-2, 2, 2)})
  {
    ASSERT_TRUE(internal::mark_visible_points(sphere.points, viewpoint, 1., fresh));
    ASSERT_TRUE(internal::mark_visible_points(sphere.points, viewpoint, 1., kept, buffers));
    EXPECT_EQ(kept, fresh);
    EXPECT_GT(std::count(kept.begin(), kept.end(), 1), 500);
  }
}

TEST(HiddenPointRemoval, DegenerateSetsDoNotThrow)
{
  std::vector<char> visible;
  const std::vector<Point> coincident(4, Point(1, 1, 1));
  EXPECT_FALSE(internal::mark_visible_points(coincident, Point(1, 1, 1), 1., visible));
  EXPECT_EQ(visible, std::vector<char>(4, 0));
  const std::vector<Point> collinear = {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0)};
  internal::mark_visible_points(collinear, Point(-1, 0, 0), 1., visible);
  EXPECT_EQ(visible.size(), 3u);
}

TEST(HiddenPointRemoval, TheFilteredDistanceComparisonAnswersAsTheExactOne)
{
  // Random planes and points from 1e-120 to 1e120, points rounded onto the
  // plane (where the filter cannot decide), repeated points, points a hair
  // off the plane: wherever the filter answers, it answers as CGAL's exact
  // predicate.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(-1., 1.);
  const internal::Hull_traits traits;
  const internal::Hull_traits::Less_signed_distance_to_plane_3 filtered =
    traits.less_signed_distance_to_plane_3_object();
  const internal::Kernel::Less_signed_distance_to_plane_3 exact;
  std::size_t cases = 0, smaller = 0, mismatches = 0;
  for (double scale : {1e-120, 1e-98, 1e-10, 1., 1e10, 1e101, 1e120})
    for (int t = 0; t < 20000; ++t)
    {
      const auto random_point = [&] {
        return Point(scale * unit(random), scale * unit(random), scale * unit(random));
      };
      const Point a = random_point(), b = random_point(), c = random_point();
      const auto on_plane = [&] {
        const double s = unit(random), u = unit(random);
        return a + s * (b - a) + u * (c - a);
      };
      Point p = random_point(), q = random_point();
      if (t % 4 == 1)
      {
        p = on_plane();
        q = on_plane();
      }
      else if (t % 4 == 2)
        q = p;
      else if (t % 4 == 3)
      {
        p = on_plane();
        q = p + 1e-15 * CGAL::cross_product(b - a, c - a) / scale;
      }
      const bool expected = exact(a, b, c, p, q);
      mismatches += filtered(traits.construct_plane_3_object()(a, b, c), p, q) != expected;
      smaller += expected;
      ++cases;
    }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(smaller, cases / 10);
  EXPECT_LT(smaller, cases - cases / 10);
}

TEST(HiddenPointRemoval, TheHullTraitsFindTheVerticesOfCgalsOwnHull)
{
  // Random points, a sphere's sample (all on the hull), a cube's surface grid
  // (many coplanar points: exact ties) and the flipped points of a view.
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(-1., 1.);
  std::vector<std::vector<Point> > sets(4);
  for (int t = 0; t < 5000; ++t)
    sets[0].emplace_back(unit(random), unit(random), unit(random));
  sets[1] = shapes::sphere(3000, Point(0, 0, 0), 1., 6).points;
  for (int x = 0; x <= 12; ++x)
    for (int y = 0; y <= 12; ++y)
      for (int z = 0; z <= 12; ++z)
        if (x % 12 == 0 || y % 12 == 0 || z % 12 == 0)
          sets[2].emplace_back(x, y, z);
  ASSERT_TRUE(internal::flipped_through_sphere(shapes::sphere(3000, Point(0, 0, 0), 0.5, 4).points, Point(0, 0, 3),
                                               1., sets[3]));
  for (const std::vector<Point>& points : sets)
  {
    std::vector<std::size_t> indices(points.size()), ours, cgal;
    std::iota(indices.begin(), indices.end(), std::size_t(0));
    CGAL::extreme_points_3(
      indices, std::back_inserter(ours),
      CGAL::make_extreme_points_traits_adapter(CGAL::make_property_map(points), internal::Hull_traits()));
    CGAL::extreme_points_3(indices, std::back_inserter(cgal),
                           CGAL::make_extreme_points_traits_adapter(CGAL::make_property_map(points)));
    std::sort(ours.begin(), ours.end());
    std::sort(cgal.begin(), cgal.end());
    EXPECT_EQ(ours, cgal);
    EXPECT_GE(ours.size(), 8u);
  }
}

TEST(HiddenPointRemoval, ThePointsLeftOutOfTheHullAreNeverItsVertices)
{
  // The contracted sphere (points and their contracted copies, as the views
  // see them), a noisy torus, a thin plate, a wavy sheet, a random cloud and
  // a cube's surface grid (exact ties), seen from the 26 points of the
  // viewcube, from near the shapes and from inside them: the hull of the
  // points possible_hull_vertices() keeps has the vertices of the hull of all.
  const Contracted_sphere contracted = contracted_sphere();
  std::vector<std::vector<Point> > sets(6);
  sets[0] = contracted.sphere.points;
  sets[0].insert(sets[0].end(), contracted.contracted.begin(), contracted.contracted.end());
  sets[1] = shapes::torus(4000, Point(0, 0, 0), 0.6, 0.2, 3).points;
  std::mt19937 random(9);
  std::uniform_real_distribution<double> unit(-1., 1.);
  for (Point& p : sets[1])
    p = p + 0.01 * Vector(unit(random), unit(random), unit(random));
  sets[2] = shapes::plate(4000, 0.02, 4).points;
  sets[3] = shapes::wavy_sheet(4000, 0.1, 0.01, 5).points;
  for (int t = 0; t < 4000; ++t)
    sets[4].emplace_back(unit(random), unit(random), unit(random));
  for (int x = 0; x <= 20; ++x)
    for (int y = 0; y <= 20; ++y)
      for (int z = 0; z <= 20; ++z)
        if (x % 20 == 0 || y % 20 == 0 || z % 20 == 0)
          sets[5].emplace_back(0.05 * x - 0.5, 0.05 * y - 0.5, 0.05 * z - 0.5);
  std::vector<Point> viewpoints = internal::viewcube_viewpoints(26);
  viewpoints.emplace_back(0.1, 0.2, 0.95);
  viewpoints.emplace_back(0.01, 0.02, 0.03);
  const auto hull_vertices = [](const std::vector<Point>& flipped, std::vector<std::size_t> indices) {
    indices.push_back(flipped.size() - 1); // the viewpoint, at the origin
    std::vector<std::size_t> vertices;
    CGAL::extreme_points_3(
      indices, std::back_inserter(vertices),
      CGAL::make_extreme_points_traits_adapter(CGAL::make_property_map(flipped), internal::Hull_traits()));
    std::sort(vertices.begin(), vertices.end());
    return vertices;
  };
  for (std::size_t set = 0; set < sets.size(); ++set)
    for (std::size_t view = 0; view < viewpoints.size(); ++view)
    {
      const std::vector<Point>& points = sets[set];
      std::vector<Point> flipped;
      ASSERT_TRUE(internal::flipped_through_sphere(points, viewpoints[view], 1., flipped));
      std::vector<std::size_t> all(points.size());
      std::iota(all.begin(), all.end(), std::size_t(0));
      flipped.push_back(CGAL::ORIGIN);
      const std::vector<std::size_t> kept = internal::possible_hull_vertices(flipped, all);
      EXPECT_EQ(hull_vertices(flipped, kept), hull_vertices(flipped, all)) << "set " << set << ", view " << view;
      // The test has something to check: seen from the viewcube, most of the contracted sphere is left out.
      if (set == 0 && view < 26)
        EXPECT_LT(kept.size(), all.size() / 2) << "view " << view;
    }
  // Far beyond the normalized frame's lengths, where the margins could underflow or overflow, none is left out.
  for (double scale : {1e-60, 1e60})
  {
    std::vector<Point> flipped;
    ASSERT_TRUE(internal::flipped_through_sphere(sets[0], viewpoints[0], 1., flipped));
    for (Point& p : flipped)
      p = CGAL::ORIGIN + scale * (p - CGAL::ORIGIN);
    std::vector<std::size_t> all(flipped.size());
    std::iota(all.begin(), all.end(), std::size_t(0));
    EXPECT_EQ(internal::possible_hull_vertices(flipped, all), all) << scale;
  }
}

TEST(VisibilityVoting, VotesAndContractionVectorsOrientASphereOutward)
{
  const Contracted_sphere s = contracted_sphere();
  std::vector<int> votes;
  ASSERT_TRUE(internal::visibility_votes<CGAL::Sequential_tag>(
    s.sphere.points, s.contracted, internal::viewcube_viewpoints(), 1., 1., [](std::size_t) { return true; },
    votes));
  for (int vote : votes)
    EXPECT_GE(vote, 0) << "a contracted point inside the sphere was seen";
  const Voted_points count = s.count_voted(votes);
  EXPECT_GT(count.voted, s.sphere.points.size() / 2);
  EXPECT_EQ(count.right, count.voted);
  // As side votes: positive exactly where N_vv keeps the input normal.
  const std::vector<double> side = internal::side_votes(s.unoriented, s.sphere.points, s.contracted, votes);
  for (std::size_t i = 0; i < side.size(); ++i)
    if (votes[i] != 0)
      EXPECT_EQ(side[i] > 0., s.unoriented[i] * s.sphere.true_normals[i] > 0.) << i;
}

TEST(NormalEnds, TheEndsLieAlongEachNormalAtTheOffset)
{
  const std::vector<Point> points{Point(0, 0, 0), Point(1, 2, 3), Point(4, 4, 4)};
  const std::vector<Vector> normals{Vector(0, 0, 2), Vector(-3, 0, 0), Vector(0, 0, 0)};
  std::vector<Point> front, back;
  internal::normal_ends(points, normals, 0.5, front, back);
  ASSERT_EQ(front.size(), 3u);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(front[0], Point(0, 0, 0.5));
  EXPECT_EQ(back[0], Point(0, 0, -0.5));
  EXPECT_EQ(front[1], Point(0.5, 2, 3));
  EXPECT_EQ(back[1], Point(1.5, 2, 3));
  EXPECT_EQ(front[2], points[2]) << "a zero normal has no ends";
  EXPECT_EQ(back[2], points[2]);
}

TEST(VisibilityVoting, TheEndsOfEachNormalOrientASphereOutward)
{
  // Whatever the sign of its normal, a point of a sphere is seen by its outer end.
  const Contracted_sphere s = contracted_sphere();
  std::vector<Point> front, back;
  internal::normal_ends(s.sphere.points, s.unoriented, 0.01, front, back);
  std::vector<int> votes;
  ASSERT_TRUE(internal::visibility_votes<CGAL::Sequential_tag>(
    front, back, internal::viewcube_viewpoints(), 1., 1., [](std::size_t) { return true; }, votes));
  const std::vector<Vector> oriented =
    internal::orient_by_side_votes(s.unoriented, internal::side_votes(s.unoriented, front, back, votes));
  std::size_t voted = 0, right = 0;
  for (std::size_t i = 0; i < votes.size(); ++i)
    if (votes[i] != 0)
    {
      ++voted;
      right += oriented[i] * s.sphere.true_normals[i] > 0.;
    }
  EXPECT_GT(voted, s.sphere.points.size() / 2);
  EXPECT_EQ(right, voted) << "an inner end was seen";
}

TEST(VisibilityVoting, CancelStopsBetweenRounds)
{
  const shapes::Sample sphere = shapes::sphere(500, Point(0, 0, 0), 0.8, 6);
  std::vector<int> votes;
  std::size_t calls = 0;
  EXPECT_FALSE(internal::visibility_votes<CGAL::Sequential_tag>(
    sphere.points, sphere.points, internal::viewcube_viewpoints(), 1., 1., [&](std::size_t) { return ++calls < 3; },
    votes));
  EXPECT_EQ(calls, 3u);
}

TEST(UndecidedPieces, TheViewcubeSplitsIntoFacesAndCornersAGivenRangeByParity)
{
  EXPECT_EQ(internal::viewpoint_groups(14, true),
            (std::vector<std::size_t>{0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1}));
  EXPECT_EQ(internal::viewpoint_groups(5, false), (std::vector<std::size_t>{0, 1, 0, 1, 0}));
}

TEST(UndecidedPieces, GroupVotesAddUpToTheVotesAndEachGroupAloneOrientsASphere)
{
  const Contracted_sphere s = contracted_sphere();
  std::vector<int> votes;
  std::vector<std::vector<int> > group_votes;
  ASSERT_TRUE(internal::visibility_votes<CGAL::Sequential_tag>(
    s.sphere.points, s.contracted, internal::viewcube_viewpoints(), 1., 1., [](std::size_t) { return true; }, votes,
    internal::viewpoint_groups(14, true), &group_votes));
  ASSERT_EQ(group_votes.size(), 2u);
  for (std::size_t i = 0; i < votes.size(); ++i)
    EXPECT_EQ(group_votes[0][i] + group_votes[1][i], votes[i]) << i;
  for (const std::vector<int>& group : group_votes)
  {
    // Fewer viewpoints see more points at grazing angles, where HPR may see a contracted point.
    const Voted_points count = s.count_voted(group);
    EXPECT_GT(count.voted, s.sphere.points.size() / 3);
    EXPECT_GE(double(count.right), 0.99 * double(count.voted));
  }
}
