// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of CGAL::orient_by_contraction_visibility() that CGAL 5.5
// does not have.
//
// CGAL's Named_function_parameters gets its member functions from the fixed
// list in <CGAL/STL_Extension/internal/parameters_interface.h>, so a package
// outside CGAL cannot add members to it. This header derives a parameter pack
// that has every CGAL member (generated from that same list, so nothing is
// copied by hand) plus this package's own. A chain that starts with one of
// this package's parameters, with `CGAL::parameters::orientation_parameters()`,
// or with `orientation_parameters(chain)` continuing any CGAL chain (a
// Point_set_3's `parameters()` included), accepts CGAL's and this package's
// parameters in any order:
//
//   CGAL::parameters::number_of_neighbors(10).point_map(pm).normal_map(nm)
//                                            .viewpoints(scanner_positions)
//   CGAL::parameters::orientation_parameters(point_set.parameters()).viewpoints(scanner_positions)
//
// CGAL's own functions read the pack unchanged: it is a
// Named_function_parameters.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_NAMED_PARAMETERS_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_NAMED_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace internal_np {

// Tags of the parameters this package adds.
enum number_of_neighbors_t { number_of_neighbors };
enum attraction_weight_t { attraction_weight };
enum contraction_weight_t { contraction_weight };
enum normal_offset_t { normal_offset };
enum viewpoints_t { viewpoints };
enum hpr_radius_exponent_t { hpr_radius_exponent };
enum confidence_map_t { confidence_map };
enum confidence_weight_scales_t { confidence_weight_scales };
enum stage_observer_t { stage_observer };
enum maximum_number_of_solved_points_t { maximum_number_of_solved_points };
enum viewpoint_agreement_threshold_t { viewpoint_agreement_threshold };
enum view_sample_share_t { view_sample_share };
enum viewpoint_map_t { viewpoint_map };
enum number_of_viewcube_viewpoints_t { number_of_viewcube_viewpoints };
enum assume_closed_surfaces_t { assume_closed_surfaces };

} // namespace internal_np

/// Named parameter pack with CGAL's parameters and this package's. See the
/// comment at the top of this file.
template <typename T, typename Tag, typename Base = internal_np::No_property>
struct Orientation_named_parameters : Named_function_parameters<T, Tag, Base>
{
  typedef Named_function_parameters<T, Tag, Base> cgal_parameters;
  typedef Orientation_named_parameters<T, Tag, Base> self;

  Orientation_named_parameters() = default;
  Orientation_named_parameters(const T& v) : cgal_parameters(v) {}
  Orientation_named_parameters(const T& v, const Base& b) : cgal_parameters(v, b) {}

#define CGAL_add_named_parameter(X, Y, Z)                                   \
  template <typename K>                                                     \
  Orientation_named_parameters<K, internal_np::X, self> Z(const K& k) const \
  {                                                                         \
    return Orientation_named_parameters<K, internal_np::X, self>(k, *this); \
  }
// Later CGAL versions declare some parameters of the list with these flavours
// (compatibility with older names, parameters held by reference); each one is a
// member here like any other. The names are only defined for the list's sake.
#ifndef CGAL_add_named_parameter_with_compatibility
#define CGAL_add_named_parameter_with_compatibility(X, Y, Z) CGAL_add_named_parameter(X, Y, Z)
#define CGAL_add_named_parameter_with_compatibility_undef
#endif
#ifndef CGAL_add_named_parameter_with_compatibility_cref_only
#define CGAL_add_named_parameter_with_compatibility_cref_only(X, Y, Z) CGAL_add_named_parameter(X, Y, Z)
#define CGAL_add_named_parameter_with_compatibility_cref_only_undef
#endif
#ifndef CGAL_add_named_parameter_with_compatibility_ref_only
#define CGAL_add_named_parameter_with_compatibility_ref_only(X, Y, Z) CGAL_add_named_parameter(X, Y, Z)
#define CGAL_add_named_parameter_with_compatibility_ref_only_undef
#endif
// The list of CGAL's parameters; a test replaces it by one that uses every flavour.
#ifndef CGAL_ORIENTATION_PARAMETERS_INTERFACE
#define CGAL_ORIENTATION_PARAMETERS_INTERFACE <CGAL/STL_Extension/internal/parameters_interface.h>
#endif
#include CGAL_ORIENTATION_PARAMETERS_INTERFACE
#ifdef CGAL_add_named_parameter_with_compatibility_undef
#undef CGAL_add_named_parameter_with_compatibility
#undef CGAL_add_named_parameter_with_compatibility_undef
#endif
#ifdef CGAL_add_named_parameter_with_compatibility_cref_only_undef
#undef CGAL_add_named_parameter_with_compatibility_cref_only
#undef CGAL_add_named_parameter_with_compatibility_cref_only_undef
#endif
#ifdef CGAL_add_named_parameter_with_compatibility_ref_only_undef
#undef CGAL_add_named_parameter_with_compatibility_ref_only
#undef CGAL_add_named_parameter_with_compatibility_ref_only_undef
#endif
  CGAL_add_named_parameter(number_of_neighbors_t, number_of_neighbors, number_of_neighbors)
  CGAL_add_named_parameter(attraction_weight_t, attraction_weight, attraction_weight)
  CGAL_add_named_parameter(contraction_weight_t, contraction_weight, contraction_weight)
  CGAL_add_named_parameter(normal_offset_t, normal_offset, normal_offset)
  CGAL_add_named_parameter(viewpoints_t, viewpoints, viewpoints)
  CGAL_add_named_parameter(hpr_radius_exponent_t, hpr_radius_exponent, hpr_radius_exponent)
  CGAL_add_named_parameter(confidence_map_t, confidence_map, confidence_map)
  CGAL_add_named_parameter(confidence_weight_scales_t, confidence_weight_scales, confidence_weight_scales)
  CGAL_add_named_parameter(stage_observer_t, stage_observer, stage_observer)
  CGAL_add_named_parameter(maximum_number_of_solved_points_t, maximum_number_of_solved_points,
                           maximum_number_of_solved_points)
  CGAL_add_named_parameter(viewpoint_agreement_threshold_t, viewpoint_agreement_threshold,
                           viewpoint_agreement_threshold)
  CGAL_add_named_parameter(view_sample_share_t, view_sample_share, view_sample_share)
  CGAL_add_named_parameter(viewpoint_map_t, viewpoint_map, viewpoint_map)
  CGAL_add_named_parameter(number_of_viewcube_viewpoints_t, number_of_viewcube_viewpoints,
                           number_of_viewcube_viewpoints)
  CGAL_add_named_parameter(assume_closed_surfaces_t, assume_closed_surfaces, assume_closed_surfaces)
#undef CGAL_add_named_parameter
};

