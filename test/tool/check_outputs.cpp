// SPDX-License-Identifier: GPL-3.0-or-later
// Test checker of the orient_points tool: compares what the tool wrote with
// what it was given. Prints one line; exit status 0 when every check holds.
//
//   orient_points_check points REFERENCE OUTPUT [--dropped] [--confidence]
//                              [--min-outward F] [--inward] [--min-voted V]
//                              [--subset]
//     OUTPUT has REFERENCE's points in REFERENCE's order (without the ones
//     whose reference normal is 0 0 0 or coordinates non-finite with
//     --dropped; with --subset, some of them, in order); those unorientable ones, when kept, have the normal 0 0 0;
//     every other normal has unit length, lies along the sphere's radius
//     and points outwards (inwards with --inward) for at least a fraction F
//     (default 0.99) of the points. With --confidence, OUTPUT has the int
//     property "confidence" (0 on unorientable points, non-zero on at least
//     a fraction V, default 0.5, of the others);
//     without, it has none.
//   orient_points_check normals REFERENCE OUTPUT F [--subset]
//     OUTPUT has REFERENCE's points in REFERENCE's order (with --subset,
//     some of them, in order), and at least a fraction F of its normals
//     point to the side of REFERENCE's normals.
//   orient_points_check properties REFERENCE OUTPUT
//     Every property of REFERENCE's points but the coordinates and normals
//     (PLY properties such as colours and labels) is in OUTPUT with the same
//     type and, point by point, the same values.
//   orient_points_check mesh MESH [--min-faces N] [--open] [--any-shape]
//     MESH is a closed (with --open: an open) triangle mesh with at least N
//     faces (default 100) whose vertices lie on the test sphere (centre
//     0.3,-0.2,0.5, radius 1.5; not checked with --any-shape).
//   orient_points_check png PICTURE W H [--min-front F] [--max-front F]
//                                        [--min-back F] [--max-back F]
//                                        [--min-grey F] [--max-grey F]
//     PICTURE decodes (libpng) to W x H pixels; of its non-white pixels the
//     fractions that are warm (front-facing), black (back-facing) and grey
//     (unoriented) are within the bounds; at least 5 % of the pixels are not background.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <png.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Point_set_3<Point, Vector> Point_set;

