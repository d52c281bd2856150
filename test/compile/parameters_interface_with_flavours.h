// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// CGAL's list of named parameters as later CGAL versions write it: besides
// CGAL_add_named_parameter, entries declared with the flavours for
// compatibility names and for parameters held by reference.

#include <CGAL/STL_Extension/internal/parameters_interface.h>
CGAL_add_named_parameter_with_compatibility(flavour_compatibility_t, flavour_compatibility, flavour_compatibility)
  CGAL_add_named_parameter_with_compatibility_cref_only(flavour_cref_t, flavour_cref, flavour_cref)
    CGAL_add_named_parameter_with_compatibility_ref_only(flavour_ref_t, flavour_ref, flavour_ref)
