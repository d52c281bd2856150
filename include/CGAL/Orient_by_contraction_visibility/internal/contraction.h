// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 3 of the method: one Laplacian contraction (paper, Section 3.1, eq. 1-2).
// X' minimises ||W_L L X'||^2 + sum W_H^2 ||x'_i - x_i||^2, that is
//     (L^T L + (W_H / W_L)^2 I) X' = (W_H / W_L)^2 X,
// one solve for the three coordinates.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_CONTRACTION_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_CONTRACTION_H

#include <CGAL/Orient_by_contraction_visibility/internal/screened_laplacian_solver.h>

#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// The contracted points S; false if the solve failed.
template <typename Solver>
bool contract_points(Solver& solver, const std::vector<Point>& points, double contraction_weight,
                     double attraction_weight, std::vector<Point>& contracted)
{
  const double ratio = attraction_weight / contraction_weight;
  const std::vector<double> diagonal(points.size(), ratio * ratio);
  Eigen::MatrixX3d shrunk;
  if (!solver.solve(diagonal, to_rows(points), shrunk))
    return false;
  contracted = from_rows<Point>(shrunk);
  return true;
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
