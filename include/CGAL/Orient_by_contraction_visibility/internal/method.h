// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The method composed from its steps (paper, Section 3), each in its own
// header: on the orientable points, exact duplicates are oriented once, the
// points are normalized (step 1), the neighbourhoods, the contraction (or the
// two ends of each normal in its place), the visibility votes and the two
// smoothings (steps 2-7) run on at most
// `maximum_number_of_solved_points` of them, and the signs are carried to the
// others (solved_subset.h).

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_METHOD_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_METHOD_H

#include <CGAL/Orient_by_contraction_visibility/internal/settings.h>
#include <CGAL/Orient_by_contraction_visibility/internal/unique_points.h>
#include <CGAL/Orient_by_contraction_visibility/internal/normalization.h>
#include <CGAL/Orient_by_contraction_visibility/internal/orientable_input.h>
#include <CGAL/Orient_by_contraction_visibility/internal/neighborhoods.h>
#include <CGAL/Orient_by_contraction_visibility/internal/laplacian.h>
#include <CGAL/Orient_by_contraction_visibility/internal/screened_laplacian_solver.h>
#include <CGAL/Orient_by_contraction_visibility/internal/contraction.h>
#include <CGAL/Orient_by_contraction_visibility/internal/normal_ends.h>
#include <CGAL/Orient_by_contraction_visibility/internal/visibility_voting.h>
#include <CGAL/Orient_by_contraction_visibility/internal/scanner_votes.h>
#include <CGAL/Orient_by_contraction_visibility/internal/open_pieces.h>
#include <CGAL/Orient_by_contraction_visibility/internal/smoothing_per_scale.h>
#include <CGAL/Orient_by_contraction_visibility/internal/consistency_selection.h>
#include <CGAL/Orient_by_contraction_visibility/internal/undecided_pieces.h>
#include <CGAL/Orient_by_contraction_visibility/internal/solved_subset.h>
#include <CGAL/Orient_by_contraction_visibility/internal/spatial_order.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// The viewpoints in the normalized frame and what they stand for.
struct Visibility_setup
{
  std::vector<Point> viewpoints;
  bool viewpoints_are_scanners = false;     // given by the user: they also vote by facing (scanner_votes.h)
  std::vector<Point> sensors;               // the sensor position of each solved point, or empty
  std::vector<std::size_t> viewpoint_group; // for the check of undecided pieces (undecided_pieces.h)
};

/// The given viewpoints mapped to the normalized frame, or the viewcube of that size.
inline Visibility_setup normalized_visibility(const Settings& settings, const Normalized_frame& frame)
{
  Visibility_setup visibility;
  visibility.viewpoints_are_scanners = !settings.viewpoints.empty();
  if (settings.viewpoints.empty())
    visibility.viewpoints = viewcube_viewpoints(settings.number_of_viewcube_viewpoints);
  for (const std::array<double, 3>& c : settings.viewpoints)
  {
    visibility.viewpoints.push_back(frame.to_normalized(c[0], c[1], c[2]));
    if (!is_finite(coordinates(visibility.viewpoints.back())))
      throw std::invalid_argument("orient_by_contraction_visibility: a viewpoint is too far from the points");
  }
  visibility.viewpoint_group = viewpoint_groups(visibility.viewpoints.size(), settings.viewpoints.empty());
  return visibility;
}