namespace parameters {

/// \ingroup PkgOrientByContractionVisibility
/// Starts a parameter chain that accepts this package's parameters after
/// CGAL's: `orientation_parameters().point_map(pm).viewpoints(v)`.
/// \return an empty chain of named parameters, which holds CGAL's named
/// parameters and this package's as member functions.
inline Orientation_named_parameters<bool, internal_np::all_default_t> orientation_parameters()
{
  return Orientation_named_parameters<bool, internal_np::all_default_t>();
}

/// \ingroup PkgOrientByContractionVisibility
/// Continues a chain of CGAL's named parameters with this package's:
/// `orientation_parameters(point_set.parameters()).viewpoints(v)`.
/// \param chain a chain of CGAL's named parameters, such as a
/// `Point_set_3`'s `parameters()`.
/// \return the same parameters, as a chain that also holds this package's
/// named parameters as member functions.
template <typename T, typename Tag, typename Base>
Orientation_named_parameters<T, Tag, Base>
orientation_parameters(const Named_function_parameters<T, Tag, Base>& chain)
{
  return Orientation_named_parameters<T, Tag, Base>(chain.v, static_cast<const Base&>(chain));
}

template <typename T, typename Tag>
Orientation_named_parameters<T, Tag>
orientation_parameters(const Named_function_parameters<T, Tag, internal_np::No_property>& chain)
{
  return Orientation_named_parameters<T, Tag>(chain.v);
}

#define CGAL_add_orientation_parameter(X, Z)                    \
  template <typename K>                                         \
  Orientation_named_parameters<K, internal_np::X> Z(const K& k) \
  {                                                             \
    return Orientation_named_parameters<K, internal_np::X>(k);  \
  }
CGAL_add_orientation_parameter(number_of_neighbors_t, number_of_neighbors)
CGAL_add_orientation_parameter(attraction_weight_t, attraction_weight)
CGAL_add_orientation_parameter(contraction_weight_t, contraction_weight)
CGAL_add_orientation_parameter(normal_offset_t, normal_offset)
CGAL_add_orientation_parameter(viewpoints_t, viewpoints)
CGAL_add_orientation_parameter(hpr_radius_exponent_t, hpr_radius_exponent)
CGAL_add_orientation_parameter(confidence_map_t, confidence_map)
CGAL_add_orientation_parameter(confidence_weight_scales_t, confidence_weight_scales)
CGAL_add_orientation_parameter(stage_observer_t, stage_observer)
CGAL_add_orientation_parameter(maximum_number_of_solved_points_t, maximum_number_of_solved_points)
CGAL_add_orientation_parameter(viewpoint_agreement_threshold_t, viewpoint_agreement_threshold)
CGAL_add_orientation_parameter(view_sample_share_t, view_sample_share)
CGAL_add_orientation_parameter(viewpoint_map_t, viewpoint_map)
CGAL_add_orientation_parameter(number_of_viewcube_viewpoints_t, number_of_viewcube_viewpoints)
CGAL_add_orientation_parameter(assume_closed_surfaces_t, assume_closed_surfaces)
#undef CGAL_add_orientation_parameter

} // namespace parameters
} // namespace CGAL

#endif // CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_NAMED_PARAMETERS_H
