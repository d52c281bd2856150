// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Before step 1: which input points can be oriented. A point needs finite
// coordinates and a finite, non-zero normal; its normal is used at unit length.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_ORIENTABLE_INPUT_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_ORIENTABLE_INPUT_H

#include <CGAL/Orient_by_contraction_visibility/internal/normalization.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// Unit vector of (x, y, z), or false for a zero or non-finite vector.
/// Scaled by the largest coordinate first so that tiny vectors do not vanish.
inline bool unit_vector(double x, double y, double z, Vector& unit)
{
  const double largest = (std::max)({std::abs(x), std::abs(y), std::abs(z)});
  if (!(largest > 0.) || !std::isfinite(largest))
    return false;
  const Vector scaled(x / largest, y / largest, z / largest);
  unit = scaled / std::sqrt(scaled.squared_length());
  return true;
}

template <typename PointLike>
std::array<double, 3> coordinates(const PointLike& p)
{
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

inline bool is_finite(const std::array<double, 3>& c)
{
  return std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]);
}

/// A point can be oriented when its coordinates are finite and its normal is
/// finite and non-zero; `unit` receives the normal scaled to unit length.
template <typename PointLike, typename VectorLike>
bool orientable_normal(const PointLike& p, const VectorLike& n, Vector& unit)
{
  return is_finite(coordinates(p)) &&
         unit_vector(CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z()), unit);
}

template <typename PointLike, typename VectorLike>
bool is_orientable(const PointLike& p, const VectorLike& n)
{
  Vector unit;
  return orientable_normal(p, n, unit);
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
