// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The stages after the visibility votes, each on its own on analytic shapes:
// confidence smoothing, majority regions, consistency selection and the
// confidence scales it leaves unsolved, the solved subset of large sets with
// its signs carried to the rest and the spatial order the solved points are
// taken in, the views' samples, whose votes the smoothing weights scale back,
// and the agreement and spanning tree of undecided pieces
// (test_visibility_stages.cpp has the stages up to the votes).

#include "flipped_sphere.h"
#include "normalized_points.h"
#include "orienters.h"
#include "shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <set>

namespace internal = CGAL::Orient_by_contraction_visibility::internal;
using internal::Point;
using internal::Vector;
using test_support::capped_sphere;
using test_support::coordinates_of;
using test_support::Direct_traits;
using test_support::Flipped_sphere;
using test_support::normalized;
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

TEST(SolvedSubset, AllPointsUpToTheLimitThenAboutTheLimitWhateverTheOrder)
{
  const shapes::Sample s = shapes::sphere(20000, Point(0, 0, 0), 1., 31);
  std::vector<std::array<double, 3> > c = coordinates_of(s.points);
  EXPECT_EQ(internal::solved_subset(c, 20000).size(), 20000u);
  const std::vector<std::size_t> solved = internal::solved_subset(c, 2000);
  EXPECT_NEAR(double(solved.size()), 2000., 200.); // about 4.5 standard deviations
  EXPECT_TRUE(std::is_sorted(solved.begin(), solved.end()));
  std::set<std::array<double, 3> > chosen;
  for (std::size_t i : solved)
    chosen.insert(c[i]);
  std::reverse(c.begin(), c.end());
  std::set<std::array<double, 3> > chosen_reversed;
  for (std::size_t i : internal::solved_subset(c, 2000))
    chosen_reversed.insert(c[i]);
  EXPECT_EQ(chosen, chosen_reversed);
  EXPECT_EQ(internal::coordinate_hash({{-0., 1., 2.}}), internal::coordinate_hash({{0., 1., 2.}}));
  EXPECT_GE(internal::solved_subset(c, 1).size(), 1u);
}

TEST(SolvedSubset, CarriedSignsFollowTheSolvedPointsAcrossNearbySheets)
{
  // A thin plate: each unsolved point must take the sign of its own sheet, not of the one below.
  const shapes::Sample s = shapes::plate(30000, 0.03, 32);
  const std::vector<Point> points = normalized(s.points);
  std::mt19937 random(33);
  std::vector<Vector> unoriented;
  for (const Vector& n : s.true_normals)
    unoriented.push_back(random() % 2 ? n : -n);
  const std::vector<std::size_t> solved = internal::solved_subset(coordinates_of(points), 3000);
  std::vector<Vector> solved_oriented;
  std::vector<int> solved_votes;
  for (std::size_t i : solved)
  {
    solved_oriented.push_back(s.true_normals[i]);
    solved_votes.push_back(int(i % 7));
  }
  std::vector<Vector> oriented;
  std::vector<int> votes;
  ASSERT_TRUE(internal::carry_orientation<CGAL::Parallel_tag>(points, unoriented, solved, solved_oriented,
                                                              solved_votes, 10, nullptr, oriented, votes));
  // On the two large faces (the four sides, 0.03 high, hold almost no solved point: no neighbour
  // there has a normal to agree with).
  std::size_t on_sheets = 0, outward_on_sheets = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (s.true_normals[i].z() != 0.)
    {
      ++on_sheets;
      outward_on_sheets += oriented[i] * s.true_normals[i] > 0.;
    }
  EXPECT_GT(double(outward_on_sheets), 0.995 * double(on_sheets));
  for (std::size_t t = 0; t < solved.size(); ++t)
    ASSERT_EQ(votes[solved[t]], solved_votes[t]);
  std::size_t nonzero = 0;
  for (int v : votes)
    nonzero += v != 0;
  EXPECT_GT(nonzero, points.size() / 2) << "carried points get the votes of solved ones";

  std::vector<Vector> sequential;
  std::vector<int> sequential_votes;
  internal::carry_orientation<CGAL::Sequential_tag>(points, unoriented, solved, solved_oriented, solved_votes, 10,
                                                    nullptr, sequential, sequential_votes);
  EXPECT_EQ(sequential, oriented);
  EXPECT_EQ(sequential_votes, votes);

  // The solved points in another order (the method gives them in Hilbert order) carry the same.
  const std::vector<std::size_t> reversed(solved.rbegin(), solved.rend());
  const std::vector<Vector> reversed_oriented(solved_oriented.rbegin(), solved_oriented.rend());
  const std::vector<int> reversed_votes(solved_votes.rbegin(), solved_votes.rend());
  std::vector<Vector> from_reversed;
  std::vector<int> from_reversed_votes;
  ASSERT_TRUE(internal::carry_orientation<CGAL::Parallel_tag>(points, unoriented, reversed, reversed_oriented,
                                                              reversed_votes, 10, nullptr, from_reversed,
                                                              from_reversed_votes));
  EXPECT_EQ(from_reversed, oriented);
  EXPECT_EQ(from_reversed_votes, votes);
}

