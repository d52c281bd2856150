// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The stages after the visibility votes, each on its own on analytic shapes:
// confidence smoothing, majority regions, consistency selection and the
// confidence scales it leaves unsolved, and the agreement and spanning tree of
// undecided pieces (test_visibility_stages.cpp has the stages up to the votes,
// test_large_set_stages.cpp the solved subset and the views' samples).

#include "flipped_sphere.h"
#include "normalized_points.h"
#include "orienters.h"
#include "shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace internal = CGAL::Orient_by_contraction_visibility::internal;
using internal::Point;
using internal::Vector;
using test_support::capped_sphere;
using test_support::coordinates_of;
using test_support::Direct_traits;
using test_support::Flipped_sphere;
using test_support::outward;
using test_support::sphere_with_flipped_part;

TEST(Smoothing, FlipKeepsTheSignOnAZeroDotProduct)
{
  const std::vector<Vector> a = {Vector(0, 0, 1), Vector(0, 0, 1), Vector(1, 0, 0)};
  const std::vector<Vector> b = {Vector(0, 0, -2), Vector(0, 0, 3), Vector(0, 1, 0)};
  const std::vector<Vector> f = internal::flip(a, b);
  EXPECT_EQ(f[0], Vector(0, 0, -1));
  EXPECT_EQ(f[1], Vector(0, 0, 1));
  EXPECT_EQ(f[2], Vector(1, 0, 0));
}

TEST(Smoothing, FillsZeroConfidencePointsFromTheirNeighbours)
{
  const shapes::Sample sphere = shapes::sphere(4000, Point(0, 0, 0), 0.8, 7);
  const internal::Neighborhoods nb =
    internal::tangential_neighborhoods<CGAL::Sequential_tag>(sphere.points, sphere.true_normals, 10);
  internal::Screened_laplacian_solver<Direct_traits> solver(internal::combinatorial_laplacian(nb.graph),
                                                            Direct_traits());
  const shapes::Half_confident half = shapes::half_confident(sphere);
  std::vector<Vector> smoothed;
  ASSERT_TRUE(internal::smooth_normals(solver, half.target, half.weights, smoothed));
  std::size_t right = 0, filled = 0;
  for (std::size_t i = 0; i < sphere.points.size(); ++i)
    if (sphere.points[i].x() > -0.3 && sphere.points[i].x() <= 0.)
    {
      ++filled;
      right += smoothed[i] * sphere.true_normals[i] > 0.;
    }
  EXPECT_GT(double(right), 0.95 * double(filled));
}

TEST(Smoothing, ComponentsWithoutVotesAreConstrained)
{
  const std::vector<double> votes = {0., -3., 0., 0.};
  const std::vector<std::size_t> component = {0, 0, 1, 1};
  EXPECT_EQ(internal::visibility_weights(votes, component, 2), (std::vector<double>{0., 9., 1., 1.}));
}

/// The majority of a sphere's flipped normals.
std::vector<char> majority_of(const Flipped_sphere& s)
{
  return internal::majority_points(s.neighborhoods.graph, s.normals, std::vector<std::size_t>(s.normals.size(), 0),
                                   1);
}

TEST(MajorityRegions, AFlippedCapIsTheMinority)
{
  const Flipped_sphere s = capped_sphere(4000, 8);
  const shapes::Sample& sphere = s.sphere;
  const internal::Neighborhoods& nb = s.neighborhoods;
  const std::vector<Vector>& normals = s.normals;
  const std::vector<char> majority = majority_of(s);
  for (std::size_t i = 0; i < sphere.points.size(); ++i)
    EXPECT_EQ(majority[i], sphere.points[i].z() > 0.6 ? 0 : 1) << i;
  // The second smoothing then corrects the cap, keeping the majority as it is.
  internal::Screened_laplacian_solver<Direct_traits> solver(internal::combinatorial_laplacian(nb.graph),
                                                            Direct_traits());
  std::vector<Vector> smoothed;
  ASSERT_TRUE(internal::smooth_from_majority(solver, normals, majority, smoothed));
  const std::vector<Vector> corrected = internal::flip(normals, smoothed);
  std::size_t right = 0;
  for (std::size_t i = 0; i < sphere.points.size(); ++i)
  {
    right += corrected[i] * sphere.true_normals[i] > 0.;
    if (majority[i])
      EXPECT_EQ(smoothed[i], normals[i]) << i;
  }
  EXPECT_EQ(right, sphere.points.size());
}