namespace {

const Point sphere_centre(0.3, -0.2, 0.5);
const double sphere_radius = 1.5;

int fail(const std::string& what)
{
  std::cout << "FAIL: " << what << std::endl;
  return 1;
}

bool finite(const Point& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

bool same_coordinate(double a, double b)
{
  if (std::isnan(a) || std::isnan(b))
    return std::isnan(a) && std::isnan(b);
  return std::abs(a - b) <= 1e-12 * (1. + std::abs(a));
}

bool same_point(const Point& a, const Point& b)
{
  return same_coordinate(a.x(), b.x()) && same_coordinate(a.y(), b.y()) && same_coordinate(a.z(), b.z());
}

std::string str(const Point& p)
{
  std::ostringstream os;
  os.precision(17);
  os << p;
  return os.str();
}

/// For each point of `output`, in order, the index in `reference` of the same
/// point, each after the previous one's: OUTPUT kept some of REFERENCE's
/// points in REFERENCE's order. An error message when it did not, else empty.
std::string kept_in_order(const std::vector<Point>& reference, const Point_set& output,
                          std::vector<std::size_t>& kept)
{
  kept.clear();
  std::size_t j = 0;
  for (auto it = output.begin(); it != output.end(); ++it, ++j)
  {
    while (j < reference.size() && !same_point(reference[j], output.point(*it)))
      ++j;
    if (j == reference.size())
      return "output point " + str(output.point(*it)) + " is not in the reference, in its order";
    kept.push_back(j);
  }
  return std::string();
}

/// When `name` is a property of type T in `reference`: "" if `output` has it
/// with the same values, else what differs. "-" when `reference` has no such T property.
template <typename T>
std::string compare_property(const Point_set& reference, const Point_set& output, const std::string& name)
{
  const auto [expected, in_reference] = reference.property_map<T>(name);
  if (!in_reference)
    return "-";
  const auto [written, in_output] = output.property_map<T>(name);
  if (!in_output)
    return "OUTPUT has no property " + name + " of the reference's type";
  auto it = output.begin();
  std::size_t i = 0;
  for (auto ref = reference.begin(); ref != reference.end(); ++ref, ++it, ++i)
    if (!(expected[*ref] == written[*it]))
      return "property " + name + " differs at point " + std::to_string(i);
  return "";
}

int check_properties(int argc, char** argv)
{
  if (argc != 4)
    return fail("properties REFERENCE OUTPUT");
  Point_set reference, output;
  if (!CGAL::IO::read_point_set(argv[2], reference))
    return fail(std::string("cannot read reference ") + argv[2]);
  if (!CGAL::IO::read_point_set(argv[3], output))
    return fail(std::string("cannot read output ") + argv[3]);
  if (output.size() != reference.size())
    return fail("output has " + std::to_string(output.size()) + " points, expected " +
                std::to_string(reference.size()));
  std::string checked;
  for (const std::string& name : reference.base().properties())
  {
    if (name == "index" || name == "point" || name == "normal")
      continue;
    std::string result = compare_property<unsigned char>(reference, output, name);
    for (const auto& compare : {compare_property<int>, compare_property<float>, compare_property<double>})
      if (result == "-")
        result = compare(reference, output, name);
    if (result == "-")
      return fail("reference property " + name + " has a type the check does not know");
    if (!result.empty())
      return fail(result);
    checked += " " + name;
  }
  if (checked.empty())
    return fail("the reference has no property to compare");
  std::cout << "OK: " << output.size() << " points, the same" << checked << std::endl;
  return 0;
}

int check_points(int argc, char** argv)
{
  if (argc < 4)
    return fail("points REFERENCE OUTPUT [options]");
  bool dropped = false, confidence = false, inward = false, subset = false;
  double min_outward = 0.99, min_voted = 0.5;
  for (int i = 4; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--dropped")
      dropped = true;
    else if (a == "--subset")
      subset = true;
    else if (a == "--confidence")
      confidence = true;
    else if (a == "--inward")
      inward = true;
    else if (a == "--min-outward" && i + 1 < argc)
      min_outward = std::atof(argv[++i]);
    else if (a == "--min-voted" && i + 1 < argc)
      min_voted = std::atof(argv[++i]);
    else
      return fail("unknown option " + a);
  }
  Point_set reference, output;
  if (!CGAL::IO::read_point_set(argv[2], reference))
    return fail(std::string("cannot read reference ") + argv[2]);
  if (!CGAL::IO::read_point_set(argv[3], output))
    return fail(std::string("cannot read output ") + argv[3]);
  if (!output.has_normal_map())
    return fail("output has no normals");

  // Which reference points can be oriented: finite, and a non-zero normal
  // when the reference has normals.
  std::vector<Point> expected_points;
  std::vector<bool> expected_orientable;
  for (auto it = reference.begin(); it != reference.end(); ++it)
  {
    const bool orientable =
      finite(reference.point(*it)) && (!reference.has_normal_map() || reference.normal(*it) != CGAL::NULL_VECTOR);
    if (dropped && !orientable)
      continue;
    expected_points.push_back(reference.point(*it));
    expected_orientable.push_back(orientable);
  }
  if (subset) // the reference points that OUTPUT kept, in order
  {
    std::vector<std::size_t> kept;
    const std::string error = kept_in_order(expected_points, output, kept);
    if (!error.empty())
      return fail(error);
    std::vector<Point> kept_points;
    std::vector<bool> kept_orientable;
    for (std::size_t j : kept)
    {
      kept_points.push_back(expected_points[j]);
      kept_orientable.push_back(expected_orientable[j]);
    }
    expected_points.swap(kept_points);
    expected_orientable.swap(kept_orientable);
  }
  if (output.size() != expected_points.size())
    return fail("output has " + std::to_string(output.size()) + " points, expected " +
                std::to_string(expected_points.size()));

  std::pair<Point_set::Property_map<int>, bool> votes(Point_set::Property_map<int>(), false);
  votes = output.property_map<int>("confidence");
  if (confidence && !votes.second)
    return fail("output has no int property 'confidence'");
  if (!confidence && votes.second)
    return fail("output has a 'confidence' property it was not asked for");

  std::size_t i = 0, orientable = 0, outward = 0, radial = 0, voted = 0;
  for (auto it = output.begin(); it != output.end(); ++it, ++i)
  {
    const Point& p = output.point(*it);
    const Vector& n = output.normal(*it);
    if (!same_point(p, expected_points[i]))
      return fail("point " + std::to_string(i) + " is " + str(p) + ", expected " + str(expected_points[i]) +
                  " (order or coordinates not kept)");
    const int vote = votes.second ? votes.first[*it] : 0;
    if (!expected_orientable[i])
    {
      if (n != CGAL::NULL_VECTOR)
        return fail("unorientable point " + std::to_string(i) + " has a non-zero normal");
      if (vote != 0)
        return fail("unorientable point " + std::to_string(i) + " has the vote " + std::to_string(vote));
      continue;
    }
    ++orientable;
    const double length = std::sqrt(n.squared_length());
    if (!(std::abs(length - 1.) < 1e-6))
      return fail("normal " + std::to_string(i) + " has length " + std::to_string(length));
    const Vector r = (p - sphere_centre) / std::sqrt((p - sphere_centre).squared_length());
    const double d = (inward ? -1. : 1.) * (n * r);
    outward += d > 0. ? 1 : 0;
    radial += std::abs(d) > 0.95 ? 1 : 0;
    if (std::abs(vote) > 64)
      return fail("vote " + std::to_string(vote) + " of point " + std::to_string(i) + " is out of range");
    voted += vote != 0 ? 1 : 0;
  }
  if (orientable == 0)
    return fail("no orientable point");
  const double outward_share = double(outward) / double(orientable);
  const double radial_share = double(radial) / double(orientable);
  const double voted_share = double(voted) / double(orientable);
  if (outward_share < min_outward)
    return fail(std::string(inward ? "inward" : "outward") + " share " + std::to_string(outward_share) + " below " +
                std::to_string(min_outward));
  if (radial_share < 0.95)
    return fail("only " + std::to_string(radial_share) + " of the normals lie along the radius");
  if (confidence && voted_share < min_voted)
    return fail("only " + std::to_string(voted_share) + " of the points have a non-zero vote");
  std::cout << "OK: " << output.size() << " points in order, " << orientable << " oriented, "
            << (inward ? "inward " : "outward ") << outward_share << ", radial " << radial_share
            << (confidence ? ", voted " + std::to_string(voted_share) : std::string()) << std::endl;
  return 0;
}

int check_normals(int argc, char** argv)
{
  const bool subset = argc == 6 && std::string(argv[5]) == "--subset";
  if (argc != 5 && !subset)
    return fail("normals REFERENCE OUTPUT F [--subset]");
  const double min_agreement = std::atof(argv[4]);
  Point_set reference, output;
  if (!CGAL::IO::read_point_set(argv[2], reference) || !reference.has_normal_map())
    return fail(std::string("cannot read reference normals from ") + argv[2]);
  if (!CGAL::IO::read_point_set(argv[3], output) || !output.has_normal_map())
    return fail(std::string("cannot read output normals from ") + argv[3]);
  if (!subset && output.size() != reference.size())
    return fail("output has " + std::to_string(output.size()) + " points, expected " +
                std::to_string(reference.size()));
  std::vector<Point> reference_points;
  for (Point_set::Index r : reference)
    reference_points.push_back(reference.point(r));
  std::vector<std::size_t> kept; // with as many points as REFERENCE, its points in its order
  const std::string error = kept_in_order(reference_points, output, kept);
  if (!error.empty())
    return fail(error);
  std::size_t agreeing = 0, i = 0;
  for (auto it = output.begin(); it != output.end(); ++it, ++i)
    agreeing += output.normal(*it) * reference.normal(*(reference.begin() + kept[i])) > 0. ? 1 : 0;
  const double agreement = output.size() > 0 ? double(agreeing) / double(output.size()) : 0.;
  if (agreement < min_agreement)
    return fail("normals on the reference's side " + std::to_string(agreement) + " below " +
                std::to_string(min_agreement));
  std::cout << "OK: " << output.size() << " points, normals on the reference's side " << agreement << std::endl;
  return 0;
}

int check_mesh(int argc, char** argv)
{
  if (argc < 3)
    return fail("mesh MESH [--min-faces N] [--open] [--any-shape]");
  std::size_t min_faces = 100;
  bool open = false, any_shape = false;
  for (int i = 3; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--min-faces" && i + 1 < argc)
      min_faces = std::size_t(std::atol(argv[++i]));
    else if (a == "--open")
      open = true;
    else if (a == "--any-shape")
      any_shape = true;
    else
      return fail("unknown option " + a);
  }
  CGAL::Surface_mesh<Point> mesh;
  if (!CGAL::IO::read_polygon_mesh(argv[2], mesh))
    return fail(std::string("cannot read mesh ") + argv[2]);
  if (mesh.number_of_faces() < min_faces)
    return fail("mesh has " + std::to_string(mesh.number_of_faces()) + " faces, expected at least " +
                std::to_string(min_faces));
  if (!CGAL::is_triangle_mesh(mesh))
    return fail("mesh is not a triangle mesh");
  if (CGAL::is_closed(mesh) == open)
    return fail(open ? "mesh is closed" : "mesh is not closed");
  double sum = 0., worst = 0.;
  for (auto v : mesh.vertices())
  {
    const double r = std::sqrt(CGAL::squared_distance(mesh.point(v), sphere_centre));
    sum += r;
    worst = std::max(worst, std::abs(r - sphere_radius));
  }
  const double mean = sum / double(mesh.number_of_vertices());
  if (!any_shape && (std::abs(mean - sphere_radius) > 0.03 * sphere_radius || worst > 0.1 * sphere_radius))
    return fail("vertices are not on the sphere: mean radius " + std::to_string(mean) + ", worst deviation " +
                std::to_string(worst));
  std::cout << "OK: " << (open ? "open" : "closed") << " mesh, " << mesh.number_of_vertices() << " vertices, "
            << mesh.number_of_faces() << " faces, mean radius " << mean << ", worst deviation " << worst
            << std::endl;
  return 0;
}

int check_png(int argc, char** argv)
{
  if (argc < 5)
    return fail("png PICTURE W H [bounds]");
  const unsigned width = unsigned(std::atol(argv[3])), height = unsigned(std::atol(argv[4]));
  double min_front = 0., max_front = 1., min_back = 0., max_back = 1., min_grey = 0., max_grey = 1.;
  for (int i = 5; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (i + 1 >= argc)
      return fail("option " + a + " needs a value");
    const double v = std::atof(argv[++i]);
    if (a == "--min-front")
      min_front = v;
    else if (a == "--max-front")
      max_front = v;
    else if (a == "--min-back")
      min_back = v;
    else if (a == "--max-back")
      max_back = v;
    else if (a == "--min-grey")
      min_grey = v;
    else if (a == "--max-grey")
      max_grey = v;
    else
      return fail("unknown option " + a);
  }
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, argv[2]))
    return fail(std::string("libpng cannot read ") + argv[2] + ": " + image.message);
  image.format = PNG_FORMAT_RGB;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr))
    return fail(std::string("libpng cannot decode ") + argv[2] + ": " + image.message);
  if (image.width != width || image.height != height)
    return fail("picture is " + std::to_string(image.width) + "x" + std::to_string(image.height) + ", expected " +
                std::to_string(width) + "x" + std::to_string(height));
  std::size_t covered = 0, front = 0, back = 0, grey = 0;
  for (std::size_t k = 0; k + 2 < pixels.size(); k += 3)
  {
    const int r = pixels[k], g = pixels[k + 1], b = pixels[k + 2];
    if (r > 250 && g > 250 && b > 250)
      continue; // background
    ++covered;
    if (r < 20 && g < 20 && b < 20)
      ++back;
    else if (r > g && g > b && r > 40)
      ++front;
    else if (std::abs(r - g) < 10 && std::abs(g - b) < 10 && r > 110 && r < 200)
      ++grey;
  }
  const double total = double(width) * double(height);
  if (covered < 0.05 * total)
    return fail("only " + std::to_string(covered) + " of " + std::to_string(std::size_t(total)) +
                " pixels show points");
  const double front_share = double(front) / double(covered), back_share = double(back) / double(covered);
  if (front_share < min_front || front_share > max_front)
    return fail("front-facing (warm) share " + std::to_string(front_share) + " not in [" +
                std::to_string(min_front) + ", " + std::to_string(max_front) + "]");
  const double grey_share = double(grey) / double(covered);
  if (grey_share < min_grey || grey_share > max_grey)
    return fail("unoriented (grey) share " + std::to_string(grey_share) + " not in [" + std::to_string(min_grey) +
                ", " + std::to_string(max_grey) + "]");
  if (back_share < min_back || back_share > max_back)
    return fail("back-facing (black) share " + std::to_string(back_share) + " not in [" + std::to_string(min_back) +
                ", " + std::to_string(max_back) + "]");
  std::cout << "OK: " << width << "x" << height << " PNG, " << covered << " covered pixels, front " << front_share
            << ", back " << back_share << ", grey " << grey_share << std::endl;
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  const std::string what = argc > 1 ? argv[1] : "";
  if (what == "points")
    return check_points(argc, argv);
  if (what == "normals")
    return check_normals(argc, argv);
  if (what == "properties")
    return check_properties(argc, argv);
  if (what == "mesh")
    return check_mesh(argc, argv);
  if (what == "png")
    return check_png(argc, argv);
  return fail("usage: orient_points_check points|normals|properties|mesh|png ...");
}