TEST(SolvedSubset, CarriedSignsAndVotesAreThoseOfTheRuleByBruteForce)
{
  // carry_orientation()'s rule computed over every solved point: the 2k
  // nearest, the k/2 of them nearest by eq. 3 (ties by the point's index),
  // the sign of their summed agreements weighted by 1 - D, the vote of the first.
  const shapes::Sample s = shapes::sphere(6000, Point(0, 0, 0), 0.8, 35);
  std::mt19937 random(36);
  std::vector<Vector> unoriented;
  for (const Vector& n : s.true_normals)
    unoriented.push_back(random() % 2 ? n : -n);
  const std::vector<std::size_t> solved = internal::solved_subset(coordinates_of(s.points), 600);
  std::vector<Vector> solved_oriented;
  std::vector<int> solved_votes;
  for (std::size_t t = 0; t < solved.size(); ++t)
  {
    solved_oriented.push_back(t % 5 ? s.true_normals[solved[t]] : -s.true_normals[solved[t]]);
    solved_votes.push_back(int(t % 9) - 4);
  }
  const std::size_t k = 10;
  std::vector<Vector> oriented;
  std::vector<int> votes;
  ASSERT_TRUE(internal::carry_orientation<CGAL::Parallel_tag>(s.points, unoriented, solved, solved_oriented,
                                                              solved_votes, k, nullptr, oriented, votes));
  std::vector<char> is_solved(s.points.size(), 0);
  for (std::size_t i : solved)
    is_solved[i] = 1;
  std::size_t carried = 0, flipped = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i)
  {
    if (is_solved[i])
      continue;
    std::vector<std::pair<double, std::size_t> > nearest; // squared distance, position in `solved`
    for (std::size_t t = 0; t < solved.size(); ++t)
      nearest.emplace_back(CGAL::squared_distance(s.points[i], s.points[solved[t]]), t);
    std::partial_sort(nearest.begin(), nearest.begin() + 2 * k, nearest.end());
    std::vector<std::pair<double, std::size_t> > ranked;
    for (std::size_t r = 0; r < 2 * k; ++r)
    {
      const std::size_t t = nearest[r].second;
      ranked.emplace_back(
        internal::tangential_distance(s.points[i], unoriented[i], s.points[solved[t]], unoriented[solved[t]]), t);
    }
    std::sort(ranked.begin(), ranked.end(), [&](const auto& a, const auto& b) {
      return a.first < b.first || (a.first == b.first && solved[a.second] < solved[b.second]);
    });
    double agreement = 0.;
    for (std::size_t r = 0; r < internal::kept_neighbors(k); ++r)
      agreement += (1. - ranked[r].first) * (unoriented[i] * solved_oriented[ranked[r].second]);
    const Vector expected = agreement < 0. ? -unoriented[i] : unoriented[i];
    ASSERT_EQ(oriented[i], expected) << "point " << i;
    ASSERT_EQ(votes[i], solved_votes[ranked[0].second]) << "point " << i;
    ++carried;
    flipped += expected != unoriented[i];
  }
  EXPECT_GT(carried, 5000u);
  EXPECT_GT(flipped, carried / 4) << "both signs are carried";
}

TEST(SolvedSubset, CancelStopsCarrying)
{
  const shapes::Sample s = shapes::sphere(300000, Point(0, 0, 0), 1., 34);
  const std::vector<std::size_t> solved = internal::solved_subset(coordinates_of(s.points), 1000);
  std::vector<Vector> solved_oriented;
  for (std::size_t i : solved)
    solved_oriented.push_back(s.true_normals[i]);
  std::vector<Vector> oriented;
  std::vector<int> votes;
  std::size_t calls = 0;
  EXPECT_FALSE(internal::carry_orientation<CGAL::Sequential_tag>(
    s.points, s.true_normals, solved, solved_oriented, std::vector<int>(solved.size(), 1), 10,
    [&](double) { return ++calls < 2; }, oriented, votes));
  EXPECT_EQ(calls, 2u);
}

