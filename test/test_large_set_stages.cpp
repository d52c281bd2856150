// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The stages that bound the work on large sets, each on its own on analytic
// shapes: the solved subset, with its signs carried to the rest, the spatial
// order the solved points are taken in, and the views' samples, whose votes
// the smoothing weights scale back (test_smoothing_stages.cpp has the
// smoothings themselves).

#include "normalized_points.h"
#include "orienters.h"
#include "shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

namespace internal = CGAL::Orient_by_contraction_visibility::internal;
using internal::Point;
using internal::Vector;
using test_support::coordinates_of;
using test_support::normalized;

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
