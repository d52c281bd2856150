// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 5, with known scanner positions: facing votes. A scanner sees the
// front of what it scans, so a point that a given viewpoint sees (the hidden
// point removal of the input points alone) votes for the side of its normal
// that faces the viewpoint; a point whose own sensor position is known votes
// for the side facing it instead. These votes do not need an inside: they decide open
// sheets, where the contraction moves a point within its sheet and the
// visibility of the input and contracted points (the paper's votes) says
// nothing. They are added to the paper's votes, in the same units (side votes
// below), each counting as much as all the viewpoints agreeing. Their hidden
// point removal takes a larger sphere than the paper's votes (gamma 2, not 1):
// it must tell what the scanner sees, not input from contracted points, and
// with gamma 1 a scanner far above a terrain sees too few of its points.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SCANNER_VOTES_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SCANNER_VOTES_H

#include <CGAL/Orient_by_contraction_visibility/internal/visibility_voting.h>

#include <algorithm>
#include <functional>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// For each point, the viewpoints that see it (hidden point removal of
/// `points` alone) on the side its normal faces minus those that see it from
/// behind. `views_done` as in visibility_votes().
template <typename ConcurrencyTag>
bool facing_votes(const std::vector<Point>& points, const std::vector<Vector>& normals,
                  const std::vector<Point>& viewpoints, double radius_exponent,
                  const std::function<bool(std::size_t)>& views_done, std::vector<int>& facing)
{
  const std::size_t n = points.size();
  facing.assign(n, 0);
  const auto mark = [&](std::size_t view, Hull_buffers& buffers, std::vector<char>& visible) {
    mark_visible_points(points, viewpoints[view], radius_exponent, visible, buffers);
  };
  const auto count = [&](std::size_t view, const std::vector<char>& visible) {
    for (std::size_t i = 0; i < n; ++i)
      if (visible[i])
        facing[i] += facing_side(normals[i], points[i], viewpoints[view]);
  };
  return views_in_rounds<ConcurrencyTag>(viewpoints.size(), mark, count, views_done);
}

/// Each point's facing vote from its own sensor (`sensors`, one position per
/// point, may be empty): the side of its normal facing the sensor, or 0 where
/// there is none (no sensors, a position that is not finite or at the point,
/// a normal edge-on to it). The sensor that took a point saw its front, while
/// another scanner may see a thin sheet from behind.
inline std::vector<int> sensor_votes(const std::vector<Vector>& normals, const std::vector<Point>& points,
                                     const std::vector<Point>& sensors)
{
  std::vector<int> own(points.size(), 0);
  for (std::size_t i = 0; i < sensors.size(); ++i)
    own[i] = facing_side(normals[i], points[i], sensors[i]);
  return own;
}

/// Whether some point has no vote of its own sensor (sensor_votes()): only
/// such points take the given viewpoints' facing votes (add_facing_votes()).
inline bool some_point_lacks_a_sensor_vote(const std::vector<int>& own)
{
  return std::find(own.begin(), own.end(), 0) != own.end();
}

/// Adds `weight` times each point's facing vote to `side`: the vote of its
/// own sensor (`own`, sensor_votes()), else that of the given viewpoints
/// (`facing`, may be empty).
inline void add_facing_votes(const std::vector<int>& own, const std::vector<int>& facing, double weight,
                             std::vector<double>& side)
{
  for (std::size_t i = 0; i < side.size(); ++i)
  {
    const int vote = own[i] != 0 ? own[i] : (facing.empty() ? 0 : facing[i]);
    side[i] += weight * double(vote);
  }
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
