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

#include <algorithm>
#include <cerrno>
#include <cmath>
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

/// The points of INPUT, split by whether their coordinates are finite; both
/// lists in INPUT order, with the file's normal (or 0 0 0 when it has none,
/// and always for non-finite points) and a vote of 0.
struct Input_points
{
  std::vector<Entry> finite;
  std::vector<Entry> non_finite;
  std::size_t size = 0;
  bool has_normals = false;
};

namespace internal {

inline bool finite(const Point& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

inline std::string one_line(std::string s)
{
  for(char& c : s)
    if(c == '\n' || c == '\r')
      c = ' ';
  while(!s.empty() && s.back() == ' ')
    s.pop_back();
  return s;
}

inline std::string first_line(const std::string& s)
{
  std::istringstream is(s);
  std::string line;
  while(std::getline(is, line))
    if(!one_line(line).empty())
      return one_line(line);
  return std::string();
}

/// 0 when all points coincide, 1 when they are collinear, 2 coplanar, 3
/// otherwise (exact predicates).
inline int affine_dimension(const std::vector<Point>& points)
{
  if(points.empty())
    return -1;
  const Point& p0 = points[0];
  auto i1 = std::find_if(points.begin(), points.end(), [&](const Point& p) { return p != p0; });
  if(i1 == points.end())
    return 0;
  const Point& p1 = *i1;
  auto i2 = std::find_if(points.begin(), points.end(), [&](const Point& p) { return !CGAL::collinear(p0, p1, p); });
  if(i2 == points.end())
    return 1;
  const Point& p2 = *i2;
  auto i3 = std::find_if(points.begin(), points.end(),
                         [&](const Point& p) { return CGAL::orientation(p0, p1, p2, p) != CGAL::COPLANAR; });
  return i3 == points.end() ? 2 : 3;
}

} // namespace internal

/// Fails, before anything is read, when INPUT is missing, a folder,
/// unreadable, or not of a format the tool reads.
inline void check_input_file(const std::string& path)
{
  struct stat st;
  if(::stat(path.c_str(), &st) != 0)
    throw Error("cannot read INPUT '" + path + "': " + std::strerror(errno));
  if(S_ISDIR(st.st_mode))
    throw Error("cannot read INPUT '" + path + "': it is a folder");
  std::ifstream is(path, std::ios::binary);
  if(!is)
    throw Error("cannot read INPUT '" + path + "': " + std::strerror(errno));
  const std::string e = internal::lower_extension(path);
  if(e != "xyz" && e != "pwn" && e != "ply" && e != "off")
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
  for(std::size_t number = 1; std::getline(is, line); ++number)
  {
    if(number <= 2) // "ply" and the format line
      continue;
    std::istringstream words(line);
    std::string keyword, type, name;
    words >> keyword;
    if(keyword == "end_header")
      return;
    if(keyword == "element")
      element_seen = true;
    if(keyword != "property")
      continue;
    if(!element_seen)
      reject(number, "a property before any element");
    words >> type;
    if(type == "list")
    {
      std::string count_type, item_type;
      words >> count_type >> item_type;
    }
    words >> name;
    if(name != "x" && name != "y" && name != "z" && name != "nx" && name != "ny" && name != "nz")
      continue;
    const std::string real = type == "float" || type == "float32" ? "float"
                             : type == "double" || type == "float64" ? "double" : "";
    if(real.empty() || (!coordinate_type.empty() && real != coordinate_type))
      reject(number, "x, y, z, nx, ny, nz must all be float or all double");
    coordinate_type = real;
  }
}

/// Reads INPUT (a checked file) with CGAL::IO::read_point_set(). `chatter`
/// is where CGAL's messages go: its first line explains a failed read.
/// Throws Error when the file is not a valid point file, holds no point, or
/// its finite points are all equal or on a line (they span no surface; and
/// CGAL's jet fitting crashes on coincident points).
inline Input_points read_input(const std::string& path, std::ostringstream& chatter)
{
  if(internal::lower_extension(path) == "ply")
    check_ply_header(path);
  CGAL::Point_set_3<Point, Vector> file_points;
  chatter.str("");
  if(!CGAL::IO::read_point_set(path, file_points))
  {
    const std::string why = internal::first_line(chatter.str());
    throw Error("cannot read INPUT '" + path + "': not a valid " + internal::lower_extension(path) +
                " point file" + (why.empty() ? "" : " (" + why + ")"));
  }
  if(file_points.size() == 0)
    throw Error("INPUT '" + path + "' holds no point");
  Input_points input;
  input.size = file_points.size();
  input.has_normals = file_points.has_normal_map();
  input.finite.reserve(input.size);
  std::size_t index = 0;
  for(auto it = file_points.begin(); it != file_points.end(); ++it, ++index)
  {
    const Point& p = file_points.point(*it);
    if(internal::finite(p))
      input.finite.emplace_back(p, input.has_normals ? file_points.normal(*it) : CGAL::NULL_VECTOR, index, 0);
    else
      input.non_finite.emplace_back(p, CGAL::NULL_VECTOR, index, 0);
  }
  std::vector<Point> finite_points;
  finite_points.reserve(input.finite.size());
  for(const Entry& e : input.finite)
    finite_points.push_back(std::get<0>(e));
  const int dimension = internal::affine_dimension(finite_points);
  if(dimension == 0 || dimension == 1)
    throw Error("the points of INPUT '" + path + "' are " +
                (dimension == 0 ? std::string("all equal") : std::string("on a line")) +
                ": they span no surface to orient");
  return input;
}

} // namespace orient_points

#endif
