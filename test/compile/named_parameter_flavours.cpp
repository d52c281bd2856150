// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's parameter chain built from a CGAL list that uses every macro
// flavour of later CGAL versions: each entry is a member, the chain keeps
// CGAL's and this package's parameters, and it still continues CGAL chains.

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace internal_np {
enum flavour_compatibility_t { flavour_compatibility };
enum flavour_cref_t { flavour_cref };
enum flavour_ref_t { flavour_ref };
} // namespace internal_np
} // namespace CGAL

#define CGAL_ORIENTATION_PARAMETERS_INTERFACE "parameters_interface_with_flavours.h"
#include <CGAL/Orient_by_contraction_visibility/named_parameters.h>

#include <cstdio>

int main()
{
  using CGAL::parameters::get_parameter;
  namespace np = CGAL::internal_np;
  const auto chain = CGAL::parameters::orientation_parameters(CGAL::parameters::point_map(7))
                       .flavour_compatibility(1)
                       .number_of_neighbors(12)
                       .flavour_cref(2)
                       .flavour_ref(3);
  const bool read = get_parameter(chain, np::flavour_compatibility) == 1 &&
                    get_parameter(chain, np::flavour_cref) == 2 && get_parameter(chain, np::flavour_ref) == 3 &&
                    get_parameter(chain, np::number_of_neighbors) == 12 && get_parameter(chain, np::point_map) == 7;
  if (!read)
    std::fprintf(stderr, "a parameter of the chain was not read back\n");
  return read ? 0 : 1;
}