TEST(MajorityRegions, TheFixedMajorityIsTheLimitOfLargeConfidences)
{
  // Eq. 5 with the confidence growing on the majority tends to the solve with the majority fixed.
  const Flipped_sphere s = sphere_with_flipped_part(3000, 12, [](const Point& p) { return p.x() > 0.5; });
  const internal::Neighborhoods& nb = s.neighborhoods;
  const std::vector<Vector>& normals = s.normals;
  const std::vector<char> majority = majority_of(s);
  internal::Screened_laplacian_solver<Direct_traits> solver(internal::combinatorial_laplacian(nb.graph),
                                                            Direct_traits());
  std::vector<Vector> fixed;
  ASSERT_TRUE(internal::smooth_from_majority(solver, normals, majority, fixed));
  double previous_gap = std::numeric_limits<double>::infinity();
  for (double confidence : {1e2, 1e4, 1e6})
  {
    std::vector<double> weights(normals.size(), 0.);
    for (std::size_t i = 0; i < normals.size(); ++i)
      weights[i] = majority[i] ? confidence : 0.;
    std::vector<Vector> weighted;
    ASSERT_TRUE(internal::smooth_normals(solver, normals, weights, weighted));
    double gap = 0.;
    for (std::size_t i = 0; i < normals.size(); ++i)
      gap = (std::max)(gap, std::sqrt((weighted[i] - fixed[i]).squared_length()));
    EXPECT_LT(gap, previous_gap) << confidence;
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 1e-6);
}

TEST(ConsistencySelection, APointAgainstItsFacingVoteIsADisagreement)
{
  // Two pieces; the facing votes: point 0 for its input side, 1 against it, 2 and 3 none.
  const std::vector<Vector> input = {Vector(0, 0, 1), Vector(0, 0, 1), Vector(0, 0, 1), Vector(1, 0, 0)};
  const std::vector<double> facing = {2., -0.5, 0., 0.};
  const std::vector<std::size_t> component = {0, 0, 1, 1};
  std::vector<std::size_t> count(2, 0);
  internal::add_side_contradictions(facing, input, input, component, count);
  EXPECT_EQ(count, (std::vector<std::size_t>{1, 0})) << "point 1 keeps the side its vote is against";
  const std::vector<Vector> flipped = {-input[0], -input[1], -input[2], -input[3]};
  count.assign(2, 0);
  internal::add_side_contradictions(facing, input, flipped, component, count);
  EXPECT_EQ(count, (std::vector<std::size_t>{1, 0})) << "point 0 is turned against its vote";
  count.assign(2, 7);
  internal::add_side_contradictions(std::vector<double>(), input, flipped, component, count);
  EXPECT_EQ(count, (std::vector<std::size_t>{7, 7})) << "no facing votes, nothing added";
}

TEST(ConsistencySelection, CountsDisagreementsOnReliableEdgesOnly)
{
  const Flipped_sphere capped = capped_sphere(4000, 9);
  const shapes::Sample& sphere = capped.sphere;
  const auto edges = internal::reliable_edges(capped.neighborhoods.graph, sphere.points, sphere.true_normals);
  EXPECT_GT(edges.size(), sphere.points.size());
  const std::vector<std::size_t> component(sphere.points.size(), 0);
  EXPECT_EQ(internal::disagreements(edges, sphere.true_normals, component, 1), std::vector<std::size_t>{0});
  EXPECT_GT(internal::disagreements(edges, capped.normals, component, 1).front(), 20u);
  // An edge across two parallel sheets is not reliable: its orientations need not agree.
  internal::Neighbor_graph pair;
  pair.row_begin = {0, 1, 2};
  pair.neighbors = {1, 0};
  const std::vector<Point> across = {Point(0, 0, 0), Point(0, 0, 0.01)};
  const std::vector<Vector> up = {Vector(0, 0, 1), Vector(0, 0, 1)};
  EXPECT_TRUE(internal::reliable_edges(pair, across, up).empty());
}

