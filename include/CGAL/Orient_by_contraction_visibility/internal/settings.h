// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The parameters of the method: their defaults, and the settings read once
// from the named parameters and checked before anything is touched. The
// figures behind each default are in doc/tuning.md.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SETTINGS_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SETTINGS_H

#include <CGAL/Orient_by_contraction_visibility/named_parameters.h>
#include <CGAL/Orient_by_contraction_visibility/internal/normalization.h>
#include <CGAL/Orient_by_contraction_visibility/internal/orientable_input.h>

#include <array>
#include <cmath>
#include <functional>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {

/// Default parameters of the method: the paper's unless a comment names the
/// section of doc/tuning.md that chose them.
struct Defaults
{
  static constexpr std::size_t number_of_neighbors = 10; // Section 3.1; eq. 3 keeps k/2
  static constexpr double attraction_weight = 2.;        // W_H, Section 3.1
  static constexpr double contraction_factor = 1. / 5.;  // W_L = 1 / (5 E), Section 3.1
  /// 0: the views compare p_i and its contracted s_i, as in the paper; above
  /// 0, delta / E of the two ends x_i +- delta n_i that they compare instead;
  /// "The two ends of each point's normal".
  static constexpr double normal_offset = 0.;
  static constexpr double hpr_radius_exponent = 1.; // gamma, "gamma of hidden point removal"
  /// gamma of the scanners' facing votes; "Scanner positions".
  static constexpr double facing_radius_exponent = 2.;
  /// {1} is the paper's formulation; "Weight of the votes in eq. 4".
  static std::vector<double> confidence_weight_scales() { return {1., 0.01}; }
  /// "Solved subset (`maximum_number_of_solved_points`)".
  static constexpr std::size_t maximum_number_of_solved_points = 100000;
  /// 0: never; "Pieces the viewpoints do not decide".
  static constexpr double viewpoint_agreement_threshold = 0.;
  /// 1: every view sees every point, as in the paper; "Samples of the views".
  static constexpr double view_sample_share = 1.;
  static constexpr std::size_t number_of_viewcube_viewpoints = 14; // Section 3.2
  /// false: the viewcube looks for open sheets too, which a closed shape
  /// thinner than the noise resembles; "What a cell's heights can tell".
  static constexpr bool assume_closed_surfaces = false;
};

