// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 5 of the method: visibility voting and the first orientation N_vv
// (paper, Sections 3.2 and 3.3). The input points P and the contracted points
// S are seen together from each viewpoint: c_i += 1 when p_i is visible,
// c_i -= 1 when s_i is. Then n_i is flipped where c_i (n_i . v_i) < 0, with
// v_i = x_i - x'_i the contraction vector. The two ends of each normal
// (normal_ends.h) are voted the same way, the outer end as p_i and the inner
// one as s_i: v_i is then along n_i, and n_i is flipped where c_i < 0.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_VISIBILITY_VOTING_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_VISIBILITY_VOTING_H

#include <CGAL/Orient_by_contraction_visibility/internal/hidden_point_removal.h>

#include <CGAL/for_each.h>

#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// The viewcube: the viewpoints on the cube [-1,1]^3 around the normalized
/// shape. The default 14 are the paper's (Section 3.2): the six face centres,
/// then the eight corners; 6 keeps the face centres, 26 adds the twelve edge
/// midpoints.
inline std::vector<Point> viewcube_viewpoints(std::size_t count = 14)
{
  std::vector<Point> viewpoints;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1., 1.})
    {
      double c[3] = {0., 0., 0.};
      c[axis] = side;
      viewpoints.emplace_back(c[0], c[1], c[2]);
    }
  if (count >= 14)
    for (double x : {-1., 1.})
      for (double y : {-1., 1.})
        for (double z : {-1., 1.})
          viewpoints.emplace_back(x, y, z);
  if (count >= 26)
    for (int axis = 0; axis < 3; ++axis)
      for (double s : {-1., 1.})
        for (double t : {-1., 1.})
        {
          double c[3] = {0., 0., 0.};
          c[(axis + 1) % 3] = s;
          c[(axis + 2) % 3] = t;
          viewpoints.emplace_back(c[0], c[1], c[2]);
        }
  return viewpoints;
}

/// Sets of at most this many points are seen whole from every viewpoint,
/// whatever the sample share (doc/tuning.md, "Samples of the views").
constexpr std::size_t minimum_view_sample = 10000;

/// The share of n points each view sees for a requested share in (0, 1]: at
/// least `minimum_view_sample` points, or all of them.
inline double view_share(std::size_t n, double requested)
{
  return (std::min)(1., (std::max)(requested, double(minimum_view_sample) / double((std::max)(n, std::size_t(1)))));
}

/// Marks what `viewpoint` sees of the pairs (p_i, s_i) whose hash mixed with
/// `view` falls in the first `share` of the hash range (all pairs for share
/// 1): `visible` as in mark_visible_points() over `both` = P then S, 0 for the
/// pairs outside the sample.
inline void mark_visible_sample(const std::vector<Point>& both, const std::vector<std::uint64_t>& pair_hash,
                                std::size_t view, const Point& viewpoint, double share, double radius_exponent,
                                std::vector<char>& visible, Hull_buffers& buffers)
{
  if (share >= 1.)
  {
    mark_visible_points(both, viewpoint, radius_exponent, visible, buffers);
    return;
  }
  const std::size_t n = pair_hash.size();
  const std::uint64_t threshold = hash_threshold(share);
  const std::uint64_t view_key = mix_bits(std::uint64_t(view) + 1);
  std::vector<std::size_t> sampled;
  for (std::size_t i = 0; i < n; ++i)
    if (mix_bits(pair_hash[i] ^ view_key) < threshold)
      sampled.push_back(i);
  std::vector<Point> sample;
  sample.reserve(2 * sampled.size());
  for (std::size_t i : sampled)
    sample.push_back(both[i]);
  for (std::size_t i : sampled)
    sample.push_back(both[n + i]);
  std::vector<char> sample_visible;
  mark_visible_points(sample, viewpoint, radius_exponent, sample_visible, buffers);
  visible.assign(2 * n, 0);
  for (std::size_t j = 0; j < sampled.size(); ++j)
  {
    visible[sampled[j]] = sample_visible[j];
    visible[n + sampled[j]] = sample_visible[sampled.size() + j];
  }
}

/// Runs `mark(view, buffers, visible)` for each view, in rounds of as many
/// views as can run at once, then `count(view, visible)` for the views of the
/// round in order on the calling thread, then `views_done(views so far)`,
/// which stops (returning false) when it returns false. The views run at once
/// each have their own `visible` and hull buffers, kept from round to round.
template <typename ConcurrencyTag, typename Mark, typename Count>
bool views_in_rounds(std::size_t number_of_views, const Mark& mark, const Count& count,
                     const std::function<bool(std::size_t)>& views_done)
{
  const bool parallel = std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
  const std::size_t round_size = parallel ? (std::max<std::size_t>)(1, std::thread::hardware_concurrency()) : 1;
  std::vector<std::vector<char> > visible(round_size);
  std::vector<Hull_buffers> buffers(round_size);
  for (std::size_t first = 0; first < number_of_views; first += round_size)
  {
    const std::size_t views = (std::min)(round_size, number_of_views - first);
    CGAL::for_each<ConcurrencyTag>(
      CGAL::make_range(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(views)),
      [&](std::size_t v) {
        mark(first + v, buffers[v], visible[v]);
        return true;
      });
    for (std::size_t v = 0; v < views; ++v)
      count(first + v, visible[v]);
    if (!views_done(first + views))
      return false;
  }
  return true;
}