/// A solver that counts its solves.
template <typename Solver>
struct Counting_solver
{
  Solver& solver;
  std::size_t solves = 0;
  bool solve(const std::vector<double>& d, const Eigen::MatrixX3d& b, Eigen::MatrixX3d& x,
             const Eigen::MatrixX3d* start)
  {
    ++solves;
    return solver.solve(d, b, x, start);
  }
  bool solve_with_fixed(const std::vector<char>& fixed, const Eigen::MatrixX3d& b, Eigen::MatrixX3d& x)
  {
    ++solves;
    return solver.solve_with_fixed(fixed, b, x);
  }
};

TEST(SmoothVotes, LaterScalesAreNotSolvedOncePiecesAreSettled)
{
  // Votes that orient a sphere outward everywhere, judged by its reliable
  // edges and by pairs of opposite points, on which an outward orientation
  // always disagrees: with no such pair, or up to
  // settled_disagreement_share of the edges, the second scale is not
  // solved; beyond it, it is.
  const Flipped_sphere s = capped_sphere(3000, 16);
  const std::vector<Point>& points = s.sphere.points;
  std::vector<Point> contracted;
  for (const Point& p : points)
    contracted.push_back(CGAL::ORIGIN + 0.98 * (p - CGAL::ORIGIN));
  const std::vector<std::size_t> component(points.size(), 0);
  const auto reliable = internal::reliable_edges(s.neighborhoods.graph, points, s.normals);
  internal::Screened_laplacian_solver<Direct_traits> direct(internal::combinatorial_laplacian(s.neighborhoods.graph),
                                                            Direct_traits());
  const std::vector<double> side =
    internal::side_votes(s.normals, points, contracted, std::vector<int>(points.size(), 3));
  const auto solves_with_opposite_pairs = [&](std::size_t pairs) {
    std::vector<std::pair<std::size_t, std::size_t> > judged(reliable);
    std::size_t added = 0;
    for (std::size_t i = 0; i < points.size() && added < pairs; ++i)
      for (std::size_t j = i + 1; j < points.size() && added < pairs; ++j)
        if (s.sphere.true_normals[i] * s.sphere.true_normals[j] < -0.99)
        {
          judged.emplace_back(i, j);
          ++added;
          break;
        }
    EXPECT_EQ(added, pairs);
    const std::vector<double> no_facing_votes;
    const internal::Smoothing_domain domain{s.neighborhoods.graph, component, 1, judged, s.normals, no_facing_votes};
    Counting_solver<internal::Screened_laplacian_solver<Direct_traits> > counting{direct};
    std::vector<Vector> oriented;
    std::size_t scales_done = 0;
    EXPECT_TRUE(internal::smooth_votes(
      counting, domain, side, 1., {1., 0.01}, [&](std::size_t) { return ++scales_done > 0; }, nullptr, oriented));
    EXPECT_EQ(scales_done, 2u) << "progress counts every scale, solved or not";
    EXPECT_EQ(outward(oriented, s.sphere), points.size());
    return counting.solves;
  };
  // A few more than one: the piece is settled only by the share, not for having no disagreement.
  const std::size_t few =
    (std::max)(std::size_t(2), std::size_t(internal::settled_disagreement_share * double(reliable.size())));
  EXPECT_EQ(solves_with_opposite_pairs(0), 2u)
    << "no disagreement: only the first scale is solved (its two smoothings)";
  EXPECT_EQ(solves_with_opposite_pairs(few), 2u) << "settled: only the first scale is solved (its two smoothings)";
  EXPECT_EQ(solves_with_opposite_pairs(4 * few), 4u)
    << "not settled: the second scale is solved too (two smoothings each)";
}

