// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Orienting raw point sets by global contraction and visibility voting.
//
// A drop-in alternative to CGAL::mst_orient_normals(): the same range, the
// same property maps, the normal map written in place, the same return
// contract. The method is the paper's (Section 3), step by step; each step
// lives in its own header under Orient_by_contraction_visibility/internal/.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_H

#include <CGAL/Orient_by_contraction_visibility/named_parameters.h>
#include <CGAL/Orient_by_contraction_visibility/internal/unique_points.h>
#include <CGAL/Orient_by_contraction_visibility/internal/normalization.h>
#include <CGAL/Orient_by_contraction_visibility/internal/orientable_input.h>
#include <CGAL/Orient_by_contraction_visibility/internal/neighborhoods.h>
#include <CGAL/Orient_by_contraction_visibility/internal/laplacian.h>
#include <CGAL/Orient_by_contraction_visibility/internal/screened_laplacian_solver.h>
#include <CGAL/Orient_by_contraction_visibility/internal/contraction.h>
#include <CGAL/Orient_by_contraction_visibility/internal/hidden_point_removal.h>
#include <CGAL/Orient_by_contraction_visibility/internal/visibility_voting.h>
#include <CGAL/Orient_by_contraction_visibility/internal/scanner_votes.h>
#include <CGAL/Orient_by_contraction_visibility/internal/open_pieces.h>
#include <CGAL/Orient_by_contraction_visibility/internal/confidence_smoothing.h>
#include <CGAL/Orient_by_contraction_visibility/internal/majority_regions.h>
#include <CGAL/Orient_by_contraction_visibility/internal/consistency_selection.h>
#include <CGAL/Orient_by_contraction_visibility/internal/undecided_pieces.h>
#include <CGAL/Orient_by_contraction_visibility/internal/solved_subset.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {

/// Default parameters of the method, from the paper unless a comment says
/// which measurement chose them.
struct Defaults
{
  static constexpr std::size_t number_of_neighbors = 10; // Section 3.1; eq. 3 keeps k/2
  static constexpr double attraction_weight = 2.;        // W_H, Section 3.1
  static constexpr double contraction_factor = 1. / 5.;  // W_L = 1 / (5 E), Section 3.1
  static constexpr double hpr_radius_exponent = 1.;      // gamma of HPR, see README's accuracy table
  /// Scales alpha of the eq. 4 weights W(c) = alpha c^2 tried, the most
  /// self-consistent result kept (see consistency_selection.h). {1} is the
  /// paper's formulation. On 16 CGAL meshes x {clean, 0.5 %, 1 % noise},
  /// 30K points, PCA k = 18 normals (doc/tuning.md), adding 0.01 lifted the
  /// mean outward share from 89.6 % to 91.3 % (mst_orient_normals: 77.7 %) and
  /// cut the cases more than half a point below mst_orient_normals from 9 to 5.
  static std::vector<double> confidence_weight_scales() { return {1., 0.01}; }
  /// Larger sets are solved on a subset this size and the signs carried to
  /// the rest (solved_subset.h). 1M points sampled on CGAL's meshes, PCA
  /// k = 18 normals, outward share with every point solved / 200K / 100K /
  /// 50K solved: armadillo 99.9993 / 99.9999 / 99.9999 / 99.93 %, the thin
  /// blade 99.985 / 99.979 / 99.982 / 99.82 %. Time on armadillo, 1M points
  /// (doc/benchmark_results.md): 161.4 s every point solved, 6.09 s with
  /// 100K; mst_orient_normals 20.6 s.
  static constexpr std::size_t maximum_number_of_solved_points = 100000;
  /// Pieces on which the viewcube's face centres and its corners, each voting
  /// alone, agree on less than this share of the points are oriented by a
  /// minimum spanning tree (undecided_pieces.h); 0 never does. With 0.8, on
  /// 30K points, PCA k = 18 normals, clean / 0.5 % / 1 % noise (doc/tuning.md,
  /// "Pieces the viewpoints do not decide"): 50 meshes not in the tuning table,
  /// mean 86.01 -> 88.00 % (mst_orient_normals 84.49 %), cases more than half a
  /// point below it 19 -> 9; the tuning table's 48 cases 91.28 -> 91.48 %, 5 -> 3.
  /// Not the default: it doubles the time on noisy input (bunny00 at 1 % noise
  /// 4.53 -> 8.96 s) and loses up to 44 points on cases it sends to the tree.
  static constexpr double viewpoint_agreement_threshold = 0.;
  /// Share of the points (at least 10,000) that the hidden point removal of
  /// each viewpoint sees, each view its own sample (visibility_voting.h); the
  /// votes are scaled by its inverse. 1: every view sees every point, as in
  /// the paper; lower shares lose up to 19 points (doc/tuning.md, "Samples of
  /// the views").
  static constexpr double view_sample_share = 1.;
  static constexpr std::size_t number_of_viewcube_viewpoints = 14; // Section 3.2
};

