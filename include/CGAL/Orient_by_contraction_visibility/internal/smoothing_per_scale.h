// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Steps 6-7 of the method for each scale of the confidence weights: the
// visibility-confidence-weighted smoothing (eq. 4), the majority-determined
// smoothing (eq. 5) and N_out = Flip(N_in, N_sm), or the first smoothing's
// result where no majority decides (majority_regions.h); each piece keeps its
// most consistent result (consistency_selection.h).

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SMOOTHING_PER_SCALE_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SMOOTHING_PER_SCALE_H

#include <CGAL/Orient_by_contraction_visibility/internal/confidence_smoothing.h>
#include <CGAL/Orient_by_contraction_visibility/internal/consistency_selection.h>
#include <CGAL/Orient_by_contraction_visibility/internal/majority_regions.h>
#include <CGAL/Orient_by_contraction_visibility/internal/neighborhoods.h>
#include <CGAL/Orient_by_contraction_visibility/internal/visibility_voting.h>

#include <algorithm>
#include <functional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// What every smoothing of a set of votes shares: the neighbour graph, its
/// connected pieces, the edges whose normals must agree, the input normals,
/// and the side the facing votes give each point (add_side_contradictions()).
struct Smoothing_domain
{
  const Neighbor_graph& graph;
  const std::vector<std::size_t>& component;
  std::size_t number_of_components;
  const std::vector<std::pair<std::size_t, std::size_t> >& must_agree;
  const std::vector<Vector>& input_normals;
  const std::vector<double>& facing;

  /// Per component, the reliable edges whose normals disagree and the points
  /// oriented against their facing vote in `oriented`.
  std::vector<std::size_t> disagreements_and_facing_contradictions(const std::vector<Vector>& oriented) const
  {
    std::vector<std::size_t> count = disagreements(must_agree, oriented, component, number_of_components);
    add_side_contradictions(facing, input_normals, oriented, component, count);
    return count;
  }

  /// Number of reliable edges per component.
  std::vector<std::size_t> reliable_edges_per_component() const
  {
    std::vector<std::size_t> count(number_of_components, 0);
    for (const auto& e : must_agree)
      ++count[component[e.first]];
    return count;
  }
};

/// A piece whose result leaves at most this share of its reliable edges
/// disagreeing (facing contradictions counted with them) is settled: the
/// later confidence scales are not solved for it. Over CGAL's meshes (798
/// cases) a piece so settled by the first scale gained nothing on average
/// from the second, whose weakly screened solve takes two to four times as
/// long as the first's at 0.5 % noise (doc/tuning.md, "A piece settled by the
/// first scale").
constexpr double settled_disagreement_share = 1e-3;

/// Where a component has no decisive majority (majority_regions.h), the
/// majority step's `candidate` there is replaced by the first smoothing's
/// `consistent` when that contradicts fewer constraints: the reliable edges,
/// the facing votes and the side votes `votes`. On a thin part whose sheets
/// the graph links, the majority step turns one sheet against its votes
/// while its reliable edges, which cross the sheets, all agree. `count`, the
/// candidate's disagreements (reliable edges and facing votes), follows.
inline void keep_votes_where_no_majority_decides(const Smoothing_domain& domain, const std::vector<double>& votes,
                                                 const std::vector<char>& majority,
                                                 const std::vector<Vector>& consistent,
                                                 std::vector<Vector>& candidate, std::vector<std::size_t>& count)
{
  const std::vector<char> decisive = decisive_majorities(majority, domain.component, domain.number_of_components);
  if (std::all_of(decisive.begin(), decisive.end(), [](char d) { return d != 0; }))
    return;
  const std::vector<std::size_t> without_majority_step = domain.disagreements_and_facing_contradictions(consistent);
  std::vector<std::size_t> contradicted(without_majority_step), contradicted_by_candidate(count);
  add_side_contradictions(votes, domain.input_normals, consistent, domain.component, contradicted);
  add_side_contradictions(votes, domain.input_normals, candidate, domain.component, contradicted_by_candidate);
  std::vector<char> keep(domain.number_of_components);
  for (std::size_t c = 0; c < domain.number_of_components; ++c)
  {
    keep[c] = !decisive[c] && contradicted[c] < contradicted_by_candidate[c];
    if (keep[c])
      count[c] = without_majority_step[c];
  }
  for (std::size_t i = 0; i < candidate.size(); ++i)
    if (keep[domain.component[i]])
      candidate[i] = consistent[i];
}

