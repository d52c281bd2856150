// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// After step 7: choosing, per connected piece, among orientations computed
// with different scales of the visibility confidence weights.
//
// The paper weights eq. 4 by W(c) = c^2. How strongly that pins the votes
// against the Laplacian depends on the Laplacian's scale, which the paper
// does not fix; and the best balance depends on the input: votes seen through
// a hole or an open cut are consistently wrong over whole patches (weak
// weights let the Laplacian overrule them), while on thin parts the graph can
// link opposite sheets (strong weights keep the votes in charge). Each
// candidate orientation is scored by its disagreements on reliable edges:
// pairs of neighbours whose input normals are nearly parallel and whose edge
// lies in both tangent planes, so that their orientations must agree. Where
// facing votes say which side is seen (scanner positions, sensors, open
// pieces), a point oriented against them is a disagreement too: reliable
// edges do not cross the creases where the patches of a scene meet (a roof,
// its walls, the ground), so they cannot tell a scene with its ground turned
// down from a right one, and the scanner can. The candidate with the fewest
// disagreements wins, piece by piece.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_CONSISTENCY_SELECTION_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_CONSISTENCY_SELECTION_H

#include <CGAL/Orient_by_contraction_visibility/internal/neighborhoods.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// An edge must agree when the unit input normals are within about 25
/// degrees of parallel and the edge within about 17 degrees of both tangent
/// planes.
constexpr double reliable_normal_agreement = 0.9;
constexpr double reliable_edge_slope = 0.3;

/// The edges (i < j) whose two orientations must agree.
inline std::vector<std::pair<std::size_t, std::size_t> >
reliable_edges(const Neighbor_graph& graph, const std::vector<Point>& points, const std::vector<Vector>& normals)
{
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  for (std::size_t i = 0; i < graph.number_of_points(); ++i)
    for (const std::size_t* j = graph.begin(i); j != graph.end(i); ++j)
    {
      if (*j < i || std::abs(normals[i] * normals[*j]) <= reliable_normal_agreement)
        continue;
      const Vector d = points[*j] - points[i];
      const double length = std::sqrt(d.squared_length());
      if (length > 0. &&
          (std::max)(std::abs(normals[i] * d), std::abs(normals[*j] * d)) < reliable_edge_slope * length)
        edges.emplace_back(i, *j);
    }
  return edges;
}

/// Number of reliable edges on which `oriented` disagrees, per component.
inline std::vector<std::size_t> disagreements(const std::vector<std::pair<std::size_t, std::size_t> >& edges,
                                              const std::vector<Vector>& oriented,
                                              const std::vector<std::size_t>& component,
                                              std::size_t number_of_components)
{
  std::vector<std::size_t> count(number_of_components, 0);
  for (const auto& e : edges)
    if (oriented[e.first] * oriented[e.second] < 0.)
      ++count[component[e.first]];
  return count;
}

/// On the components flagged in `candidates`, `oriented` takes `candidate`
/// where `factor` times the reliable `edges` on which `candidate` disagrees
/// are fewer than those on which `oriented` disagrees.
inline void keep_fewer_disagreements(const std::vector<std::pair<std::size_t, std::size_t> >& edges,
                                     const std::vector<std::size_t>& component, const std::vector<char>& candidates,
                                     const std::vector<Vector>& candidate, double factor,
                                     std::vector<Vector>& oriented)
{
  const std::vector<std::size_t> of_candidate = disagreements(edges, candidate, component, candidates.size());
  const std::vector<std::size_t> of_oriented = disagreements(edges, oriented, component, candidates.size());
  for (std::size_t i = 0; i < oriented.size(); ++i)
  {
    const std::size_t c = component[i];
    if (candidates[c] && factor * double(of_candidate[c]) < double(of_oriented[c]))
      oriented[i] = candidate[i];
  }
}

/// Adds to `count` the points of each component whose orientation in
/// `oriented` contradicts the side a vote gives them (facing votes, or the
/// side votes of visibility_voting.h): `side[i]` > 0 for the side of the
/// input normal, < 0 for the other side, 0 where no vote was cast; `side`
/// may be empty.
inline void add_side_contradictions(const std::vector<double>& side, const std::vector<Vector>& input_normals,
                                    const std::vector<Vector>& oriented, const std::vector<std::size_t>& component,
                                    std::vector<std::size_t>& count)
{
  for (std::size_t i = 0; i < side.size(); ++i)
    if (side[i] != 0. && (oriented[i] * input_normals[i] < 0.) == (side[i] > 0.))
      ++count[component[i]];
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