namespace internal {

/// Appends the sensor position of `key` (non-finite coordinates: no sensor vote).
template <typename ViewpointMap, typename Key>
void read_sensor(const ViewpointMap& viewpoint_map, const Key& key, std::vector<std::array<double, 3> >& sensors)
{
  sensors.push_back(coordinates(get(viewpoint_map, key)));
}
template <typename Key>
void read_sensor(internal_np::Param_not_found, const Key&, std::vector<std::array<double, 3> >&) {}

template <typename ConfidenceMap, typename Key>
void put_confidence(const ConfidenceMap& confidence_map, Key& key, int vote)
{
  put(confidence_map, key, vote);
}
template <typename Key>
void put_confidence(internal_np::Param_not_found, Key&, int) {}

/// Receives the intermediate results of the method (for figures and
/// debugging): a stage name ("input", "contracted", "voted", "first
/// smoothing", "solved", "output"), points in the normalized frame (the
/// contracted ones for "contracted") and the normals at that stage. The
/// stages up to "solved" see the solved points only; "output" sees every
/// distinct point. "first smoothing" is reported for the first confidence
/// weight scale only.
typedef std::function<void(const char*, const std::vector<Point>&, const std::vector<Vector>&)> Stage_observer;

/// Progress of the stages, as shares of a typical run's time.
struct Progress
{
  std::function<bool(double)> callback;
  bool report(double done) const { return !callback || callback(done); }
};
constexpr double neighborhoods_done = 0.08;
constexpr double contraction_done = 0.15;
constexpr double voting_done = 0.90;

/// Steps 6-7 from the side votes (visibility_voting.h), each standing for `vote_scale` views (the
/// inverse of the share of the points each view saw): for each scale of the confidence weights, the
/// visibility-confidence-weighted smoothing (eq. 4), the majority-determined
/// smoothing (eq. 5) and N_out = Flip(N_in, N_sm). Each piece keeps its most
/// consistent result; once every piece has a result without disagreement
/// the later scales, which could not replace it, are not solved.
/// `scale_done(s)` is called after scale s and stops the smoothing
/// (returning false) when it returns false.
template <typename Solver>
bool smooth_votes(Solver& solver, const Neighbor_graph& graph,
                  const std::vector<std::size_t>& component, std::size_t number_of_components,
                  const std::vector<std::pair<std::size_t, std::size_t> >& must_agree,
                  const std::vector<Vector>& input_normals, const std::vector<double>& votes, double vote_scale,
                  const std::vector<double>& confidence_weight_scales,
                  const std::function<bool(std::size_t)>& scale_done,
                  const std::function<void(const std::vector<Vector>&)>& first_smoothing,
                  std::vector<Vector>& oriented)
{
  const std::vector<Vector> voted = orient_by_side_votes(input_normals, votes);
  const std::vector<double> visibility = visibility_weights(votes, component, number_of_components);
  // W(c) = alpha c^2 of the vote c * vote_scale the views would have given all together.
  const double vote_weight = vote_scale * vote_scale;
  std::vector<std::size_t> fewest_disagreements(number_of_components, std::size_t(-1));
  std::vector<Vector> previous_smoothed;
  oriented = input_normals;
  for (std::size_t s = 0; s < confidence_weight_scales.size(); ++s)
  {
    if (std::all_of(fewest_disagreements.begin(), fewest_disagreements.end(), [](std::size_t c) { return c == 0; }))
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
    std::vector<Vector> majority_smoothed;
    if (!smooth_from_majority(solver, consistent, majority_points(graph, consistent, component, number_of_components),
                              majority_smoothed))
      majority_smoothed = consistent;
    const std::vector<Vector> candidate = flip(input_normals, majority_smoothed);
    const std::vector<std::size_t> count = disagreements(must_agree, candidate, component, number_of_components);
    for (std::size_t i = 0; i < input_normals.size(); ++i)
      if (count[component[i]] < fewest_disagreements[component[i]])
        oriented[i] = candidate[i];
    for (std::size_t c = 0; c < number_of_components; ++c)
      fewest_disagreements[c] = (std::min)(fewest_disagreements[c], count[c]);
    if (!scale_done(s))
      return false;
  }
  return true;
}

/// Viewpoints of the method and, for the optional check of undecided pieces
/// (undecided_pieces.h), the group of each and the agreement threshold (0: no check).
struct Visibility_setup
{
  std::vector<Point> viewpoints;
  bool viewpoints_are_scanners = false; // given by the user: they also vote by facing (scanner_votes.h)
  std::vector<Point> sensors;           // the sensor position of each point, or empty
  std::vector<std::size_t> viewpoint_group;
  double agreement_threshold = 0.;
  double sample_share = 1.; // requested share of the points each view sees
};

/// The method on orientable points in the normalized frame: N_out, and the votes.
template <typename ConcurrencyTag, typename SolverTraits>
bool orient_normalized(const std::vector<Point>& points, const std::vector<Vector>& input_normals,
                       std::size_t number_of_neighbors, double attraction_weight, double contraction_factor,
                       const double* contraction_weight, const Visibility_setup& visibility,
                       double hpr_radius_exponent, const std::vector<double>& confidence_weight_scales,
                       const SolverTraits& solver_traits, const Progress& progress,
                       const Stage_observer& observe, std::vector<Vector>& oriented, std::vector<int>& votes)
{
  const auto report = [&](const char* stage, const std::vector<Point>& where, const std::vector<Vector>& normals) {
    if (observe)
      observe(stage, where, normals);
  };
  report("input", points, input_normals);
  // Neighbourhoods with the tangential-favoured filter (eq. 3) and their Laplacian.
  const Neighborhoods neighborhoods =
    tangential_neighborhoods<ConcurrencyTag>(points, input_normals, number_of_neighbors);
  std::size_t number_of_components = 0;
  const std::vector<std::size_t> component = label_components(
    neighborhoods.graph, [](std::size_t, std::size_t) { return true; }, number_of_components);
  auto solver = screened_laplacian_solver(combinatorial_laplacian(neighborhoods.graph), solver_traits,
                                          mean_edge_slope(neighborhoods.graph, points, input_normals),
                                          std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value);
  if (!progress.report(neighborhoods_done))
    return false;

  // One contraction (eq. 1-2). Without any extent (all points coincide) nothing moves.
  std::vector<Point> contracted(points);
  const double w_l = contraction_weight ? *contraction_weight : contraction_factor / neighborhoods.mean_extent;
  if (neighborhoods.mean_extent > 0. && std::isfinite(w_l) && w_l > 0.)
    if (!contract_points(solver, points, w_l, attraction_weight, contracted))
      contracted = points;
  report("contracted", contracted, input_normals);
  if (!progress.report(contraction_done))
    return false;

  // Visibility votes from every viewpoint (Section 3.2), then N_vv (Section 3.3).
  const std::vector<Point>& viewpoints = visibility.viewpoints;
  const std::size_t views = viewpoints.size() * (visibility.viewpoints_are_scanners ? 2 : 1);
  const auto views_done_after = [&](std::size_t before) {
    return [&, before](std::size_t done) {
      return progress.report(contraction_done +
                             (voting_done - contraction_done) * double(before + done) / double(views));
    };
  };
  // With a single viewpoint there is no second group to compare with.
  const bool check_undecided = visibility.agreement_threshold > 0. && viewpoints.size() >= 2;
  std::vector<std::vector<int> > group_votes;
  const double sample_share = view_share(points.size(), visibility.sample_share);
  // Without scanner positions, pieces that the viewcube sees from both sides are voted from one side.
  const bool find_open_pieces = !visibility.viewpoints_are_scanners && visibility.sensors.empty();
  std::optional<Sides_seen> sides_seen;
  if (find_open_pieces)
    sides_seen.emplace(points, input_normals, component, number_of_components, viewpoints);
  if (!visibility_votes<ConcurrencyTag>(
        points, contracted, viewpoints, hpr_radius_exponent, sample_share, views_done_after(0), votes,
        visibility.viewpoint_group, check_undecided ? &group_votes : nullptr,
        [&](std::size_t view, const std::vector<char>& visible) {
          if (sides_seen)
            sides_seen->add_view(view, visible);
        }))
    return false;
  std::vector<int> facing;
  if (visibility.viewpoints_are_scanners &&
      !facing_votes<ConcurrencyTag>(points, input_normals, viewpoints, hpr_radius_exponent,
                                    views_done_after(viewpoints.size()), facing))
    return false;
  // A facing vote counts as much as every viewpoint agreeing, each view of a sample as 1 / share views.
  const double facing_weight = double(viewpoints.size()) * sample_share;
  const std::vector<char> open = sides_seen ? sides_seen->open_pieces() : std::vector<char>();
  const auto with_facing = [&](const std::vector<int>& contraction_votes) {
    std::vector<double> side = side_votes(input_normals, points, contracted, contraction_votes);
    add_facing_votes(input_normals, points, facing, visibility.sensors, facing_weight, side);
    if (!open.empty())
      sides_seen->vote_from_upper_side(open, facing_weight, side);
    return side;
  };
  const std::vector<double> side = with_facing(votes);
  if (observe)
    observe("voted", points, orient_by_side_votes(input_normals, side));

  // Steps 6-7: the two smoothings and N_out, per scale of the confidence weights.
  const std::vector<std::pair<std::size_t, std::size_t> > must_agree =
    reliable_edges(neighborhoods.graph, points, input_normals);
  // Progress steps: each scale of each smoothed set of votes, then the propagated pieces.
  const std::size_t steps = confidence_weight_scales.size() * (check_undecided ? 3 : 1) + (check_undecided ? 1 : 0);
  std::size_t steps_done = 0;
  const auto step_done = [&] {
    return progress.report(voting_done + (1. - voting_done) * double(++steps_done) / double(steps + 1));
  };
  const auto scale_done = [&](std::size_t) { return step_done(); };
  if (!smooth_votes(solver, neighborhoods.graph, component, number_of_components, must_agree,
                    input_normals, side, 1. / sample_share, confidence_weight_scales, scale_done,
                    [&](const std::vector<Vector>& n) { report("first smoothing", points, n); }, oriented))
    return false;
  if (!open.empty())
    turn_to_convex_side(points, contracted, component, open, oriented);

  // Optional: pieces on which the two viewpoint groups disagree are propagated.
  if (check_undecided && group_votes.size() == 2)
  {
    std::array<std::vector<Vector>, 2> group_oriented;
    for (std::size_t g = 0; g < 2; ++g)
      if (!smooth_votes(solver, neighborhoods.graph, component, number_of_components, must_agree,
                        input_normals, with_facing(group_votes[g]), 1. / sample_share, confidence_weight_scales,
                        scale_done,
                        nullptr, group_oriented[g]))
        return false;
    const std::vector<double> agreement =
      agreement_per_piece(group_oriented[0], group_oriented[1], component, number_of_components);
    std::vector<std::vector<std::size_t> > undecided(number_of_components);
    for (std::size_t i = 0; i < points.size(); ++i)
      if (agreement[component[i]] < visibility.agreement_threshold)
        undecided[component[i]].push_back(i);
    for (const std::vector<std::size_t>& piece : undecided)
      orient_piece_by_spanning_tree(points, input_normals, piece, oriented);
    if (!step_done())
      return false;
  }
  report("solved", points, oriented);
  return true;
}

/// The viewpoints a user gave, in the input's coordinates; empty for the
/// default viewcube, which is placed in the normalized frame.
template <typename ViewpointRange>
std::vector<std::array<double, 3> > given_viewpoints(const ViewpointRange& range)
{
  std::vector<std::array<double, 3> > viewpoints;
  for (const auto& v : range)
  {
    viewpoints.push_back(coordinates(v));
    if (!is_finite(viewpoints.back()))
      throw std::invalid_argument("orient_by_contraction_visibility: a viewpoint has a non-finite coordinate");
  }
  if (viewpoints.empty())
    throw std::invalid_argument("orient_by_contraction_visibility: the viewpoint range is empty");
  return viewpoints;
}

inline std::vector<std::array<double, 3> > given_viewpoints(internal_np::Param_not_found) { return {}; }

/// The viewpoints in the normalized frame: the given ones mapped to it, or the viewcube of that size.
inline std::vector<Point> normalized_viewpoints(const std::vector<std::array<double, 3> >& given,
                                                std::size_t viewcube_size, const Normalized_frame& frame)
{
  if (given.empty())
    return viewcube_viewpoints(viewcube_size);
  std::vector<Point> viewpoints;
  for (const std::array<double, 3>& c : given)
  {
    viewpoints.push_back(frame.to_normalized(c[0], c[1], c[2]));
    if (!is_finite(coordinates(viewpoints.back())))
      throw std::invalid_argument("orient_by_contraction_visibility: a viewpoint is too far from the points");
  }
  return viewpoints;
}

template <typename ScaleRange>
std::vector<double> to_scales(const ScaleRange& range)
{
  std::vector<double> scales;
  for (const auto& s : range)
  {
    if (!(std::isfinite(double(s)) && double(s) > 0.))
      throw std::invalid_argument("orient_by_contraction_visibility: confidence_weight_scales must be positive and finite");
    scales.push_back(double(s));
  }
  if (scales.empty())
    throw std::invalid_argument("orient_by_contraction_visibility: confidence_weight_scales is empty");
  return scales;
}

inline void check_parameter(bool valid, const char* message)
{
  if (!valid)
    throw std::invalid_argument(std::string("orient_by_contraction_visibility: ") + message);
}

} // namespace internal
} // namespace Orient_by_contraction_visibility