/// The second reading of the pieces flagged in `pieces` (open_pieces.h):
/// its side votes `votes`, each standing for `vote_scale` views, smoothed
/// as smooth_votes() does on `domain` (every point's, with this reading's
/// facing sides), then turned to the convex side (toward `sinks`) on the
/// pieces `open_pieces` of this reading. `read_again` receives it on those
/// pieces. It is smoothed on these pieces only (no smoothing crosses between
/// pieces) where they hold at most half the points. Where they hold more,
/// the analysis of a solver of their own costs more than smoothing every
/// point with the run's `solver`: on hippo1.ply, whose pieces read both ways
/// hold 78 % of its points, the call took 10 % longer.
template <typename ConcurrencyTag, typename Solver, typename SolverTraits>
bool read_pieces_again(Solver& solver, const SolverTraits& solver_traits, const Smoothing_domain& domain,
                       const std::vector<Point>& points, const std::vector<Point>& sinks,
                       const std::vector<char>& pieces, const std::vector<char>& open_pieces,
                       const std::vector<double>& votes, double vote_scale, const std::vector<double>& scales,
                       const std::function<bool(std::size_t)>& scale_done, std::vector<Vector>& read_again)
{
  const std::vector<std::size_t>& component = domain.component;
  const std::size_t on_pieces =
    std::size_t(std::count_if(component.begin(), component.end(), [&](std::size_t c) { return pieces[c] != 0; }));
  if (2 * on_pieces > points.size())
  {
    if (!smooth_votes(solver, domain, votes, vote_scale, scales, scale_done, nullptr, read_again))
      return false;
    turn_to_convex_side(points, sinks, component, open_pieces, read_again);
    return true;
  }
  const Graph_of_pieces sub = graph_of_pieces(domain.graph, component, pieces);
  const std::vector<Point> sub_points = in_order(points, sub.points);
  const std::vector<Vector> sub_normals = in_order(domain.input_normals, sub.points);
  const std::vector<std::size_t> sub_component = in_order(component, sub.points);
  const std::vector<std::pair<std::size_t, std::size_t> > sub_must_agree =
    reliable_edges(sub.graph, sub_points, sub_normals);
  const std::vector<double> sub_facing = in_order(domain.facing, sub.points);
  const Smoothing_domain sub_domain{sub.graph,      sub_component, domain.number_of_components,
                                    sub_must_agree, sub_normals,   sub_facing};
  auto pieces_solver = screened_laplacian_solver(combinatorial_laplacian(sub.graph), solver_traits,
                                                 mean_edge_slope(sub.graph, sub_points, sub_normals),
                                                 std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value);
  pieces_solver.start_without_contraction();
  std::vector<Vector> sub_read_again;
  if (!smooth_votes(pieces_solver, sub_domain, in_order(votes, sub.points), vote_scale, scales, scale_done, nullptr,
                    sub_read_again))
    return false;
  turn_to_convex_side(sub_points, in_order(sinks, sub.points), sub_component, open_pieces, sub_read_again);
  for (std::size_t t = 0; t < sub.points.size(); ++t)
    read_again[sub.points[t]] = sub_read_again[t];
  return true;
}

