// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The named parameters that orient_points passes to
// CGAL::orient_by_contraction_visibility(), from its options.

#ifndef ORIENT_POINTS_ORIENTER_PARAMETERS_H
#define ORIENT_POINTS_ORIENTER_PARAMETERS_H

#include "options.h"    // Options
#include "read_input.h" // Entry, Point_map, Normal_map

#include <CGAL/Named_function_parameters.h>
#include <boost/property_map/property_map.hpp>

#include <tuple>
#include <vector>

namespace orient_points {

/// Writable property map Entry -> int storing the vote by the entry's INPUT
/// index (its key is taken by const reference, as the orienter passes it).
struct Vote_map
{
  typedef Entry key_type;
  typedef int value_type;
  typedef int reference;
  typedef boost::writable_property_map_tag category;
  std::vector<int>* votes;
  friend void put(const Vote_map& map, const Entry& e, int vote) { (*map.votes)[std::get<2>(e)] = vote; }
};

/// Readable property map Entry -> the scanner position of the entry's INPUT
/// index (--sensor-properties).
struct Sensor_map
{
  typedef Entry key_type;
  typedef Point value_type;
  typedef const Point& reference;
  typedef boost::readable_property_map_tag category;
  const std::vector<Point>* sensors;
  friend const Point& get(const Sensor_map& map, const Entry& e) { return (*map.sensors)[std::get<2>(e)]; }
};

/// Calls f(np) with the orienter's parameters from `o`, the votes put in
/// `votes` by INPUT index. contraction_weight is passed only when it was
/// given (its default, 1/(5E), depends on the input and has no value to
/// pass), the scanner positions only when a file gave them (the default is
/// the viewcube), the scanner of each point (`sensors`, by INPUT index) only
/// when INPUT's properties gave them.
template <typename Callback, typename F>
void with_orienter_parameters(const Options& o, const std::vector<Point>& scanners,
                              const std::vector<Point>& sensors, std::vector<int>& votes, const Callback& callback,
                              F&& f)
{
  const auto np = CGAL::parameters::number_of_neighbors(o.neighbors)
                    .point_map(Point_map())
                    .normal_map(Normal_map())
                    .confidence_map(Vote_map{&votes})
                    .number_of_viewcube_viewpoints(o.viewpoint_count)
                    .normal_offset(o.normal_offset)
                    .attraction_weight(o.attraction_weight)
                    .hpr_radius_exponent(o.hpr_exponent)
                    .confidence_weight_scales(o.confidence_scales)
                    .maximum_number_of_solved_points(o.solved_points)
                    .assume_closed_surfaces(o.closed_surfaces)
                    .callback(callback);
  const auto with_sensors = [&](const auto& chain) {
    if (sensors.empty())
      f(chain);
    else
      f(chain.viewpoint_map(Sensor_map{&sensors}));
  };
  const auto with_scanners = [&](const auto& chain) {
    if (scanners.empty())
      with_sensors(chain);
    else
      with_sensors(chain.viewpoints(scanners));
  };
  if (o.contraction_weight)
    with_scanners(np.contraction_weight(*o.contraction_weight));
  else
    with_scanners(np);
}

} // namespace orient_points

#endif // ORIENT_POINTS_ORIENTER_PARAMETERS_H