/// Steps 6-7 from the side votes (visibility_voting.h), each standing for
/// `vote_scale` views (the inverse of the share of the points each view saw),
/// for each scale of the confidence weights. Once every piece is settled
/// (settled_disagreement_share) the later scales are not solved; a settled
/// piece keeps its result. `scale_done(s)` is called after scale s and stops
/// the smoothing (returning false) when it returns false; `first_smoothing`
/// (may be empty) sees the first scale's N_out before the majority step.
template <typename Solver>
bool smooth_votes(Solver& solver, const Smoothing_domain& domain, const std::vector<double>& votes,
                  double vote_scale, const std::vector<double>& confidence_weight_scales,
                  const std::function<bool(std::size_t)>& scale_done,
                  const std::function<void(const std::vector<Vector>&)>& first_smoothing,
                  std::vector<Vector>& oriented)
{
  const std::vector<Vector>& input_normals = domain.input_normals;
  const std::vector<std::size_t>& component = domain.component;
  const std::size_t number_of_components = domain.number_of_components;
  const std::vector<Vector> voted = orient_by_side_votes(input_normals, votes);
  const std::vector<double> visibility = visibility_weights(votes, component, number_of_components);
  // W(c) = alpha c^2 of the vote c * vote_scale the views would have given all together.
  const double vote_weight = vote_scale * vote_scale;
  std::vector<std::size_t> fewest_disagreements(number_of_components, std::size_t(-1));
  const std::vector<std::size_t> reliable_edges = domain.reliable_edges_per_component();
  // No piece is settled before the first scale (its count starts above any
  // share of its edges), and a settled piece's count no longer changes.
  const auto settled = [&](std::size_t c) {
    return double(fewest_disagreements[c]) <= settled_disagreement_share * double(reliable_edges[c]);
  };
  const auto all_settled = [&] {
    for (std::size_t c = 0; c < number_of_components; ++c)
      if (!settled(c))
        return false;
    return true;
  };
  std::vector<Vector> previous_smoothed;
  oriented = input_normals;
  for (std::size_t s = 0; s < confidence_weight_scales.size(); ++s)
  {
    if (all_settled())
    {
      if (!scale_done(s))
        return false;
      continue;
    }
    std::vector<double> weights(visibility);
    for (double& w : weights)
      w *= confidence_weight_scales[s] * vote_weight;
    // The previous scale's smoothing is closer to this one than the votes are.
    std::vector<Vector> smoothed;
    if (!smooth_normals(solver, voted, weights, smoothed, previous_smoothed.empty() ? nullptr : &previous_smoothed))
      smoothed = voted;
    previous_smoothed = smoothed;
    const std::vector<Vector> consistent = flip(input_normals, smoothed);
    if (s == 0 && first_smoothing)
      first_smoothing(consistent);
    const std::vector<char> majority = majority_points(domain.graph, consistent, component, number_of_components);
    std::vector<Vector> majority_smoothed;
    if (!smooth_from_majority(solver, consistent, majority, majority_smoothed))
      majority_smoothed = consistent;
    std::vector<Vector> candidate = flip(input_normals, majority_smoothed);
    std::vector<std::size_t> count = domain.disagreements_and_facing_contradictions(candidate);
    keep_votes_where_no_majority_decides(domain, votes, majority, consistent, candidate, count);
    for (std::size_t i = 0; i < input_normals.size(); ++i)
      if (!settled(component[i]) && count[component[i]] < fewest_disagreements[component[i]])
        oriented[i] = candidate[i];
    for (std::size_t c = 0; c < number_of_components; ++c)
      if (!settled(c))
        fewest_disagreements[c] = (std::min)(fewest_disagreements[c], count[c]);
    if (!scale_done(s))
      return false;
  }
  return true;
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif // CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SMOOTHING_PER_SCALE_H