/// Steps 2-7 on orientable, distinct points in the normalized frame: N_out, and the votes.
template <typename ConcurrencyTag, typename SolverTraits>
bool orient_normalized(const std::vector<Point>& points, const std::vector<Vector>& input_normals,
                       const Settings& settings, const Visibility_setup& visibility,
                       const SolverTraits& solver_traits, const Progress& progress, std::vector<Vector>& oriented,
                       std::vector<int>& votes)
{
  const auto report = [&](const char* stage, const std::vector<Point>& where, const std::vector<Vector>& normals) {
    if (settings.observe)
      settings.observe(stage, where, normals);
  };
  report("input", points, input_normals);
  // Neighbourhoods with the tangential-favoured filter (eq. 3) and their Laplacian.
  const Neighborhoods neighborhoods =
    tangential_neighborhoods<ConcurrencyTag>(points, input_normals, settings.number_of_neighbors);
  std::size_t number_of_components = 0;
  const std::vector<std::size_t> component = label_components(
    neighborhoods.graph, [](std::size_t, std::size_t) { return true; }, number_of_components);
  auto solver = screened_laplacian_solver(combinatorial_laplacian(neighborhoods.graph), solver_traits,
                                          mean_edge_slope(neighborhoods.graph, points, input_normals),
                                          std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value);
  if (!progress.report(neighborhoods_done))
    return false;

  // The two images of each point that the views compare: x_i +- delta n_i, or p_i and the
  // contraction's s_i (eq. 1-2). Without any extent (all points coincide) nothing moves.
  std::vector<Point> outer(points), inner(points);
  const bool contract = settings.normal_offset == 0.;
  if (!contract)
  {
    normal_ends(points, input_normals, settings.normal_offset * neighborhoods.mean_extent, outer, inner);
    solver.start_without_contraction();
  }
  else
  {
    const double w_l = settings.contraction_weight ? *settings.contraction_weight
                                                   : Defaults::contraction_factor / neighborhoods.mean_extent;
    if (neighborhoods.mean_extent > 0. && std::isfinite(w_l) && w_l > 0.)
      if (!contract_points(solver, points, w_l, settings.attraction_weight, inner))
        inner = points;
  }
  report("contracted", inner, input_normals);
  if (!progress.report(contraction_done))
    return false;

  // Visibility votes from every viewpoint (Section 3.2), then N_vv (Section 3.3).
  const std::vector<Point>& viewpoints = visibility.viewpoints;
  // Scanner positions also vote by facing, for the points whose own sensor does not.
  const std::vector<int> sensor_side = sensor_votes(input_normals, points, visibility.sensors);
  const bool facing_from_viewpoints =
    visibility.viewpoints_are_scanners && some_point_lacks_a_sensor_vote(sensor_side);
  const std::size_t views = viewpoints.size() * (facing_from_viewpoints ? 2 : 1);
  const auto views_done_after = [&](std::size_t before) {
    return [&, before](std::size_t done) {
      return progress.report(contraction_done +
                             (voting_done - contraction_done) * double(before + done) / double(views));
    };
  };
  // With a single viewpoint there is no second group to compare with.
  const bool check_undecided = settings.viewpoint_agreement_threshold > 0. && viewpoints.size() >= 2;
  std::vector<std::vector<int> > group_votes;
  const double sample_share = view_share(points.size(), settings.view_sample_share);
  // Without scanner positions, pieces that the viewcube sees from both sides are voted from one side,
  // unless the caller says that every surface is closed.
  const bool find_open_pieces =
    !settings.assume_closed_surfaces && !visibility.viewpoints_are_scanners && visibility.sensors.empty();
  std::optional<Sides_seen> sides_seen;
  if (find_open_pieces)
    sides_seen.emplace(points, input_normals, neighborhoods.graph, component, number_of_components, viewpoints);
  if (!visibility_votes<ConcurrencyTag>(outer, inner, viewpoints, settings.hpr_radius_exponent, sample_share,
                                        views_done_after(0), votes, visibility.viewpoint_group,
                                        check_undecided ? &group_votes : nullptr,
                                        [&](std::size_t view, const std::vector<char>& visible) {
                                          if (sides_seen)
                                            sides_seen->add_view(view, visible);
                                        }))
    return false;
  std::vector<int> facing;
  if (facing_from_viewpoints &&
      !facing_votes<ConcurrencyTag>(points, input_normals, viewpoints, Defaults::facing_radius_exponent,
                                    views_done_after(viewpoints.size()), facing))
    return false;
  // A facing vote counts as much as every viewpoint agreeing (an upper view's on an open piece as
  // open_piece_facing_views), each view of a sample as 1 / share views.
  const double facing_weight = double(viewpoints.size()) * sample_share;
  const std::vector<double> two_sided_shares = sides_seen ? sides_seen->two_sided_shares() : std::vector<double>();
  std::vector<char> open = pieces_above(two_sided_shares, contract ? open_piece_two_sided_share
                                                                   : open_piece_two_sided_share_of_normal_ends);
  // A flat piece in a single layer over its mean plane (a terrain, a facade, a sheet under noise) is
  // open: read as closed, its noise layer would split into a top and a bottom (open_pieces.h).
  const std::vector<char> single_layer =
    sides_seen ? single_layer_pieces(points, component, sides_seen->planes(), neighborhoods.mean_extent)
               : std::vector<char>();
  for (std::size_t c = 0; c < single_layer.size(); ++c)
    open[c] = open[c] || single_layer[c];
  // The side the facing votes alone give each point (scanners, sensors, the upper views of an open
  // piece): added to the paper's votes, or replacing them on an open piece, and a result against it
  // counts as a disagreement (consistency_selection.h).
  const auto facing_sides = [&](const std::vector<char>& open_pieces) {
    std::vector<double> facing_side(points.size(), 0.);
    add_facing_votes(sensor_side, facing, 1., facing_side);
    if (!open_pieces.empty())
      sides_seen->vote_from_upper_side(open_pieces, open_piece_facing_views / double(viewpoints.size()),
                                       facing_side);
    return facing_side;
  };
  const std::vector<double> facing_side_of_point = facing_sides(open);
  const auto with_facing = [&](const std::vector<int>& view_votes, const std::vector<char>& open_pieces,
                               const std::vector<double>& facing_side) {
    std::vector<double> side = side_votes(input_normals, outer, inner, view_votes);
    for (std::size_t i = 0; i < side.size(); ++i)
      side[i] = (open_pieces.empty() || !open_pieces[component[i]] ? side[i] : 0.) + facing_weight * facing_side[i];
    return side;
  };
  const std::vector<double> side = with_facing(votes, open, facing_side_of_point);
  if (settings.observe)
    settings.observe("voted", points, orient_by_side_votes(input_normals, side));

  // Steps 6-7: the two smoothings and N_out, per scale of the confidence weights.
  const std::vector<std::pair<std::size_t, std::size_t> > must_agree =
    reliable_edges(neighborhoods.graph, points, input_normals);
  const Smoothing_domain domain{neighborhoods.graph, component,     number_of_components,
                                must_agree,          input_normals, facing_side_of_point};
  const std::vector<double>& scales = settings.confidence_weight_scales;
  // Pieces, not flat in one layer, that may be either a closed surface or a sheet under noise are
  // read both ways (open_pieces.h). A spanning tree may replace the reading of these pieces and of
  // the flat ones in one layer.
  std::vector<char> read_both_ways_pieces = pieces_above(two_sided_shares, open_piece_candidate_share);
  std::vector<char> tree_may_replace(read_both_ways_pieces);
  for (std::size_t c = 0; c < single_layer.size(); ++c)
  {
    read_both_ways_pieces[c] = read_both_ways_pieces[c] && !single_layer[c];
    tree_may_replace[c] = tree_may_replace[c] || single_layer[c];
  }
  std::vector<char> open_if_read_again(open);
  for (std::size_t c = 0; c < open_if_read_again.size(); ++c)
    open_if_read_again[c] = read_both_ways_pieces[c] ? !open[c] : open[c];
  const auto some = [](const std::vector<char>& pieces) {
    return std::find(pieces.begin(), pieces.end(), 1) != pieces.end();
  };
  const bool read_both_ways = some(read_both_ways_pieces);
  const bool try_tree = some(tree_may_replace);
  // Progress steps: each scale of each smoothed set of votes, then the spanning trees of the pieces
  // read both ways or flat and of the propagated pieces.
  const std::size_t steps = scales.size() * (1 + (read_both_ways ? 1 : 0) + (check_undecided ? 2 : 0)) +
                            (try_tree ? 1 : 0) + (check_undecided ? 1 : 0);
  std::size_t steps_done = 0;
  const auto step_done = [&] {
    return progress.report(voting_done + (1. - voting_done) * double(++steps_done) / double(steps + 1));
  };
  const auto scale_done = [&](std::size_t) { return step_done(); };
  if (!smooth_votes(
        solver, domain, side, 1. / sample_share, scales, scale_done,
        [&](const std::vector<Vector>& n) { report("first smoothing", points, n); }, oriented))
    return false;
  const std::vector<Point> toward_concave =
    open.empty() || contract ? std::vector<Point>() : neighbour_centroids(neighborhoods.graph, points);
  if (!open.empty())
    turn_to_convex_side(points, contract ? inner : toward_concave, component, open, oriented);
  // Each piece read both ways keeps the reading on which fewer reliable edges disagree; that or a
  // flat piece's reading gives way to a spanning tree's where that leaves far fewer disagreeing.
  if (read_both_ways)
  {
    const std::vector<double> facing_if_read_again = facing_sides(open_if_read_again);
    const Smoothing_domain domain_if_read_again{neighborhoods.graph, component,     number_of_components,
                                                must_agree,          input_normals, facing_if_read_again};
    std::vector<Vector> read_again(oriented);
    if (!read_pieces_again<ConcurrencyTag>(
          solver, solver_traits, domain_if_read_again, points, contract ? inner : toward_concave,
          read_both_ways_pieces, open_if_read_again, with_facing(votes, open_if_read_again, facing_if_read_again),
          1. / sample_share, scales, scale_done, read_again))
      return false;
    keep_fewer_disagreements(must_agree, component, read_both_ways_pieces, read_again, 1., oriented);
  }
  if (try_tree)
  {
    keep_spanning_tree_where_far_fewer_disagree<ConcurrencyTag>(points, input_normals, must_agree, component,
                                                                tree_may_replace, oriented);
    if (!step_done())
      return false;
  }

  // Optional: pieces on which the two viewpoint groups disagree are propagated.
  if (check_undecided && group_votes.size() == 2)
  {
    std::array<std::vector<Vector>, 2> group_oriented;
    for (std::size_t g = 0; g < 2; ++g)
      if (!smooth_votes(solver, domain, with_facing(group_votes[g], open, facing_side_of_point), 1. / sample_share,
                        scales, scale_done, nullptr, group_oriented[g]))
        return false;
    const std::vector<double> agreement =
      agreement_per_piece(group_oriented[0], group_oriented[1], component, number_of_components);
    std::vector<char> undecided(number_of_components, 0);
    for (std::size_t c = 0; c < number_of_components; ++c)
      undecided[c] = agreement[c] < settings.viewpoint_agreement_threshold;
    orient_pieces_by_spanning_tree<ConcurrencyTag>(points, input_normals, component, undecided, oriented);
    if (!step_done())
      return false;
  }
  report("solved", points, oriented);
  return true;
}