TEST(SmoothVotes, AThinPlateWhoseSheetsTheGraphLinksKeepsItsVotes)
{
  // Two sheets 0.02 apart, sampled 0.05 apart: most points have neighbours
  // on the other sheet. Votes right everywhere: the first smoothing keeps
  // them, and each sheet is an orientation region of about half the points,
  // a majority that does not decide; the majority step would turn the other
  // sheet over, agreeing with every reliable edge that crosses the sheets.
  const shapes::Sample plate = shapes::plate(3000, 0.02, 40);
  const std::vector<Point>& points = plate.points;
  const internal::Neighborhoods nb =
    internal::tangential_neighborhoods<CGAL::Sequential_tag>(points, plate.true_normals, 10);
  std::vector<Vector> input(plate.true_normals);
  std::vector<double> votes;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (i % 2)
      input[i] = -input[i];
    votes.push_back(i % 2 ? -3. : 3.);
  }
  std::size_t number_of_components = 0;
  const std::vector<std::size_t> component = internal::label_components(
    nb.graph, [](std::size_t, std::size_t) { return true; }, number_of_components);
  ASSERT_EQ(number_of_components, 1u);
  const std::vector<char> majority = internal::majority_points(nb.graph, plate.true_normals, component, 1);
  EXPECT_EQ(internal::decisive_majorities(majority, component, 1), std::vector<char>{0});
  const auto must_agree = internal::reliable_edges(nb.graph, points, input);
  const std::vector<double> no_facing_votes;
  const internal::Smoothing_domain domain{nb.graph, component, 1, must_agree, input, no_facing_votes};
  internal::Screened_laplacian_solver<Direct_traits> solver(internal::combinatorial_laplacian(nb.graph),
                                                            Direct_traits());
  std::vector<Vector> oriented;
  ASSERT_TRUE(internal::smooth_votes(
    solver, domain, votes, 1., {1., 0.01}, [](std::size_t) { return true; }, nullptr, oriented));
  EXPECT_GT(double(outward(oriented, plate)), 0.99 * double(points.size()));
  // A majority of four fifths (a flipped cap) decides.
  const Flipped_sphere capped = capped_sphere(3000, 41);
  EXPECT_EQ(
    internal::decisive_majorities(majority_of(capped), std::vector<std::size_t>(capped.normals.size(), 0), 1),
    std::vector<char>{1});
}

TEST(UndecidedPieces, AgreementIsCountedPerPiece)
{
  const std::vector<Vector> a = {Vector(0, 0, 1), Vector(0, 0, 1), Vector(0, 0, 1), Vector(1, 0, 0)};
  const std::vector<Vector> b = {Vector(0, 0, 1), Vector(0, 0, -1), Vector(0, 1, 1), Vector(-1, 0, 0)};
  const std::vector<std::size_t> component = {0, 0, 0, 1};
  const std::vector<double> agreement = internal::agreement_per_piece(a, b, component, 3);
  EXPECT_DOUBLE_EQ(agreement[0], 2. / 3.);
  EXPECT_DOUBLE_EQ(agreement[1], 0.);
  EXPECT_DOUBLE_EQ(agreement[2], 1.) << "an empty piece agrees";
}

TEST(UndecidedPieces, APieceLeftInPatchesTakesTheTreeWhereItDisagreesFarLess)
{
  // Three flat pieces of 300 points, input normals +z or -z at random. Piece 0 is flagged and
  // left in two patches (up where x < 0), piece 1 is flagged and consistent, piece 2 is in
  // patches but not flagged.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1., 1.);
  std::vector<Point> points;
  std::vector<Vector> normals, oriented;
  std::vector<std::size_t> component;
  for (std::size_t piece = 0; piece < 3; ++piece)
    for (std::size_t k = 0; k < 300; ++k)
    {
      const double x = unit(random), y = unit(random);
      points.emplace_back(x + 4. * double(piece), y, 0.);
      normals.emplace_back(0., 0., unit(random) > 0. ? 1. : -1.);
      oriented.emplace_back(0., 0., piece == 1 || x < 0. ? 1. : -1.);
      component.push_back(piece);
    }
  // Reliable edges: each point to its successor in its piece.
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    if (component[i] == component[i + 1])
      edges.emplace_back(i, i + 1);
  const std::vector<Vector> before = oriented;
  internal::keep_spanning_tree_where_far_fewer_disagree<CGAL::Sequential_tag>(points, normals, edges, component,
                                                                              {1, 1, 0}, oriented);
  const std::vector<std::size_t> left = internal::disagreements(edges, oriented, component, 3);
  EXPECT_EQ(left[0], 0u) << "the tree orients the piece in patches as one";
  EXPECT_GT(internal::disagreements(edges, before, component, 3)[0], 100u);
  EXPECT_EQ(std::vector<Vector>(oriented.begin() + 300, oriented.end()),
            std::vector<Vector>(before.begin() + 300, before.end()))
    << "the consistent piece and the piece not flagged keep their orientation";
}

