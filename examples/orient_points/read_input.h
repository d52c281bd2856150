// SPDX-License-Identifier: GPL-3.0-or-later
// Reading INPUT for orient_points: the checks on the file, CGAL's point set
// reader, and the checks on what was read. The tool and its fuzz target
// (test/fuzz) both call read_input(), so the fuzzer feeds its bytes to exactly
// the code the tool runs.

#ifndef ORIENT_POINTS_READ_INPUT_H
#define ORIENT_POINTS_READ_INPUT_H

#include "options.h" // Error, lower_extension

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <sys/stat.h>

namespace orient_points {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;

/// One point: position, normal, index in INPUT, visibility vote.
typedef std::tuple<Point, Vector, std::size_t, int> Entry;

typedef CGAL::Point_set_3<Point, Vector> Point_set;
typedef CGAL::Nth_of_tuple_property_map<0, Entry> Point_map;
typedef CGAL::Nth_of_tuple_property_map<1, Entry> Normal_map;

inline std::vector<Point> positions(const std::vector<Entry>& entries)
{
  std::vector<Point> points;
  points.reserve(entries.size());
  for (const Entry& e : entries)
    points.push_back(std::get<0>(e));
  return points;
}

/// The points of INPUT, split by whether their coordinates are finite; both
/// lists in INPUT order, with the file's normal (or 0 0 0 when it has none,
/// and always for non-finite points) and a vote of 0.
struct Input_points
{
  std::vector<Entry> finite;
  std::vector<Entry> non_finite;
  std::size_t size = 0;
  bool has_normals = false;
  /// INPUT as read, in its order, with all its per-point properties (PLY
  /// properties; an .xyz file's colours and extra columns): what OUTPUT keeps.
  Point_set file_points;
  /// What the columns of an .xyz or .pwn INPUT were taken for, when not
  /// "x y z" nor "x y z nx ny nz"; empty otherwise.
  std::string columns_note;
};

namespace internal {

inline bool finite(const Point& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

inline std::string one_line(std::string s)
{
  for (char& c : s)
    if (c == '\n' || c == '\r')
      c = ' ';
  while (!s.empty() && s.back() == ' ')
    s.pop_back();
  return s;
}

inline std::string first_line(const std::string& s)
{
  std::istringstream is(s);
  std::string line;
  while (std::getline(is, line))
    if (!one_line(line).empty())
      return one_line(line);
  return std::string();
}

/// 0 when all points coincide, 1 when they are collinear, 2 coplanar, 3
/// otherwise (exact predicates).
inline int affine_dimension(const std::vector<Point>& points)
{
  if (points.empty())
    return -1;
  const Point& p0 = points[0];
  auto i1 = std::find_if(points.begin(), points.end(), [&](const Point& p) { return p != p0; });
  if (i1 == points.end())
    return 0;
  const Point& p1 = *i1;
  auto i2 = std::find_if(points.begin(), points.end(), [&](const Point& p) { return !CGAL::collinear(p0, p1, p); });
  if (i2 == points.end())
    return 1;
  const Point& p2 = *i2;
  auto i3 = std::find_if(points.begin(), points.end(),
                         [&](const Point& p) { return CGAL::orientation(p0, p1, p2, p) != CGAL::COPLANAR; });
  return i3 == points.end() ? 2 : 3;
}

/// How the columns of an .xyz or .pwn file read, from its first 1000 lines
/// with numbers (a first line holding one number, a point count, is skipped
/// as CGAL's reader does).
struct Xyz_columns
{
  std::size_t count = 3; // numbers on the shortest line; 3 when none was found
  bool mixed = false;    // lines with different counts
  bool colours = false;  // columns 4-6 integers in 0-255 and not all unit triples
};

/// The numbers at the start of `line` (up to the first word that is none).
inline std::vector<double> leading_numbers(const std::string& line)
{
  std::vector<double> numbers;
  const char* at = line.c_str();
  for (;;)
  {
    char* end = nullptr;
    const double v = std::strtod(at, &end);
    if (end == at)
      break;
    numbers.push_back(v);
    at = end;
  }
  return numbers;
}

inline bool skipped_xyz_line(const std::string& line)
{
  const std::size_t first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

inline Xyz_columns xyz_columns(const std::string& path)
{
  std::ifstream is(path);
  Xyz_columns columns;
  std::size_t lines = 0, smallest = 0, largest = 0;
  bool all_integer_triples = true, any_long_triple = false;
  std::string line;
  for (std::size_t number = 1; lines < 1000 && std::getline(is, line); ++number)
  {
    if (skipped_xyz_line(line))
      continue;
    const std::vector<double> v = leading_numbers(line);
    if (v.size() < 3) // a point count on the first line, or an error CGAL's reader reports
      continue;
    ++lines;
    smallest = lines == 1 ? v.size() : std::min(smallest, v.size());
    largest = std::max(largest, v.size());
    if (v.size() >= 6)
    {
      for (int i = 3; i < 6; ++i)
        all_integer_triples = all_integer_triples && v[i] >= 0. && v[i] <= 255. && v[i] == std::floor(v[i]);
      any_long_triple = any_long_triple || v[3] * v[3] + v[4] * v[4] + v[5] * v[5] > 1.5 * 1.5;
    }
  }
  if (lines == 0)
    return columns;
  columns.count = smallest;
  columns.mixed = smallest != largest;
  columns.colours = smallest >= 6 && all_integer_triples && any_long_triple;
  return columns;
}

/// Reads an .xyz or .pwn file whose columns CGAL's reader would misread
/// (colours as normals), refuse (4 or 5 columns) or drop (columns after the
/// 6th): x y z as the point, columns 4-6 as the normal or as the uchar
/// properties red, green, blue (colours), any other column as the double
/// property column_N (N counted from 1). The count of columns is that of the
/// first lines (xyz_columns): a later line with fewer is an error, the
/// numbers after that count are not read.
inline void read_xyz_columns(const std::string& path, const Xyz_columns& columns, Point_set& points)
{
  const bool normals = !columns.colours && columns.count >= 6;
  if (normals)
    points.add_normal_map();
  std::vector<Point_set::Property_map<double>> extra;
  Point_set::Property_map<unsigned char> rgb[3];
  for (std::size_t c = normals ? 6 : 3; c < columns.count; ++c)
    if (columns.colours && c < 6)
      rgb[c - 3] = points.add_property_map<unsigned char>(c == 3 ? "red" : c == 4 ? "green" : "blue", 0).first;
    else
      extra.push_back(points.add_property_map<double>("column_" + std::to_string(c + 1), 0.).first);
  std::ifstream is(path);
  std::string line;
  bool first_data_line = true;
  for (std::size_t number = 1; std::getline(is, line); ++number)
  {
    if (skipped_xyz_line(line))
      continue;
    const std::vector<double> v = leading_numbers(line);
    if (first_data_line && !v.empty() && v.size() < 3) // a point count, as CGAL's reader allows
    {
      first_data_line = false;
      continue;
    }
    first_data_line = false;
    if (v.size() < columns.count)
      throw Error("cannot read INPUT '" + path + "': not a valid " + lower_extension(path) + " point file (line " +
                  std::to_string(number) + ": " + std::to_string(v.size()) + " numbers, expected " +
                  std::to_string(columns.count) + ")");
    const Point_set::Index index = *points.insert(Point(v[0], v[1], v[2]));
    if (normals)
      points.normal(index) = Vector(v[3], v[4], v[5]);
    std::size_t next_extra = 0;
    for (std::size_t c = normals ? 6 : 3; c < columns.count; ++c)
      if (columns.colours && c < 6)
      {
        if (!(v[c] >= 0. && v[c] <= 255. && v[c] == std::floor(v[c])))
          throw Error("cannot read INPUT '" + path + "': line " + std::to_string(number) + ", column " +
                      std::to_string(c + 1) + ": not a colour (an integer 0-255) as on the lines before");
        rgb[c - 3][index] = (unsigned char)(v[c]);
      }
      else
        extra[next_extra++][index] = v[c];
  }
}

} // namespace internal

/// Fails, before anything is read, when INPUT is missing, a folder,
/// unreadable, or not of a format the tool reads.
inline void check_input_file(const std::string& path)
{
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw Error("cannot read INPUT '" + path + "': " + std::strerror(errno));
  if (S_ISDIR(st.st_mode))
    throw Error("cannot read INPUT '" + path + "': it is a folder");
  std::ifstream is(path, std::ios::binary);
  if (!is)
    throw Error("cannot read INPUT '" + path + "': " + std::strerror(errno));
  const std::string e = internal::lower_extension(path);
  if (e != "xyz" && e != "pwn" && e != "ply" && e != "off")
    throw Error("INPUT '" + path + "' must end in .xyz, .pwn, .ply or .off");
}

/// Rejects the PLY headers on which CGAL 5.5's reader has undefined
/// behaviour (a crash, found by the fuzzer), reading them line for line as
/// CGAL does:
/// - a "property" line before any "element" line (CGAL appends it to the
///   last element read);
/// - coordinates (x, y, z, nx, ny, nz) that are lists, or not all float or
///   all double (CGAL reads all six with the type of the first float it sees).
inline void check_ply_header(const std::string& path)
{
  std::ifstream is(path, std::ios::binary);
  std::string line;
  bool element_seen = false;
  std::string coordinate_type; // of the first coordinate seen
  const auto reject = [&](std::size_t number, const std::string& why) {
    throw Error("cannot read INPUT '" + path + "': not a valid ply point file (line " + std::to_string(number) +
                ": " + why + ")");
  };
  for (std::size_t number = 1; std::getline(is, line); ++number)
  {
    if (number <= 2) // "ply" and the format line
      continue;
    std::istringstream words(line);
    std::string keyword, type, name;
    words >> keyword;
    if (keyword == "end_header")
      return;
    if (keyword == "element")
      element_seen = true;
    if (keyword != "property")
      continue;
    if (!element_seen)
      reject(number, "a property before any element");
    words >> type;
    if (type == "list")
    {
      std::string count_type, item_type;
      words >> count_type >> item_type;
    }
    words >> name;
    if (name != "x" && name != "y" && name != "z" && name != "nx" && name != "ny" && name != "nz")
      continue;
    const std::string real = type == "float" || type == "float32"    ? "float"
                             : type == "double" || type == "float64" ? "double"
                                                                     : "";
    if (real.empty() || (!coordinate_type.empty() && real != coordinate_type))
      reject(number, "x, y, z, nx, ny, nz must all be float or all double");
    coordinate_type = real;
  }
}

/// The scanner positions of --viewpoints-file: one "x y z" per line, "#" comments.
inline std::vector<Point> read_viewpoints(const std::string& path)
{
  struct stat st;
  if (::stat(path.c_str(), &st) != 0 || S_ISDIR(st.st_mode))
    throw Error("cannot read --viewpoints-file '" + path +
                "': " + (S_ISDIR(st.st_mode) ? std::string("it is a folder") : std::string(std::strerror(errno))));
  std::ifstream is(path);
  if (!is)
    throw Error("cannot read --viewpoints-file '" + path + "': " + std::strerror(errno));
  std::vector<Point> v;
  std::string line;
  for (std::size_t number = 1; std::getline(is, line); ++number)
  {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#')
      continue;
    std::istringstream ls(line);
    double x, y, z;
    if (!(ls >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw Error("--viewpoints-file '" + path + "', line " + std::to_string(number) +
                  ": expected \"x y z\", got '" + internal::one_line(line) + "'");
    v.emplace_back(x, y, z);
  }
  if (v.empty())
    throw Error("--viewpoints-file '" + path + "' holds no viewpoint");
  return v;
}

/// Throws Error unless INPUT has the three float or double properties
/// `names` (--sensor-properties).
inline void check_sensor_properties(const Point_set& points, const std::array<std::string, 3>& names,
                                    const std::string& path)
{
  for (const std::string& name : names)
    if (!points.property_map<double>(name).second && !points.property_map<float>(name).second)
      throw Error("INPUT '" + path + "' has no float or double property '" + name + "' (--sensor-properties)");
}

/// The values of INPUT's property `name` as read: any of PLY's integer types,
/// or a float or double column (an .xyz file's column_N). False if INPUT has
/// no such property.
inline bool property_values(const Point_set& points, const std::string& name, std::vector<double>& values)
{
  const auto read_as = [&](auto type) {
    const auto map = points.property_map<decltype(type)>(name);
    if (!map.second)
      return false;
    values.clear();
    values.reserve(points.size());
    for (Point_set::Index i : points)
      values.push_back(double(map.first[i]));
    return true;
  };
  return read_as(int()) || read_as((unsigned int)(0)) || read_as(short()) || read_as((unsigned short)(0)) ||
         read_as((signed char)(0)) || read_as((unsigned char)(0)) || read_as(double()) || read_as(float());
}

/// The scanner position of each point of `points`, in its order, from its
/// three properties `names`, checked by check_sensor_properties().
inline std::vector<Point> sensor_positions(const Point_set& points, const std::array<std::string, 3>& names)
{
  std::array<std::vector<double>, 3> coordinates;
  for (int axis = 0; axis < 3; ++axis)
    property_values(points, names[axis], coordinates[axis]);
  std::vector<Point> sensors;
  sensors.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    sensors.emplace_back(coordinates[0][i], coordinates[1][i], coordinates[2][i]);
  return sensors;
}

/// Throws Error unless INPUT has a property `name` (--scan-index-property)
/// whose every value is a whole number from 0 to `count` - 1: the line of
/// --viewpoints-file that holds the point's scanner, its first position 0.
inline void check_scan_indices(const Point_set& points, const std::string& name, std::size_t count,
                               const std::string& path)
{
  std::vector<double> indices;
  if (!property_values(points, name, indices))
    throw Error("INPUT '" + path + "' has no property '" + name + "' (--scan-index-property)");
  for (std::size_t i = 0; i < indices.size(); ++i)
    if (!(indices[i] >= 0. && indices[i] < double(count) && std::floor(indices[i]) == indices[i]))
    {
      std::ostringstream value;
      value << indices[i];
      throw Error("INPUT '" + path + "', point " + std::to_string(i + 1) + ": scan index " + value.str() + " ('" +
                  name + "') is not one of the " + std::to_string(count) + " positions of --viewpoints-file (0 to " +
                  std::to_string(count - 1) + ")");
    }
}

/// The scanner position of each point of `points`, in its order: the one of
/// `scanners` that its property `name` numbers, checked by check_scan_indices().
inline std::vector<Point> scanner_of_each_point(const Point_set& points, const std::string& name,
                                                const std::vector<Point>& scanners)
{
  std::vector<double> indices;
  property_values(points, name, indices);
  std::vector<Point> sensors;
  sensors.reserve(indices.size());
  for (double index : indices)
    sensors.push_back(scanners[std::size_t(index)]);
  return sensors;
}

/// Reads INPUT (a checked file) with CGAL::IO::read_point_set(). `chatter`
/// is where CGAL's messages go: its first line explains a failed read.
/// Throws Error when the file is not a valid point file, holds no point, or
/// its finite points are all equal or on a line (they span no surface; and
/// CGAL's jet fitting crashes on coincident points).
inline Input_points read_input(const std::string& path, std::ostringstream& chatter)
{
  const std::string extension = internal::lower_extension(path);
  if (extension == "ply")
    check_ply_header(path);
  Input_points input;
  Point_set& file_points = input.file_points;
  const internal::Xyz_columns columns =
    extension == "xyz" || extension == "pwn" ? internal::xyz_columns(path) : internal::Xyz_columns();
  if (!columns.mixed && (columns.colours || columns.count == 4 || columns.count == 5 || columns.count > 6))
  {
    internal::read_xyz_columns(path, columns, file_points);
    const std::size_t first_extra = columns.colours || columns.count > 6 ? 6 : 3;
    std::string extra;
    for (std::size_t c = first_extra; c < columns.count; ++c)
      extra += (extra.empty() ? "" : ", ") + ("column_" + std::to_string(c + 1));
    if (columns.colours)
      input.columns_note = "columns 4-6 are colours (integers 0-255), not normals: a PLY OUTPUT keeps them as red, "
                           "green, blue" +
                           (extra.empty() ? std::string() : ", and " + extra);
    else
      input.columns_note = std::to_string(columns.count) + " columns: x y z" +
                           (columns.count > 6 ? ", normals and " + extra : " and " + extra + ", not normals") +
                           ", which a PLY OUTPUT keeps";
  }
  else
  {
    chatter.str("");
    if (!CGAL::IO::read_point_set(path, file_points))
    {
      const std::string why = internal::first_line(chatter.str());
      throw Error("cannot read INPUT '" + path + "': not a valid " + extension + " point file" +
                  (why.empty() ? "" : " (" + why + ")"));
    }
  }
  if (file_points.size() == 0)
    throw Error("INPUT '" + path + "' holds no point");
  input.size = file_points.size();
  input.has_normals = file_points.has_normal_map();
  input.finite.reserve(input.size);
  std::size_t index = 0;
  for (auto it = file_points.begin(); it != file_points.end(); ++it, ++index)
  {
    const Point& p = file_points.point(*it);
    if (internal::finite(p))
      input.finite.emplace_back(p, input.has_normals ? file_points.normal(*it) : CGAL::NULL_VECTOR, index, 0);
    else
      input.non_finite.emplace_back(p, CGAL::NULL_VECTOR, index, 0);
  }
  std::vector<Point> finite_points;
  finite_points.reserve(input.finite.size());
  for (const Entry& e : input.finite)
    finite_points.push_back(std::get<0>(e));
  const int dimension = internal::affine_dimension(finite_points);
  if (dimension == 0 || dimension == 1)
    throw Error("the points of INPUT '" + path + "' are " +
                (dimension == 0 ? std::string("all equal") : std::string("on a line")) +
                ": they span no surface to orient");
  return input;
}

} // namespace orient_points

#endif