/**
   \ingroup PkgOrientByContractionVisibility

   Orients the normals of the range `points` by global Laplacian contraction
   and visibility voting (Wu et al., "Orienting Raw Point Sets by Global
   Contraction and Visibility Voting"). Only the signs of the normals change;
   the normals written are of unit length.

   The points are normalized (bounding box centred at the origin, diagonal
   1.6); the k nearest neighbours of each point are filtered to the k/2 with
   the smallest tangential-favoured distance; the points are contracted once
   by a constrained Laplacian smoothing; the input and contracted points are
   seen together from each viewpoint by the hidden point removal operator,
   which votes a confidence c_i per point; the normals are flipped by the
   votes and the contraction vectors, then smoothed twice with the Laplacian,
   weighted by c_i^2 and by the majority orientation of each connected piece.
   Given `viewpoints` (scanner positions) or a `viewpoint_map`, the points also
   vote for the side of their normal that faces their scanners. Without them,
   a piece that the viewcube sees from both sides (an open sheet: a one-sided
   scan, a terrain) is voted by the viewpoints on the upper side of its mean
   plane only, then turned to its convex side if it has one.
   A set of more than `maximum_number_of_solved_points` distinct points is
   solved on a subset of that size, chosen by the points' coordinates (not
   their order), and every other point takes the sign its nearest solved
   points agree on.

   Points with non-finite coordinates, or a zero or non-finite normal, cannot
   be oriented: they are moved to the end of the range, keeping their order
   and their normal untouched, as `mst_orient_normals()` does with the points
   it cannot orient. Every other point is oriented; when all are, the range
   keeps its order. Each connected piece of the neighbour graph gets its own
   majority, so disconnected pieces are oriented independently.

   \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`
   (neighbour search and viewpoints run in parallel); both give identical results.
   \tparam PointRange a model of `Range` with bidirectional iterators whose value
   type is the key type of the point and normal maps.
   \tparam NamedParameters a sequence of named parameters.

   \param points the input points, reordered as described above.
   \param np an optional sequence of named parameters among the ones listed below.
   A chain that uses this package's own parameters begins with one of them or
   with `CGAL::parameters::orientation_parameters()`.

   \cgalNamedParamsBegin
     \cgalParamNBegin{point_map}
       \cgalParamDescription{a property map associating points to the elements of `points`}
       \cgalParamType{a model of `ReadablePropertyMap` with value type `geom_traits::Point_3`}
       \cgalParamDefault{`CGAL::Identity_property_map<geom_traits::Point_3>`}
     \cgalParamNEnd
     \cgalParamNBegin{normal_map}
       \cgalParamDescription{a property map associating normals to the elements of `points`;
                             read as the unoriented normals, written with the oriented ones}
       \cgalParamType{a model of `ReadWritePropertyMap` with value type `geom_traits::Vector_3`}
       \cgalParamDefault{none: this parameter is required}
     \cgalParamNEnd
     \cgalParamNBegin{number_of_neighbors}
       \cgalParamDescription{k, the number of nearest neighbours searched; the k/2 with the
                             smallest tangential-favoured distance (paper, eq. 3) are kept}
       \cgalParamType{`std::size_t`, at least 1; larger than the number of points, it is clamped}
       \cgalParamDefault{10}
     \cgalParamNEnd
     \cgalParamNBegin{attraction_weight}
       \cgalParamDescription{W_H, the weight keeping contracted points near the input ones}
       \cgalParamType{`double`, positive}
       \cgalParamDefault{2}
     \cgalParamNEnd
     \cgalParamNBegin{contraction_weight}
       \cgalParamDescription{W_L, the weight of the Laplacian in the contraction, in the
                             normalized frame (inverse length)}
       \cgalParamType{`double`, positive}
       \cgalParamDefault{1/(5E), E the mean distance of a point to its k nearest neighbours}
     \cgalParamNEnd
     \cgalParamNBegin{viewpoints}
       \cgalParamDescription{the scanner positions, in the points' own coordinates (the frame of
                             `point_map`): they replace the viewcube in the visibility voting, and
                             each point that one of them sees (hidden point removal of the points
                             alone) also votes for the side of its normal that faces it, as much
                             as all the viewpoints agreeing. The facing votes decide open sheets,
                             which have no inside (an airborne scan: one position above it gives
                             98.6 % of CGAL's `b9_training.ply` up, against 39.6 % with the
                             viewcube). Give only positions the points were seen from: a viewpoint
                             behind a one-sided scan votes for its back}
       \cgalParamType{a range of points with `x()`, `y()`, `z()`, not empty, finite}
       \cgalParamDefault{the viewcube of `number_of_viewcube_viewpoints`, which does not vote by facing}
     \cgalParamNEnd
     \cgalParamNBegin{number_of_viewcube_viewpoints}
       \cgalParamDescription{when no `viewpoints` are given, the viewpoints on the cube [-1,1]^3 around
                             the bounding box centred at the origin with a diagonal of 1.6: 6 (the
                             face centres), 14 (and the corners, the paper's) or 26 (and the edge
                             midpoints)}
       \cgalParamType{`std::size_t`: 6, 14 or 26}
       \cgalParamDefault{14}
     \cgalParamNEnd
     \cgalParamNBegin{viewpoint_map}
       \cgalParamDescription{a property map associating with each point the position of the sensor
                             that acquired it, in the points' own coordinates (E57 and many PLY
                             exports carry it): the point votes for the side of its normal facing
                             its sensor, as much as all the viewpoints agreeing. A non-finite
                             position gives no vote}
       \cgalParamType{a model of `ReadablePropertyMap` with a value type with `x()`, `y()`, `z()`}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{hpr_radius_exponent}
       \cgalParamDescription{gamma of the hidden point removal: the flipping sphere's radius is
                             the largest distance to the viewpoint times 10^gamma; larger values
                             see more points, including some that are hidden}
       \cgalParamType{`double`, finite}
       \cgalParamDefault{1}
     \cgalParamNEnd
     \cgalParamNBegin{view_sample_share}
       \cgalParamDescription{the share of the points (but at least 10,000) that the hidden point
                             removal of each viewpoint sees: each view takes its own sample, drawn
                             by a hash of the coordinates (so independent of the range's order),
                             and the votes are scaled by the inverse share in the smoothing
                             weights. The convex hulls shrink in proportion, but over 16 CGAL
                             meshes (30,000 points, a third of them per view) the whole call got
                             only 15-25 % faster, and single cases lost up to 4.5 points clean
                             and 19 points under noise (doc/tuning.md, "Samples of the views"):
                             keep 1 unless the input is clean and time matters. Above 10,000
                             points the result then depends on the exact coordinates (a
                             translation may change a few signs)}
       \cgalParamType{`double` in (0, 1]}
       \cgalParamDefault{1: every view sees every point, as in the paper}
     \cgalParamNEnd
     \cgalParamNBegin{confidence_weight_scales}
       \cgalParamDescription{the scales alpha of the weights W(c) = alpha c^2 of the first smoothing
                             (paper, eq. 4) to try; each connected piece keeps the result with the
                             fewest disagreements between neighbours whose normals must agree.
                             `{1.}` is the paper's formulation}
       \cgalParamType{a range of positive `double`, not empty}
       \cgalParamDefault{`{1., 0.01}`}
     \cgalParamNEnd
     \cgalParamNBegin{maximum_number_of_solved_points}
       \cgalParamDescription{the method is solved on at most this many points; the signs of the
                             others are carried from their nearest solved points (those kept by the
                             tangential-favoured distance), which costs one neighbour query per point.
                             `std::numeric_limits<std::size_t>::max()` solves every point (the
                             paper's formulation); small values lose accuracy on thin parts}
       \cgalParamType{`std::size_t`, at least 1}
       \cgalParamDefault{100000}
     \cgalParamNEnd
     \cgalParamNBegin{viewpoint_agreement_threshold}
       \cgalParamDescription{the viewpoints are split in two groups (for the default ones, the 6
                             face centres and the 8 corners; for a given range, its even and odd
                             positions) whose votes are smoothed separately; a connected piece of
                             more than 18 points on which the two results agree on less than this
                             share of its points is oriented by `mst_orient_normals()` over 18
                             neighbours instead, keeping that function's sign unless the visibility
                             result disagrees with it on more than two thirds of the points the tree
                             reaches (points it does not reach keep the visibility result). For open
                             sheets, which have no inside: with 0.8, 10 of the 19 cases more than
                             half a point below `mst_orient_normals()` among 150 measured on CGAL's
                             meshes were lifted to it (doc/tuning.md). Each group goes through both
                             smoothings for every confidence weight scale (four more sparse solves
                             per scale): up to twice the time on noisy input. Order a given range so
                             that its even and its odd positions each surround the shape (the
                             default viewcube written out in its usual order splits into a lower and
                             an upper half instead); with a single viewpoint there is no second group
                             and the parameter has no effect}
       \cgalParamType{`double` in [0, 1]}
       \cgalParamDefault{0: every piece keeps its visibility orientation}
     \cgalParamNEnd
     \cgalParamNBegin{confidence_map}
       \cgalParamDescription{receives the visibility vote c_i of each point (0 for points that
                             cannot be oriented)}
       \cgalParamType{a model of `WritablePropertyMap` with value type `int`}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{sparse_linear_solver}
       \cgalParamDescription{the solver of the symmetric positive definite systems of the
                             contraction and the smoothings. An iterative solver (`S` derived
                             from `Eigen::IterativeSolverBase`) starts from the target of each
                             system and stops on its own tolerance and iteration limit, relative
                             to the correction of the target; a result stopped by the limit is
                             used as it stands. The majority step's smaller system (the points
                             outside the majority) gets a solver of the same type. Under
                             `Parallel_tag`, `Eigen::ConjugateGradient` on `Eigen::Lower |
                             Eigen::Upper` solves the three coordinates on two threads}
       \cgalParamType{`CGAL::Eigen_solver_traits<S>` with `S` an Eigen sparse solver for
                      symmetric positive definite matrices}
       \cgalParamDefault{`Eigen::SimplicialLDLT` while its factor keeps at most 80 non-zeros per
                         row (clean, surface-like neighbourhoods), else
                         `Eigen::ConjugateGradient` with `Eigen::IncompleteCholesky`, tolerance
                         10^-4: with noise the factor fills in; a neighbourhood graph whose
                         edges leave the tangent planes by a mean slope above 0.2 goes to
                         conjugate gradients at once (doc/tuning.md, "Sparse solver")}
     \cgalParamNEnd
     \cgalParamNBegin{callback}
       \cgalParamDescription{called with the progress in [0,1] on the calling thread; when it
                             returns `false` the algorithm stops, every normal is left as it was,
                             and `points.begin()` is returned}
       \cgalParamType{`std::function<bool(double)>`}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{stage_observer}
       \cgalParamDescription{called with each stage's intermediate result, for figures and
                             debugging: the stage name ("input", "contracted", "voted",
                             "first smoothing", "solved", "output"), the points in the normalized
                             frame (the contracted points for "contracted") and the normals then.
                             The stages up to "solved" see the solved points; "output" sees every
                             distinct point}
       \cgalParamType{`std::function<void(const char*, const std::vector<Epick::Point_3>&,
                      const std::vector<Epick::Vector_3>&)>`}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{geom_traits}
       \cgalParamDescription{an instance of a geometric traits class}
       \cgalParamType{a model of `Kernel`}
       \cgalParamDefault{the kernel deduced from the point type of `point_map`}
     \cgalParamNEnd
   \cgalNamedParamsEnd

   \return an iterator to the first point whose normal could not be oriented
   (`points.end()` when all were), or `points.begin()` when the callback stopped
   the algorithm. `points.erase(result, points.end())` removes what is left unoriented.

   \throws std::invalid_argument, before anything is read or written, when a
   parameter has an impossible value (k = 0, a non-positive or non-finite
   weight, a non-finite gamma, an empty or non-finite viewpoint range, a
   viewpoint too far from the points to be mapped to the normalized frame
   (only then after reading the points, still before writing), a viewcube
   size other than 6, 14 or 26, no
   point to solve, an agreement threshold outside [0, 1], a view sample share
   outside (0, 1]).
   Bad data (empty range, non-finite coordinates, zero normals, duplicates,
   degenerate configurations) never throws.
*/
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag,
          typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
