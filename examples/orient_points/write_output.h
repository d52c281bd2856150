// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Writing OUTPUT for orient_points: INPUT as read, with the oriented normals
// (and the votes) in place, to a PLY file with every property or to an .xyz
// or .pwn file with points and normals only.

#ifndef ORIENT_POINTS_WRITE_OUTPUT_H
#define ORIENT_POINTS_WRITE_OUTPUT_H

#include "options.h"    // Error
#include "read_input.h" // Entry, Point_set

#include <CGAL/Point_set_3/IO.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace orient_points {

/// Puts the normals (and with `confidence` the votes) of `points`, INPUT's
/// points in its order, in place in `file_points`, INPUT as read; with
/// `drop_unoriented`, leaves out the points of normal 0 0 0.
inline void put_normals(const std::vector<Entry>& points, bool confidence, bool drop_unoriented,
                        Point_set& file_points)
{
  if (!file_points.has_normal_map())
    file_points.add_normal_map();
  Point_set::Property_map<int> votes;
  if (confidence)
    votes = file_points.add_property_map<int>("confidence", 0).first;
  auto it = file_points.begin();
  for (const Entry& e : points)
  {
    file_points.normal(*it) = std::get<1>(e);
    if (confidence)
      votes[*it] = std::get<3>(e);
    ++it;
  }
  if (drop_unoriented)
    file_points.remove(std::stable_partition(
                         file_points.begin(), file_points.end(),
                         [&file_points](Point_set::Index i) { return file_points.normal(i) != CGAL::NULL_VECTOR; }),
                       file_points.end());
}

/// Writes `points` with every property to a PLY file; to .xyz and .pwn
/// files, points and normals only.
inline void write_points(const std::string& path, const std::string& extension, const Point_set& points, bool ascii)
{
  std::ofstream os(path, std::ios::binary);
  bool ok = bool(os);
  if (ok)
  {
    if (extension == "ply")
    {
      if (ascii)
        CGAL::IO::set_ascii_mode(os);
      else
        CGAL::IO::set_binary_mode(os);
      ok = CGAL::IO::write_PLY(os, points, CGAL::parameters::stream_precision(17));
    }
    else
      ok = CGAL::IO::write_XYZ(os, points, CGAL::parameters::stream_precision(17));
    os.close();
    ok = ok && bool(os);
  }
  if (!ok)
    throw Error("cannot write OUTPUT: " + std::string(std::strerror(errno)));
}

/// ", and INPUT's properties red, green, blue" for a PLY OUTPUT; empty when there are none.
inline std::string kept_properties(const Point_set& points, bool confidence, const std::string& extension)
{
  std::string names;
  for (const std::string& name : points.base().properties())
    if (name != "index" && name != "point" && name != "normal" && (name != "confidence" || !confidence))
      names += (names.empty() ? "" : ", ") + name;
  if (names.empty())
    return std::string();
  return extension == "ply" ? ", and INPUT's properties " + names
                            : " (a PLY OUTPUT would keep INPUT's " + names + ")";
}

/// What the write stage's summary line says of OUTPUT after its path.
inline std::string output_summary(const Point_set& points, const std::string& extension, bool ascii, bool confidence)
{
  return (extension == "ply" ? std::string(ascii ? "ASCII" : "binary") + " PLY" : std::string("text")) + ", " +
         std::to_string(points.size()) + " points with normals" + (confidence ? " and confidence" : "") +
         kept_properties(points, confidence, extension);
}

} // namespace orient_points

#endif // ORIENT_POINTS_WRITE_OUTPUT_H