TEST(UndecidedPieces, TheTreePropagatesAsCgalsMstOrientNormals)
{
  // A thin plate under a little noise, PCA normals: propagation crosses between its two sheets
  // where the tree does, so only the same graph and tree give the same signs. The tree's own sign
  // is kept (the visibility result is the tree's).
  for (unsigned seed = 1; seed <= 3; ++seed)
  {
    ground_truth::Sample plate = shapes::plate(3000, 0.1, seed);
    std::mt19937 random(seed + 1);
    std::normal_distribution<double> noise(0., 0.003);
    for (ground_truth::Point_3& p : plate.points)
      p = p + ground_truth::Vector_3(noise(random), noise(random), noise(random));
    const std::vector<Vector> normals = ground_truth::pca_normals(plate.points, 18);
    const std::vector<Vector> cgal = orienters::mst(plate.points, normals, 18);
    std::vector<Vector> tree(cgal);
    internal::orient_pieces_by_spanning_tree<CGAL::Sequential_tag>(
      plate.points, normals, std::vector<std::size_t>(normals.size(), 0), {1}, tree);
    EXPECT_EQ(orienters::sign_differences(tree, cgal), 0u) << "seed " << seed;
  }
}

TEST(UndecidedPieces, TheTreeOrientsAPieceConsistentlyWithItsOwnSignUnlessClearlyOpposed)
{
  // Two flat pieces, input normals +z or -z: the first, of 500 points, is flagged; the second, of
  // 100 points, is not.
  std::mt19937 random(12);
  std::uniform_real_distribution<double> unit(-1., 1.);
  std::vector<Point> points;
  std::vector<Vector> normals;
  std::vector<std::size_t> component;
  for (std::size_t i = 0; i < 600; ++i)
  {
    points.emplace_back(unit(random) + (i < 500 ? 0. : 4.), unit(random), 0.);
    normals.emplace_back(0., 0., i % 3 ? 1. : -1.);
    component.push_back(i < 500 ? 0 : 1);
  }
  const std::vector<char> flagged = {1, 0};
  const auto count_up = [](const std::vector<Vector>& n, std::size_t begin, std::size_t end) {
    return std::size_t(std::count_if(n.begin() + std::ptrdiff_t(begin), n.begin() + std::ptrdiff_t(end),
                                     [](const Vector& v) { return v.z() > 0.; }));
  };
  // Visibility split half and half: the tree keeps its own sign (its highest point's normal up).
  std::vector<Vector> oriented(normals);
  for (std::size_t i = 0; i < 500; ++i)
    oriented[i] = Vector(0., 0., i % 2 ? 1. : -1.);
  internal::orient_pieces_by_spanning_tree<CGAL::Sequential_tag>(points, normals, component, flagged, oriented);
  EXPECT_EQ(count_up(oriented, 0, 500), 500u);
  EXPECT_EQ(std::vector<Vector>(oriented.begin() + 500, oriented.end()),
            std::vector<Vector>(normals.begin() + 500, normals.end()))
    << "the piece not flagged keeps its orientation";
  // Visibility down on the whole piece: the tree takes that sign.
  std::vector<Vector> down(600, Vector(0., 0., -1.));
  internal::orient_pieces_by_spanning_tree<CGAL::Sequential_tag>(points, normals, component, flagged, down);
  EXPECT_EQ(count_up(down, 0, 500), 0u);
  // No piece flagged: nothing changes (and no search is made over no points).
  std::vector<Vector> unflagged(oriented);
  internal::orient_pieces_by_spanning_tree<CGAL::Sequential_tag>(points, normals, component, {0, 0}, unflagged);
  EXPECT_EQ(unflagged, oriented);
  EXPECT_EQ(internal::spanning_tree_graph<CGAL::Sequential_tag>(points, component, 2, {}).number_of_points(), 0u);
}