TEST(SpatialOrder, IsAPermutationThatKeepsNeighboursNear)
{
  std::mt19937 random(9);
  std::uniform_real_distribution<double> unit(-1., 1.);
  std::vector<Point> points;
  for (int t = 0; t < 5000; ++t)
    points.emplace_back(unit(random), unit(random), unit(random));
  const std::vector<std::size_t> order = internal::hilbert_order<CGAL::Sequential_tag>(points);
  std::vector<std::size_t> sorted_order(order);
  std::sort(sorted_order.begin(), sorted_order.end());
  std::vector<std::size_t> identity(points.size());
  std::iota(identity.begin(), identity.end(), std::size_t(0));
  EXPECT_EQ(sorted_order, identity);
  const std::vector<Point> ordered = internal::in_order(points, order);
  EXPECT_EQ(internal::back_from_order(ordered, order), points);
  const auto mean_step = [](const std::vector<Point>& sequence) {
    double sum = 0.;
    for (std::size_t i = 1; i < sequence.size(); ++i)
      sum += std::sqrt(CGAL::squared_distance(sequence[i - 1], sequence[i]));
    return sum / double(sequence.size() - 1);
  };
  EXPECT_LT(mean_step(ordered), 0.2 * mean_step(points));
  EXPECT_EQ(internal::hilbert_order<CGAL::Parallel_if_available_tag>(points), order);
}

TEST(ViewSamples, AtLeastTenThousandPointsOrAll)
{
  EXPECT_EQ(internal::view_share(5000, 0.25), 1.);
  EXPECT_EQ(internal::view_share(20000, 0.25), 0.5);
  EXPECT_EQ(internal::view_share(40000, 0.25), 0.25);
  EXPECT_EQ(internal::view_share(40000, 1.), 1.);
  EXPECT_EQ(internal::view_share(0, 0.25), 1.);
}

TEST(ViewSamples, EachViewSeesItsOwnSampleWhateverTheOrder)
{
  const shapes::Sample sphere = shapes::sphere(12000, Point(0, 0, 0), 0.8, 14);
  const std::size_t n = sphere.points.size();
  std::vector<Point> both(sphere.points);
  for (const Point& p : sphere.points)
    both.push_back(CGAL::ORIGIN + 0.98 * (p - CGAL::ORIGIN));
  std::vector<std::uint64_t> hash;
  for (const Point& p : sphere.points)
    hash.push_back(internal::coordinate_hash({{p.x(), p.y(), p.z()}}));
  const Point viewpoint(0, 0, 3);
  internal::Hull_buffers buffers; // one set for every view, as each thread of the voting keeps it

  // Share 1 is the whole view.
  std::vector<char> whole, sampled_whole;
  ASSERT_TRUE(internal::mark_visible_points(both, viewpoint, 1., whole));
  internal::mark_visible_sample(both, hash, 0, viewpoint, 1., 1., sampled_whole, buffers);
  EXPECT_EQ(sampled_whole, whole);

  // A share of 0.3: about 30 % of the near hemisphere seen, another sample from another view.
  std::vector<char> view0, view1;
  internal::mark_visible_sample(both, hash, 0, viewpoint, 0.3, 1., view0, buffers);
  internal::mark_visible_sample(both, hash, 1, viewpoint, 0.3, 1., view1, buffers);
  ASSERT_EQ(view0.size(), 2 * n);
  const auto seen = [&](const std::vector<char>& v) { return std::size_t(std::count(v.begin(), v.begin() + n, 1)); };
  EXPECT_NEAR(double(seen(view0)), 0.3 * double(seen(whole)), 0.05 * double(seen(whole)));
  EXPECT_NE(view0, view1);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_EQ(view0[n + i], 0) << "a contracted point inside the sphere was seen";

  // The same points in another order: the same points seen.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::shuffle(order.begin(), order.end(), std::mt19937(15));
  std::vector<Point> shuffled(2 * n);
  std::vector<std::uint64_t> shuffled_hash(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    shuffled[k] = both[order[k]];
    shuffled[n + k] = both[n + order[k]];
    shuffled_hash[k] = hash[order[k]];
  }
  std::vector<char> shuffled_view;
  internal::mark_visible_sample(shuffled, shuffled_hash, 0, viewpoint, 0.3, 1., shuffled_view, buffers);
  for (std::size_t k = 0; k < n; ++k)
    ASSERT_EQ(shuffled_view[k], view0[order[k]]) << k;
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