typename PointRange::iterator
orient_by_contraction_visibility(PointRange& points, const NamedParameters& np = parameters::default_values())
{
  namespace oriented = CGAL::Orient_by_contraction_visibility;
  using oriented::internal::Point;
  using oriented::internal::Vector;
  using parameters::choose_parameter;
  using parameters::get_parameter;

  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Point_map PointMap;
  typedef typename NP_helper::Normal_map NormalMap;
  typedef typename NP_helper::Geom_traits Geom_traits;
  typedef typename Geom_traits::FT FT;
  typedef typename Geom_traits::Vector_3 Vector_3;
  typedef oriented::internal::Default_sparse_linear_solver Default_solver;
  typedef typename internal_np::Lookup_named_param_def<internal_np::sparse_linear_solver_t, NamedParameters,
                                                       Default_solver>::reference Solver_traits;
  typedef typename std::decay<Solver_traits>::type Solver_traits_type;
  static_assert(NP_helper::has_normal_map(),
                "orient_by_contraction_visibility needs a normal_map named parameter: the normals to orient");

  // Parameters: checked before anything is touched.
  const PointMap point_map = NP_helper::get_point_map(points, np);
  const NormalMap normal_map = NP_helper::get_normal_map(points, np);
  const auto k = choose_parameter(get_parameter(np, internal_np::number_of_neighbors),
                                  oriented::Defaults::number_of_neighbors);
  const double attraction_weight = choose_parameter(get_parameter(np, internal_np::attraction_weight),
                                                    oriented::Defaults::attraction_weight);
  const bool has_contraction_weight =
    !parameters::is_default_parameter<NamedParameters, internal_np::contraction_weight_t>::value;
  const double contraction_weight =
    choose_parameter(get_parameter(np, internal_np::contraction_weight), 1.);
  const double hpr_radius_exponent = choose_parameter(get_parameter(np, internal_np::hpr_radius_exponent),
                                                      oriented::Defaults::hpr_radius_exponent);
  oriented::internal::Visibility_setup visibility;
  const std::vector<std::array<double, 3> > given_viewpoints =
    oriented::internal::given_viewpoints(get_parameter(np, internal_np::viewpoints));
  const std::size_t viewcube_size = choose_parameter(get_parameter(np, internal_np::number_of_viewcube_viewpoints),
                                                     oriented::Defaults::number_of_viewcube_viewpoints);
  oriented::internal::check_parameter(viewcube_size == 6 || viewcube_size == 14 || viewcube_size == 26,
                                      "number_of_viewcube_viewpoints must be 6, 14 or 26");
  visibility.viewpoint_group = oriented::internal::viewpoint_groups(
    given_viewpoints.empty() ? oriented::internal::viewcube_viewpoints(viewcube_size).size() : given_viewpoints.size(),
    given_viewpoints.empty());
  visibility.viewpoints_are_scanners = !given_viewpoints.empty();
  visibility.agreement_threshold = choose_parameter(get_parameter(np, internal_np::viewpoint_agreement_threshold),
                                                    oriented::Defaults::viewpoint_agreement_threshold);
  visibility.sample_share = choose_parameter(get_parameter(np, internal_np::view_sample_share),
                                             oriented::Defaults::view_sample_share);
  const std::vector<double> confidence_weight_scales = oriented::internal::to_scales(
    choose_parameter(get_parameter(np, internal_np::confidence_weight_scales),
                     oriented::Defaults::confidence_weight_scales()));
  oriented::internal::check_parameter(k >= 1, "number_of_neighbors must be at least 1");
  oriented::internal::check_parameter(std::isfinite(attraction_weight) && attraction_weight > 0.,
                                      "attraction_weight must be positive and finite");
  oriented::internal::check_parameter(std::isfinite(contraction_weight) && contraction_weight > 0.,
                                      "contraction_weight must be positive and finite");
  oriented::internal::check_parameter(std::isfinite(hpr_radius_exponent),
                                      "hpr_radius_exponent must be finite");
  oriented::internal::check_parameter(visibility.agreement_threshold >= 0. && visibility.agreement_threshold <= 1.,
                                      "viewpoint_agreement_threshold must be in [0, 1]");
  oriented::internal::check_parameter(visibility.sample_share > 0. && visibility.sample_share <= 1.,
                                      "view_sample_share must be in (0, 1]");
  const auto maximum_solved = choose_parameter(get_parameter(np, internal_np::maximum_number_of_solved_points),
                                               oriented::Defaults::maximum_number_of_solved_points);
  oriented::internal::check_parameter(maximum_solved >= 1, "maximum_number_of_solved_points must be at least 1");
  const Default_solver default_solver;
  const Solver_traits_type solver_traits =
    choose_parameter(parameters::get_parameter_reference(np, internal_np::sparse_linear_solver), default_solver);
  const oriented::internal::Progress progress{
    choose_parameter(get_parameter(np, internal_np::callback), std::function<bool(double)>())};
  const oriented::internal::Stage_observer observe =
    choose_parameter(get_parameter(np, internal_np::stage_observer), oriented::internal::Stage_observer());

  // Read the orientable points, in range order, and their sensors when given.
  typedef typename internal_np::Lookup_named_param_def<internal_np::viewpoint_map_t, NamedParameters,
                                                       internal_np::Param_not_found>::type Viewpoint_map;
  const Viewpoint_map viewpoint_map = get_parameter(np, internal_np::viewpoint_map);
  std::vector<std::array<double, 3> > coordinates, sensors;
  std::vector<Vector> input_normals;
  for (const auto& element : points)
  {
    const auto& p = get(point_map, element);
    const auto& n = get(normal_map, element);
    Vector unit;
    if (oriented::internal::orientable_normal(p, n, unit))
    {
      coordinates.push_back(oriented::internal::coordinates(p));
      input_normals.push_back(unit);
      oriented::internal::read_sensor(viewpoint_map, element, sensors);
    }
  }

  std::vector<Vector> oriented_normals;
  std::vector<int> votes;
  if (!coordinates.empty())
  {
    // Exact duplicates are oriented once, by their first copy.
    std::vector<std::size_t> representative;
    const std::size_t locations = oriented::internal::merge_duplicates(coordinates, representative);
    std::vector<std::array<double, 3> > unique_coordinates(locations), unique_sensors(sensors.empty() ? 0 : locations);
    std::vector<Vector> unique_normals(locations);
    for (std::size_t i = coordinates.size(); i-- > 0;)
    {
      unique_coordinates[representative[i]] = coordinates[i];
      unique_normals[representative[i]] = input_normals[i];
      if (!sensors.empty())
        unique_sensors[representative[i]] = sensors[i];
    }
    // Step 1: the normalized frame.
    const oriented::internal::Normalized_frame frame = oriented::internal::normalized_frame(unique_coordinates);
    std::vector<Point> normalized;
    normalized.reserve(locations);
    for (const std::array<double, 3>& c : unique_coordinates)
      normalized.push_back(frame.to_normalized(c[0], c[1], c[2]));
    visibility.viewpoints = oriented::internal::normalized_viewpoints(given_viewpoints, viewcube_size, frame);
    // Steps 2-7, on a subset of a large set (solved_subset.h).
    const std::vector<std::size_t> solved =
      oriented::internal::solved_subset(unique_coordinates, std::size_t(maximum_solved));
    const bool all_solved = solved.size() == locations;
    std::vector<Point> subset_points;
    std::vector<Vector> subset_normals;
    for (std::size_t i = 0; !all_solved && i < solved.size(); ++i)
    {
      subset_points.push_back(normalized[solved[i]]);
      subset_normals.push_back(unique_normals[solved[i]]);
    }
    for (std::size_t i = 0; !unique_sensors.empty() && i < solved.size(); ++i)
    {
      const std::array<double, 3>& c = unique_sensors[solved[i]];
      visibility.sensors.push_back(frame.to_normalized(c[0], c[1], c[2]));
    }
    // Progress: solving takes most of a large set's time, carrying the rest.
    const double solving_share = all_solved ? 1. : 0.9;
    const oriented::internal::Progress solving_progress{
      [&](double done) { return progress.report(solving_share * done); }};
    std::vector<Vector> solved_oriented;
    std::vector<int> solved_votes;
    if (!oriented::internal::orient_normalized<ConcurrencyTag>(
          all_solved ? normalized : subset_points, all_solved ? unique_normals : subset_normals, std::size_t(k),
          attraction_weight, oriented::Defaults::contraction_factor,
          has_contraction_weight ? &contraction_weight : nullptr, visibility, hpr_radius_exponent,
          confidence_weight_scales, solver_traits, solving_progress, observe, solved_oriented, solved_votes))
      return points.begin();
    std::vector<Vector> unique_oriented;
    std::vector<int> unique_votes;
    if (!oriented::internal::carry_orientation<ConcurrencyTag>(
          normalized, unique_normals, solved, solved_oriented, solved_votes, std::size_t(k),
          [&](double done) { return progress.report(solving_share + (1. - solving_share) * done); },
          unique_oriented, unique_votes))
      return points.begin();
    if (observe)
      observe("output", normalized, unique_oriented);
    std::vector<Vector> representative_oriented(coordinates.size());
    votes.resize(coordinates.size());
    for (std::size_t i = 0; i < coordinates.size(); ++i)
    {
      representative_oriented[i] = unique_oriented[representative[i]];
      votes[i] = unique_votes[representative[i]];
    }
    oriented_normals = oriented::internal::flip(input_normals, representative_oriented);
  }

  // Write the oriented normals and votes, then pack the unorientable points at the end.
  typedef typename internal_np::Lookup_named_param_def<internal_np::confidence_map_t, NamedParameters,
                                                       internal_np::Param_not_found>::type Confidence_map;
  const Confidence_map confidence_map = get_parameter(np, internal_np::confidence_map);
  std::size_t next = 0;
  for (auto& element : points)
  {
    const bool orientable = oriented::internal::is_orientable(get(point_map, element), get(normal_map, element));
    if (orientable)
    {
      const Vector& n = oriented_normals[next];
      put(normal_map, element, Vector_3(FT(n.x()), FT(n.y()), FT(n.z())));
    }
    oriented::internal::put_confidence(confidence_map, element, orientable ? votes[next] : 0);
    if (orientable)
      ++next;
  }
  progress.report(1.);
  return std::stable_partition(points.begin(), points.end(), [&](const auto& element) {
    return oriented::internal::is_orientable(get(point_map, element), get(normal_map, element));
  });
}