/// Steps 1-7 on the orientable points of `input`: `oriented` receives N_out
/// and `votes` c_i per orientable point, in the order of `input`. Exact
/// duplicates take the result of their first copy.
template <typename ConcurrencyTag, typename SolverTraits>
bool orient_orientable_points(const Orientable_input& input, const Settings& settings,
                              const SolverTraits& solver_traits, std::vector<Vector>& oriented,
                              std::vector<int>& votes)
{
  const std::size_t n = input.coordinates.size();
  oriented.clear();
  votes.clear();
  if (n == 0)
    return true;
  // Exact duplicates are oriented once, by their first copy.
  std::vector<std::size_t> representative;
  const std::size_t locations = merge_duplicates<ConcurrencyTag>(input.coordinates, representative);
  std::vector<std::array<double, 3> > unique_coordinates(locations),
    unique_sensors(input.sensors.empty() ? 0 : locations);
  std::vector<Vector> unique_normals(locations);
  for (std::size_t i = n; i-- > 0;)
  {
    unique_coordinates[representative[i]] = input.coordinates[i];
    unique_normals[representative[i]] = input.normals[i];
    if (!input.sensors.empty())
      unique_sensors[representative[i]] = input.sensors[i];
  }
  // Step 1: the normalized frame.
  const Normalized_frame frame = normalized_frame(unique_coordinates);
  std::vector<Point> normalized;
  normalized.reserve(locations);
  for (const std::array<double, 3>& c : unique_coordinates)
    normalized.push_back(frame.to_normalized(c[0], c[1], c[2]));
  Visibility_setup visibility = normalized_visibility(settings, frame);

  // Steps 2-7, on a subset of a large set (solved_subset.h), in Hilbert order (spatial_order.h).
  const std::vector<std::size_t> solved =
    solved_subset(unique_coordinates, settings.maximum_number_of_solved_points);
  const bool all_solved = solved.size() == locations;
  const std::vector<std::size_t> order = hilbert_order<ConcurrencyTag>(in_order(normalized, solved));
  const std::vector<std::size_t> solved_in_order = in_order(solved, order);
  for (std::size_t i = 0; !unique_sensors.empty() && i < solved_in_order.size(); ++i)
  {
    const std::array<double, 3>& c = unique_sensors[solved_in_order[i]];
    visibility.sensors.push_back(frame.to_normalized(c[0], c[1], c[2]));
  }
  // The stages are observed in the order of `solved`, as the caller gave the points.
  Settings ordered_settings = settings;
  if (settings.observe)
    ordered_settings.observe = [&](const char* stage, const std::vector<Point>& where,
                                   const std::vector<Vector>& normals) {
      settings.observe(stage, back_from_order(where, order), back_from_order(normals, order));
    };
  // Progress: solving takes most of a large set's time, carrying the rest.
  const double solving_share = all_solved ? 1. : 0.9;
  const Progress solving_progress{[&](double done) { return settings.progress.report(solving_share * done); }};
  std::vector<Vector> ordered_oriented;
  std::vector<int> ordered_votes;
  if (!orient_normalized<ConcurrencyTag>(in_order(normalized, solved_in_order),
                                         in_order(unique_normals, solved_in_order), ordered_settings, visibility,
                                         solver_traits, solving_progress, ordered_oriented, ordered_votes))
    return false;
  // Carried from the solved points in their Hilbert order: the search over them then touches less memory.
  std::vector<Vector> unique_oriented;
  std::vector<int> unique_votes;
  if (!carry_orientation<ConcurrencyTag>(
        normalized, unique_normals, solved_in_order, ordered_oriented, ordered_votes, settings.number_of_neighbors,
        [&](double done) { return settings.progress.report(solving_share + (1. - solving_share) * done); },
        unique_oriented, unique_votes))
    return false;
  if (settings.observe)
    settings.observe("output", normalized, unique_oriented);

  std::vector<Vector> representative_oriented(n);
  votes.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    representative_oriented[i] = unique_oriented[representative[i]];
    votes[i] = unique_votes[representative[i]];
  }
  oriented = flip(input.normals, representative_oriented);
  return true;
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif // CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_METHOD_H
