// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Points whose normal orient_points cannot orient: the test of a usable
// normal, and the note that counts the points left unoriented by cause.

#ifndef ORIENT_POINTS_UNORIENTED_H
#define ORIENT_POINTS_UNORIENTED_H

#include "read_input.h" // Vector

#include <CGAL/Orient_by_contraction_visibility/internal/orientable_input.h>

#include <string>

namespace orient_points {

/// A normal the orienter can orient: finite and non-zero (the library's own test).
inline bool usable_normal(const Vector& n)
{
  Vector unit;
  return CGAL::Orient_by_contraction_visibility::internal::unit_vector(n.x(), n.y(), n.z(), unit);
}

/// `n` at unit length when it is usable (scaled first: tiny and huge normals keep their direction).
inline void make_unit(Vector& n)
{
  Vector unit;
  if (CGAL::Orient_by_contraction_visibility::internal::unit_vector(n.x(), n.y(), n.z(), unit))
    n = unit;
}

/// The note on `unoriented` points left unoriented, with each cause that
/// applies and what OUTPUT does with them.
inline std::string unoriented_note(std::size_t unoriented, std::size_t non_finite, std::size_t without_normal,
                                   bool drop_unoriented)
{
  std::string causes;
  const auto cause = [&causes](std::size_t count, const std::string& why) {
    if (count > 0)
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