/**
   \ingroup PkgOrientByContractionVisibility

   Same as `orient_by_contraction_visibility(points, np)` with the point and
   normal maps given as arguments, as in CGAL's older interfaces:
   `np.point_map(point_map).normal_map(normal_map)`.

   \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`.
   \tparam PointRange a model of `Range` with bidirectional iterators.
   \tparam PointMap a model of `ReadablePropertyMap` with value type `geom_traits::Point_3`.
   \tparam NormalMap a model of `ReadWritePropertyMap` with value type `geom_traits::Vector_3`.
   \tparam NamedParameters a sequence of named parameters.

   \param points the input points, reordered as by the overload above.
   \param point_map the positions of the points.
   \param normal_map the unoriented normals, written with the oriented ones.
   \param np the other named parameters of the overload above.

   \return as the overload above.
*/
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag,
          typename PointRange, typename PointMap, typename NormalMap,
          typename NamedParameters = parameters::Default_named_parameters>
typename PointRange::iterator
orient_by_contraction_visibility(PointRange& points, PointMap point_map, NormalMap normal_map,
                                 const NamedParameters& np = parameters::default_values())
{
  return orient_by_contraction_visibility<ConcurrencyTag>(points, np.point_map(point_map).normal_map(normal_map));
}

} // namespace CGAL

#endif // CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_H
