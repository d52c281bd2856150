// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Points whose normal orient_points cannot orient: the test of a usable
// normal, and the note that counts the points left unoriented by cause.

#ifndef ORIENT_POINTS_UNORIENTED_H
#define ORIENT_POINTS_UNORIENTED_H

#include "read_input.h" // Vector

#include <cmath>
#include <string>

namespace orient_points {

/// A finite, non-zero normal. Not the library's internal::orientable_normal(),
/// which differs: it accepts a normal whose y or z is NaN (std::max passes
/// over a NaN after the first coordinate) and one so small that its squared
/// length is 0, both of which are refused here.
inline bool usable_normal(const Vector& n)
{
  return std::isfinite(n.x()) && std::isfinite(n.y()) && std::isfinite(n.z()) && n.squared_length() > 0.;
}

inline Vector unit(const Vector& n) { return n / std::sqrt(n.squared_length()); }

/// The note on `unoriented` points left unoriented, with each cause that
/// applies and what OUTPUT does with them.
inline std::string unoriented_note(std::size_t unoriented, std::size_t non_finite, std::size_t without_normal,
                                   bool drop_unoriented)
{
  std::string causes;
  const auto cause = [&causes](std::size_t count, const std::string& why) {
    if(count > 0)
      causes += (causes.empty() ? "" : ", ") + std::to_string(count) + " " + why;
  };
  cause(non_finite, "with non-finite coordinates");
  cause(without_normal, "with a zero or non-finite normal");
  cause(unoriented > non_finite + without_normal ? unoriented - non_finite - without_normal : 0,
        "that the method left unoriented");
  return std::to_string(unoriented) + " point" + (unoriented > 1 ? "s" : "") + " could not be oriented (" + causes +
         "): " +
         (drop_unoriented ? "left out of OUTPUT (--drop-unoriented)"
                          : "written in place with the normal 0 0 0 (--drop-unoriented leaves them out)");
}

} // namespace orient_points

#endif // ORIENT_POINTS_UNORIENTED_H
