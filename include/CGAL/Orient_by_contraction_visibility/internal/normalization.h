// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 1 of the method: the normalized frame (paper, Section 3.2).
// The bounding box is centred at the origin and its main diagonal scaled to
// 1.6, so that the default viewpoints on the cube [-1,1]^3 surround the shape
// and every length the method uses is independent of the input's units and of
// how far the input lies from the origin.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_NORMALIZATION_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_NORMALIZATION_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;

/// The diagonal of the bounding box in the normalized frame (paper, Section 3.2).
constexpr double normalized_diagonal = 1.6;

/// Maps finite input coordinates to the normalized frame. Points given as
/// three doubles so that any kernel's number type can be converted first.
struct Normalized_frame
{
  double center[3] = {0., 0., 0.};
  double scale = 1.; // normalized length = scale * input length

  Point to_normalized(double x, double y, double z) const
  {
    return Point((x - center[0]) * scale, (y - center[1]) * scale, (z - center[2]) * scale);
  }
};

/// Frame of `coordinates` (x, y, z of each point, all finite). The diagonal is
/// computed relative to the largest extent, so that neither 1e300 nor 1e-300
/// coordinates overflow or underflow. A set of identical points keeps scale 1.
inline Normalized_frame normalized_frame(const std::vector<std::array<double, 3> >& coordinates)
{
  Normalized_frame frame;
  if (coordinates.empty())
    return frame;
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
    lo[a] = hi[a] = coordinates.front()[a];
  for (const std::array<double, 3>& c : coordinates)
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = (std::min)(lo[a], c[a]);
      hi[a] = (std::max)(hi[a], c[a]);
    }
  double largest_extent = 0.;
  for (int a = 0; a < 3; ++a)
  {
    // Halves first: (lo + hi) / 2 overflows near the largest doubles.
    frame.center[a] = lo[a] / 2. + hi[a] / 2.;
    largest_extent = (std::max)(largest_extent, hi[a] / 2. - lo[a] / 2.);
  }
  if (!(largest_extent > 0.) || !std::isfinite(1. / largest_extent))
    return frame;
  double relative_squared = 0.;
  for (int a = 0; a < 3; ++a)
  {
    const double r = (hi[a] / 2. - lo[a] / 2.) / largest_extent;
    relative_squared += r * r;
  }
  // Half-extents were used above: the diagonal is twice their norm.
  frame.scale = normalized_diagonal / (2. * std::sqrt(relative_squared)) / largest_extent;
  return frame;
}

/// splitmix64's finalizer: every bit of `value` spread over the result.
inline std::uint64_t mix_bits(std::uint64_t value)
{
  value = (value ^ (value >> 30)) * 0xbf58476d1ce4e5b9ull;
  value = (value ^ (value >> 27)) * 0x94d049bb133111ebull;
  return value ^ (value >> 31);
}

/// A hash of the bits of (x, y, z), with -0 and +0 alike: subsets drawn by
/// it do not depend on the order of the range (solved_subset.h, visibility_voting.h).
inline std::uint64_t coordinate_hash(const std::array<double, 3>& c)
{
  std::uint64_t hash = 0x9e3779b97f4a7c15ull;
  for (const double value : c)
  {
    const double canonical = value + 0.; // -0 + 0 is +0
    std::uint64_t bits;
    std::memcpy(&bits, &canonical, sizeof bits);
    hash = mix_bits(hash ^ bits);
  }
  return hash;
}

/// The share of the 64-bit hash range below which a hash is kept, for a
/// share in (0, 1] of the points.
inline std::uint64_t hash_threshold(double share)
{
  return share >= 1. ? std::numeric_limits<std::uint64_t>::max()
                     : std::uint64_t(share * 18446744073709551616.); // share * 2^64
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