/// The votes c_i. Viewpoints are processed in rounds of as many views as can
/// run at once; `views_done(count)` is called on the calling thread after each
/// round and stops the voting (returning false) when it returns false.
/// A pair with p_i = s_i (a point the contraction did not move) gets no vote:
/// its two images are one point, and which of them the hull reports says
/// nothing about inside and outside.
/// With `sample_share` < 1 each view sees only a sample of the pairs (p_i,
/// s_i) of about that share, drawn by a hash of p_i's coordinates and the
/// view's index, so that it does not depend on the order of the points and
/// each view sees another sample; a point then gets about sample_share of its
/// votes. The hull of a view costs about its number of points.
/// With `group_votes`, `group_votes[g]` also receives the votes of the
/// viewpoints v with `group_of_viewpoint[v] == g` alone (undecided_pieces.h);
/// it is left empty unless `group_of_viewpoint` has one entry per viewpoint.
/// `each_view(view, visible)`, when given, also sees each view's marks of P
/// then S, in view order on the calling thread (open_pieces.h).
template <typename ConcurrencyTag>
bool visibility_votes(const std::vector<Point>& points, const std::vector<Point>& contracted,
                      const std::vector<Point>& viewpoints, double radius_exponent, double sample_share,
                      const std::function<bool(std::size_t)>& views_done, std::vector<int>& votes,
                      const std::vector<std::size_t>& group_of_viewpoint = std::vector<std::size_t>(),
                      std::vector<std::vector<int> >* group_votes = nullptr,
                      const std::function<void(std::size_t, const std::vector<char>&)>& each_view = nullptr)
{
  const std::size_t n = points.size();
  votes.assign(n, 0);
  if (group_votes && group_of_viewpoint.size() != viewpoints.size())
  {
    group_votes->clear();
    group_votes = nullptr;
  }
  if (group_votes)
  {
    std::size_t number_of_groups = 0;
    for (std::size_t g : group_of_viewpoint)
      number_of_groups = (std::max)(number_of_groups, g + 1);
    group_votes->assign(number_of_groups, std::vector<int>(n, 0));
  }
  std::vector<Point> both(points);
  both.insert(both.end(), contracted.begin(), contracted.end());
  std::vector<std::uint64_t> pair_hash;
  if (sample_share < 1.)
    for (const Point& p : points)
      pair_hash.push_back(coordinate_hash({{p.x(), p.y(), p.z()}}));

  const auto mark = [&](std::size_t view, Hull_buffers& buffers, std::vector<char>& visible) {
    mark_visible_sample(both, pair_hash, view, viewpoints[view], sample_share, radius_exponent, visible, buffers);
  };
  const auto count = [&](std::size_t view, const std::vector<char>& visible) {
    for (std::size_t i = 0; i < n; ++i)
    {
      const int vote = int(visible[i]) - int(visible[n + i]);
      votes[i] += vote;
      if (group_votes)
        (*group_votes)[group_of_viewpoint[view]][i] += vote;
    }
    if (each_view)
      each_view(view, visible);
  };
  if (!views_in_rounds<ConcurrencyTag>(viewpoints.size(), mark, count, views_done))
    return false;
  for (std::size_t i = 0; i < n; ++i)
    if (points[i] == contracted[i])
    {
      votes[i] = 0;
      if (group_votes)
        for (std::vector<int>& g : *group_votes)
          g[i] = 0;
    }
  return true;
}

/// +1 when `normal` faces `from` seen from `point`, -1 when it faces away, 0 on the edge.
inline int facing_side(const Vector& normal, const Point& point, const Point& from)
{
  const double d = normal * (from - point);
  return d > 0. ? 1 : (d < 0. ? -1 : 0);
}

/// The paper's votes as side votes: c_i sign(n_i . (x_i - x'_i)), positive
/// where N_vv keeps the input normal, negative where it flips it, 0 where the
/// contraction did not move the point along its normal.
inline std::vector<double> side_votes(const std::vector<Vector>& normals, const std::vector<Point>& points,
                                      const std::vector<Point>& contracted, const std::vector<int>& votes)
{
  std::vector<double> side(normals.size());
  for (std::size_t i = 0; i < normals.size(); ++i)
    side[i] = double(votes[i]) * double(facing_side(normals[i], contracted[i], points[i]));
  return side;
}

/// The normals flipped where their side vote is negative: N_vv for the paper's votes (side_votes()).
inline std::vector<Vector> orient_by_side_votes(const std::vector<Vector>& normals, const std::vector<double>& side)
{
  std::vector<Vector> oriented(normals);
  for (std::size_t i = 0; i < normals.size(); ++i)
    if (side[i] < 0.)
      oriented[i] = -normals[i];
  return oriented;
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
