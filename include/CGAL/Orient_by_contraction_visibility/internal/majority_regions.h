// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 7 (weights): majority-determined confidences C^maj (paper, Section 3.4).
// The points are clustered by orientation into regions: connected pieces of
// the neighbour graph keeping only the edges whose two current normals agree
// (n_i . n_j > 0). In each connected component of the graph, the largest
// region is the majority and gets the maximum visibility confidence; every
// other point gets 0. Each component thus has its own majority and its own
// constraint, so eq. 5 is never singular. The maximum confidence squared
// outweighs the Laplacian by orders of magnitude, so the majority is solved
// as fixed (confidence_smoothing.h). A majority is decisive when it holds
// most of its component's points; where the graph links the two sheets of a
// thin part, the sheets are two regions of about half each, and the majority
// step would turn one of them (smoothing_per_scale.h keeps the votes' result
// there).

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_MAJORITY_REGIONS_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_MAJORITY_REGIONS_H

#include <CGAL/Orient_by_contraction_visibility/internal/neighborhoods.h>

#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// Region label of each point under the orientation `normals`.
inline std::vector<std::size_t> orientation_regions(const Neighbor_graph& graph, const std::vector<Vector>& normals,
                                                    std::size_t& number_of_regions)
{
  return label_components(
    graph, [&](std::size_t i, std::size_t j) { return normals[i] * normals[j] > 0.; }, number_of_regions);
}

/// The majority: the points of the largest region of each component (the
/// first one found on a tie), where C^maj is the maximum confidence.
inline std::vector<char> majority_points(const Neighbor_graph& graph, const std::vector<Vector>& normals,
                                         const std::vector<std::size_t>& component, std::size_t number_of_components)
{
  std::size_t number_of_regions = 0;
  const std::vector<std::size_t> region = orientation_regions(graph, normals, number_of_regions);
  std::vector<std::size_t> region_size(number_of_regions, 0);
  for (std::size_t r : region)
    ++region_size[r];
  // Regions never straddle components, so each region belongs to the component of any of its points.
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> largest_region(number_of_components, none);
  for (std::size_t i = 0; i < region.size(); ++i)
  {
    std::size_t& best = largest_region[component[i]];
    if (best == none || region_size[region[i]] > region_size[best])
      best = region[i];
  }
  std::vector<char> majority(region.size(), 0);
  for (std::size_t i = 0; i < region.size(); ++i)
    majority[i] = region[i] == largest_region[component[i]];
  return majority;
}

/// The share of its component's points that a majority must hold to decide
/// the component (doc/tuning.md, "A majority that does not decide").
constexpr double decisive_majority_share = 0.6;

/// Per component, whether its majority (majority_points()) is decisive.
inline std::vector<char> decisive_majorities(const std::vector<char>& majority,
                                             const std::vector<std::size_t>& component,
                                             std::size_t number_of_components)
{
  std::vector<std::size_t> points(number_of_components, 0), in_majority(number_of_components, 0);
  for (std::size_t i = 0; i < majority.size(); ++i)
  {
    ++points[component[i]];
    in_majority[component[i]] += majority[i] != 0;
  }
  std::vector<char> decisive(number_of_components);
  for (std::size_t c = 0; c < number_of_components; ++c)
    decisive[c] = double(in_majority[c]) >= decisive_majority_share * double(points[c]);
  return decisive;
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