namespace internal {

/// The largest `hpr_radius_exponent` and `normal_offset`: beyond, the
/// squared distances of the views (the flipping sphere's radius, the ends of
/// the normals) could leave the range of double, and every view would see
/// nothing.
constexpr double maximum_hpr_radius_exponent = 100.;
constexpr double maximum_normal_offset = 1e50;

/// Receives the intermediate results of the method (for figures and
/// debugging): a stage name ("input", "contracted", "voted", "first
/// smoothing", "solved", "output"), points in the normalized frame (for
/// "contracted", the inner images that the views compare with the outer
/// ones: the contracted points, or x_i - delta n_i) and the normals at that
/// stage. The stages up to "solved" see the solved points only; "output"
/// sees every distinct point. "first smoothing" is reported for the first
/// confidence weight scale only.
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

/// Every parameter of the method but the solver (whose type is the caller's).
struct Settings
{
  std::size_t number_of_neighbors = Defaults::number_of_neighbors;
  double attraction_weight = Defaults::attraction_weight;
  std::optional<double> contraction_weight;       // W_L; by default contraction_factor / E
  double normal_offset = Defaults::normal_offset; // 0: the contraction
  double hpr_radius_exponent = Defaults::hpr_radius_exponent;
  std::vector<std::array<double, 3> > viewpoints; // in the input's coordinates; empty: the viewcube
  std::size_t number_of_viewcube_viewpoints = Defaults::number_of_viewcube_viewpoints;
  double viewpoint_agreement_threshold = Defaults::viewpoint_agreement_threshold;
  double view_sample_share = Defaults::view_sample_share;
  std::vector<double> confidence_weight_scales = Defaults::confidence_weight_scales();
  std::size_t maximum_number_of_solved_points = Defaults::maximum_number_of_solved_points;
  bool assume_closed_surfaces = Defaults::assume_closed_surfaces;
  Progress progress;
  Stage_observer observe;
};

/// What is wrong with `settings`, naming the parameter; empty when nothing is.
inline std::string settings_error(const Settings& s)
{
  const auto positive = [](double w) { return std::isfinite(w) && w > 0.; };
  if (s.number_of_neighbors < 1)
    return "number_of_neighbors must be at least 1";
  if (!positive(s.attraction_weight))
    return "attraction_weight must be positive and finite";
  if (s.contraction_weight && !positive(*s.contraction_weight))
    return "contraction_weight must be positive and finite";
  if (!(s.normal_offset >= 0. && s.normal_offset <= maximum_normal_offset))
    return "normal_offset must be zero or positive, at most 1e50";
  // R > max |q| (Katz et al.): else far points flip through the viewpoint.
  if (!(s.hpr_radius_exponent > 0. && s.hpr_radius_exponent <= maximum_hpr_radius_exponent))
    return "hpr_radius_exponent must be positive, at most 100";
  for (const std::array<double, 3>& v : s.viewpoints)
    if (!is_finite(v))
      return "a viewpoint has a non-finite coordinate";
  const std::size_t viewcube = s.number_of_viewcube_viewpoints;
  if (viewcube != 6 && viewcube != 14 && viewcube != 26)
    return "number_of_viewcube_viewpoints must be 6, 14 or 26";
  if (!(s.viewpoint_agreement_threshold >= 0. && s.viewpoint_agreement_threshold <= 1.))
    return "viewpoint_agreement_threshold must be in [0, 1]";
  if (!(s.view_sample_share > 0. && s.view_sample_share <= 1.))
    return "view_sample_share must be in (0, 1]";
  if (s.confidence_weight_scales.empty())
    return "confidence_weight_scales is empty";
  for (double scale : s.confidence_weight_scales)
    if (!positive(scale))
      return "confidence_weight_scales must be positive and finite";
  if (s.maximum_number_of_solved_points < 1)
    return "maximum_number_of_solved_points must be at least 1";
  return std::string();
}

template <typename T, typename = void>
struct is_range : std::false_type
{};
template <typename T>
struct is_range<
  T, std::void_t<decltype(std::begin(std::declval<const T&>())), decltype(std::end(std::declval<const T&>()))> >
  : std::true_type
{};

/// A count parameter (its type checked by the caller); a negative value is an error, not a huge count.
template <typename Count>
std::size_t read_count(Count count, const char* name)
{
  if (count < Count(1))
    throw std::invalid_argument(std::string("orient_by_contraction_visibility: ") + name + " must be at least 1");
  return std::size_t(count);
}

template <typename ViewpointRange>
std::vector<std::array<double, 3> > read_viewpoints(const ViewpointRange& range)
{
  static_assert(is_range<ViewpointRange>::value, "viewpoints is a range of points");
  std::vector<std::array<double, 3> > viewpoints;
  if constexpr (is_range<ViewpointRange>::value)
    for (const auto& v : range)
      viewpoints.push_back(coordinates(v));
  if (viewpoints.empty())
    throw std::invalid_argument("orient_by_contraction_visibility: the viewpoint range is empty");
  return viewpoints;
}
inline std::vector<std::array<double, 3> > read_viewpoints(internal_np::Param_not_found) { return {}; }

template <typename ScaleRange>
std::vector<double> read_scales(const ScaleRange& range)
{
  static_assert(is_range<ScaleRange>::value, "confidence_weight_scales is a range of numbers");
  std::vector<double> scales;
  if constexpr (is_range<ScaleRange>::value)
    for (const auto& s : range)
      scales.push_back(double(s));
  return scales;
}

/// The settings of the named parameters `np`; throws std::invalid_argument,
/// naming the parameter, for an impossible value.
template <typename NamedParameters>
Settings read_settings(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  Settings s;
  const auto k =
    choose_parameter(get_parameter(np, internal_np::number_of_neighbors), Defaults::number_of_neighbors);
  static_assert(std::is_integral<decltype(k)>::value, "number_of_neighbors is an integer");
  s.number_of_neighbors = read_count(k, "number_of_neighbors");
  s.attraction_weight = choose_parameter(get_parameter(np, internal_np::attraction_weight), s.attraction_weight);
  if (!is_default_parameter<NamedParameters, internal_np::contraction_weight_t>::value)
    s.contraction_weight = choose_parameter(get_parameter(np, internal_np::contraction_weight), 1.);
  s.normal_offset = choose_parameter(get_parameter(np, internal_np::normal_offset), s.normal_offset);
  s.hpr_radius_exponent =
    choose_parameter(get_parameter(np, internal_np::hpr_radius_exponent), s.hpr_radius_exponent);
  s.viewpoints = read_viewpoints(get_parameter(np, internal_np::viewpoints));
  const auto viewcube = choose_parameter(get_parameter(np, internal_np::number_of_viewcube_viewpoints),
                                         Defaults::number_of_viewcube_viewpoints);
  static_assert(std::is_integral<decltype(viewcube)>::value, "number_of_viewcube_viewpoints is an integer");
  s.number_of_viewcube_viewpoints = std::size_t(viewcube); // a negative count fails the check below
  s.viewpoint_agreement_threshold =
    choose_parameter(get_parameter(np, internal_np::viewpoint_agreement_threshold), s.viewpoint_agreement_threshold);
  s.view_sample_share = choose_parameter(get_parameter(np, internal_np::view_sample_share), s.view_sample_share);
  s.confidence_weight_scales = read_scales(choose_parameter(get_parameter(np, internal_np::confidence_weight_scales),
                                                            Defaults::confidence_weight_scales()));
  const auto solved = choose_parameter(get_parameter(np, internal_np::maximum_number_of_solved_points),
                                       Defaults::maximum_number_of_solved_points);
  static_assert(std::is_integral<decltype(solved)>::value, "maximum_number_of_solved_points is an integer");
  s.maximum_number_of_solved_points = read_count(solved, "maximum_number_of_solved_points");
  s.assume_closed_surfaces =
    bool(choose_parameter(get_parameter(np, internal_np::assume_closed_surfaces), s.assume_closed_surfaces));
  s.progress.callback = choose_parameter(get_parameter(np, internal_np::callback), std::function<bool(double)>());
  s.observe = choose_parameter(get_parameter(np, internal_np::stage_observer), Stage_observer());
  const std::string error = settings_error(s);
  if (!error.empty())
    throw std::invalid_argument("orient_by_contraction_visibility: " + error);
  return s;
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif // CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SETTINGS_H
