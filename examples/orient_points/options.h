// SPDX-License-Identifier: GPL-3.0-or-later
// Command line of the orient_points example: the options, their defaults,
// their checks and the --help text. Every check that can be made before the
// input is read is made here, so a wrong command line fails before any work.

#ifndef ORIENT_POINTS_OPTIONS_H
#define ORIENT_POINTS_OPTIONS_H

#include <CGAL/orient_by_contraction_visibility.h> // Defaults

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace orient_points {

/// What went wrong, in one line, for the user.
struct Error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

enum class Normals { jet, pca, input };
enum class Method { contraction_visibility, mst, none };

struct Options
{
  std::string input;
  std::string output;
  // Thinning before the normals: factors of the average spacing, unset: off.
  std::optional<double> outlier_factor;
  std::optional<double> simplify_factor;
  Normals normals = Normals::jet;
  std::optional<std::size_t> normal_neighbors; // unset: auto (normal_neighbors.h)
  Method method = Method::contraction_visibility;

  // CGAL::orient_by_contraction_visibility(), with the library's defaults.
  // contraction_weight unset: W_L = 1/(5E), E computed from the input.
  std::size_t neighbors = CGAL::Orient_by_contraction_visibility::Defaults::number_of_neighbors;
  std::size_t viewpoint_count = 14;
  std::string viewpoints_file;
  std::array<std::string, 3> sensor_properties; // empty names: none
  std::string scan_index_property;              // empty: none
  bool closed_surfaces = CGAL::Orient_by_contraction_visibility::Defaults::assume_closed_surfaces;
  double hpr_exponent = CGAL::Orient_by_contraction_visibility::Defaults::hpr_radius_exponent;
  double normal_offset = CGAL::Orient_by_contraction_visibility::Defaults::normal_offset;
  double attraction_weight = CGAL::Orient_by_contraction_visibility::Defaults::attraction_weight;
  std::optional<double> contraction_weight;
  std::vector<double> confidence_scales =
    CGAL::Orient_by_contraction_visibility::Defaults::confidence_weight_scales();
  std::size_t solved_points = CGAL::Orient_by_contraction_visibility::Defaults::maximum_number_of_solved_points;

  // CGAL::mst_orient_normals()
  std::size_t mst_neighbors = 18;

  bool ascii = false;
  bool confidence = false;
  bool drop_unoriented = false;
  std::string reconstruct;
  double mesh_resolution = 0.15; // CGAL's Poisson mesher's approximation distance, times the average spacing
  double trim = 3.;              // faces farther from the points, in average spacings, are removed; 0: off
  std::string render;
  int width = 800;
  int height = 800;
  std::optional<std::array<double, 3>> view;
  std::optional<std::array<double, 3>> up; // unset: guessed from the points
  bool quiet = false;
  bool help = false;
};

namespace internal {

inline std::string lower_extension(const std::string& path)
{
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return std::string();
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

inline double parse_double(const std::string& option, const std::string& text)
{
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || errno == ERANGE || !std::isfinite(v))
    throw Error(option + " expects a number, not '" + text + "'");
  return v;
}

inline std::size_t parse_count(const std::string& option, const std::string& text, std::size_t min,
                               std::size_t max = 1000000)
{
  const bool digits =
    !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
  if (!digits)
    throw Error(option + " expects a whole number, not '" + text + "'");
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE || v < min || v > max)
    throw Error(option + " must be between " + std::to_string(min) + " and " + std::to_string(max) + ", not " +
                text);
  return std::size_t(v);
}

/// The three comma-separated fields of `text` ("A,B,C"), each non-empty.
inline std::array<std::string, 3> three_fields(const std::string& option, const std::string& text, const char* form)
{
  std::array<std::string, 3> fields;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i)
  {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) == (comma == std::string::npos))
      throw Error(option + " expects " + form + ", not '" + text + "'");
    fields[i] = text.substr(start, i < 2 ? comma - start : std::string::npos);
    if (fields[i].empty())
      throw Error(option + " expects " + form + ", not '" + text + "'");
    start = comma + 1;
  }
  return fields;
}

inline std::array<double, 3> parse_direction(const std::string& option, const std::string& text)
{
  const std::array<std::string, 3> fields = three_fields(option, text, "X,Y,Z");
  const std::array<double, 3> d = {
    {parse_double(option, fields[0]), parse_double(option, fields[1]), parse_double(option, fields[2])}};
  if (d[0] == 0. && d[1] == 0. && d[2] == 0.)
    throw Error(option + " must not be the zero vector");
  return d;
}

} // namespace internal

/// The orienter's options within the library's limits (its own check, so
/// that the two never differ); the message names the option.
inline void check_orienter_limits(const Options& o)
{
  namespace cv = CGAL::Orient_by_contraction_visibility::internal;
  cv::Settings s;
  s.number_of_neighbors = o.neighbors;
  s.number_of_viewcube_viewpoints = o.viewpoint_count;
  s.hpr_radius_exponent = o.hpr_exponent;
  s.normal_offset = o.normal_offset;
  s.attraction_weight = o.attraction_weight;
  s.contraction_weight = o.contraction_weight;
  s.confidence_weight_scales = o.confidence_scales;
  s.maximum_number_of_solved_points = o.solved_points;
  const std::string error = cv::settings_error(s);
  if (error.empty())
    return;
  const std::pair<const char*, const char*> option_of_parameter[] = {
    {"number_of_neighbors", "--neighbors"},
    {"number_of_viewcube_viewpoints", "--viewpoints"},
    {"hpr_radius_exponent", "--hpr-exponent"},
    {"normal_offset", "--normal-offset"},
    {"attraction_weight", "--attraction-weight"},
    {"contraction_weight", "--contraction-weight"},
    {"confidence_weight_scales", "--confidence-scales"},
    {"maximum_number_of_solved_points", "--solved-points"}};
  for (const auto& [parameter, option] : option_of_parameter)
    if (error.rfind(parameter, 0) == 0)
      throw Error(std::string(option) + ": the orienter's " + error);
  throw Error(error);
}

/// Parses argv; throws Error with a one-line message.
inline Options parse_options(int argc, char** argv)
{
  using namespace internal;
  Options o;
  bool given_viewpoints = false, given_neighbors = false, given_mst_neighbors = false;
  bool given_size = false, given_view = false, given_up = false, given_ascii = false;
  bool given_normal_neighbors = false, given_weights = false, given_solved_points = false;
  bool given_mesh_options = false;
  std::vector<std::string> positional;

  for (int i = 1; i < argc; ++i)
  {
    std::string arg = argv[i];
    if (arg == "-h" || arg == "--help")
    {
      o.help = true;
      return o;
    }
    if (arg.size() < 2 || arg[0] != '-')
    {
      positional.push_back(arg);
      continue;
    }
    if (arg == "--")
    {
      for (++i; i < argc; ++i)
        positional.push_back(argv[i]);
      break;
    }
    // --name=value or --name value
    std::string name = arg, value;
    bool inline_value = false;
    const std::size_t eq = arg.find('=');
    if (arg.compare(0, 2, "--") == 0 && eq != std::string::npos)
    {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
      inline_value = true;
    }
    auto flag = [&]() {
      if (inline_value)
        throw Error(name + " takes no value");
    };
    auto next = [&]() -> std::string {
      if (inline_value)
        return value;
      if (i + 1 >= argc)
        throw Error(name + " needs a value");
      return argv[++i];
    };

    if (name == "-o" || name == "--output")
      o.output = next();
    else if (name == "--normals")
    {
      const std::string v = next();
      if (v == "jet")
        o.normals = Normals::jet;
      else if (v == "pca")
        o.normals = Normals::pca;
      else if (v == "input")
        o.normals = Normals::input;
      else
        throw Error("--normals must be jet, pca or input, not '" + v + "'");
    }
    else if (name == "--remove-outliers" || name == "--simplify")
    {
      const double f = parse_double(name, next());
      if (!(f > 0.))
        throw Error(name + " must be positive (a factor of the average spacing)");
      (name == "--simplify" ? o.simplify_factor : o.outlier_factor) = f;
    }
    else if (name == "--normal-neighbors")
    {
      const std::string v = next();
      o.normal_neighbors = v == "auto" ? std::nullopt : std::optional<std::size_t>(parse_count(name, v, 1));
      given_normal_neighbors = true;
    }
    else if (name == "--method")
    {
      const std::string v = next();
      if (v == "contraction-visibility")
        o.method = Method::contraction_visibility;
      else if (v == "mst")
        o.method = Method::mst;
      else if (v == "none")
        o.method = Method::none;
      else
        throw Error("--method must be contraction-visibility, mst or none, not '" + v + "'");
    }
    else if (name == "--neighbors")
    {
      o.neighbors = parse_count(name, next(), 0);
      given_neighbors = true;
    }
    else if (name == "--viewpoints")
    {
      const std::string v = next();
      o.viewpoint_count = parse_count(name, v, 0);
      given_viewpoints = true;
    }
    else if (name == "--viewpoints-file")
      o.viewpoints_file = next();
    else if (name == "--sensor-properties")
      o.sensor_properties = three_fields(name, next(), "three property names X,Y,Z");
    else if (name == "--scan-index-property")
    {
      o.scan_index_property = next();
      if (o.scan_index_property.empty())
        throw Error("--scan-index-property expects the name of a property of INPUT");
    }
    else if (name == "--closed")
    {
      flag();
      o.closed_surfaces = true;
    }
    else if (name == "--hpr-exponent")
    {
      o.hpr_exponent = parse_double(name, next());
      given_weights = true;
    }
    else if (name == "--normal-offset")
    {
      o.normal_offset = parse_double(name, next());
      given_weights = true;
    }
    else if (name == "--attraction-weight")
    {
      o.attraction_weight = parse_double(name, next());
      given_weights = true;
    }
    else if (name == "--confidence-scales")
    {
      const std::string v = next();
      o.confidence_scales.clear();
      std::size_t start = 0;
      for (std::size_t comma = v.find(',');; comma = v.find(',', start))
      {
        o.confidence_scales.push_back(
          parse_double(name, v.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
        if (comma == std::string::npos)
          break;
        start = comma + 1;
      }
      given_weights = true;
    }
    else if (name == "--solved-points")
    {
      const std::string v = next();
      o.solved_points = v == "all" ? (std::numeric_limits<std::size_t>::max)()
                                   : parse_count(name, v, 0, (std::numeric_limits<std::size_t>::max)());
      given_solved_points = true;
    }
    else if (name == "--contraction-weight")
    {
      o.contraction_weight = parse_double(name, next());
    }
    else if (name == "--mst-neighbors")
    {
      o.mst_neighbors = parse_count(name, next(), 2);
      given_mst_neighbors = true;
    }
    else if (name == "--ascii")
    {
      flag();
      o.ascii = true;
      given_ascii = true;
    }
    else if (name == "--confidence")
    {
      flag();
      o.confidence = true;
    }
    else if (name == "--drop-unoriented")
    {
      flag();
      o.drop_unoriented = true;
    }
    else if (name == "--quiet" || name == "-q")
    {
      flag();
      o.quiet = true;
    }
    else if (name == "--reconstruct")
      o.reconstruct = next();
    else if (name == "--mesh-resolution" || name == "--trim")
    {
      const double v = parse_double(name, next());
      if (name == "--trim" ? !(v >= 0.) : !(v > 0.))
        throw Error(name + (name == "--trim" ? " must not be negative" : " must be positive"));
      (name == "--trim" ? o.trim : o.mesh_resolution) = v;
      given_mesh_options = true;
    }
    else if (name == "--render")
      o.render = next();
    else if (name == "--size")
    {
      const std::string v = next();
      const std::size_t x = v.find_first_of("xX");
      if (x == std::string::npos)
        throw Error("--size expects WxH, not '" + v + "'");
      o.width = int(parse_count("--size", v.substr(0, x), 1, 16384));
      o.height = int(parse_count("--size", v.substr(x + 1), 1, 16384));
      given_size = true;
    }
    else if (name == "--view")
    {
      o.view = parse_direction(name, next());
      given_view = true;
    }
    else if (name == "--up")
    {
      o.up = parse_direction(name, next());
      given_up = true;
    }
    else
      throw Error("unknown option '" + arg + "' (see --help)");
  }

  if (positional.empty())
    throw Error("missing INPUT (usage: orient_points INPUT -o OUTPUT [options], see --help)");
  if (positional.size() > 1)
    throw Error("one INPUT expected, got '" + positional[0] + "' and '" + positional[1] + "'");
  o.input = positional[0];
  if (o.output.empty())
    throw Error("missing -o OUTPUT (.ply, .xyz or .pwn)");

  const std::string out_ext = lower_extension(o.output);
  if (out_ext != "ply" && out_ext != "xyz" && out_ext != "pwn")
    throw Error("OUTPUT '" + o.output + "' must end in .ply, .xyz or .pwn");
  if (o.confidence && out_ext != "ply")
    throw Error("--confidence needs a .ply OUTPUT");
  if (given_ascii && out_ext != "ply" && lower_extension(o.reconstruct) != "ply")
    throw Error("--ascii applies to .ply files only");

  if (o.reconstruct.empty() && given_mesh_options)
    throw Error("--mesh-resolution and --trim need --reconstruct");
  if (!o.reconstruct.empty())
  {
    const std::string e = lower_extension(o.reconstruct);
    if (e != "off" && e != "ply" && e != "obj")
      throw Error("MESH '" + o.reconstruct + "' must end in .off, .ply or .obj");
  }
  if (!o.render.empty())
  {
    if (lower_extension(o.render) != "png")
      throw Error("PICTURE '" + o.render + "' must end in .png");
    if (std::size_t(o.width) * std::size_t(o.height) > 64u * 1024u * 1024u)
      throw Error("--size is too large (at most 64 megapixels)");
  }
  else if (given_size || given_view || given_up)
    throw Error("--size, --view and --up need --render");

  if (o.normals == Normals::input && given_normal_neighbors)
    throw Error("--normal-neighbors does not apply to --normals input");
  if (o.normals == Normals::jet && o.normal_neighbors && *o.normal_neighbors < 6)
    throw Error("--normal-neighbors must be at least 6 for jet fitting (a quadric has 6 coefficients)");
  if (o.normals == Normals::pca && o.normal_neighbors && *o.normal_neighbors < 3)
    throw Error("--normal-neighbors must be at least 3 for PCA (a plane needs 3 points)");

  if (given_viewpoints && !o.viewpoints_file.empty())
    throw Error("give either --viewpoints or --viewpoints-file, not both");
  if (!o.scan_index_property.empty() && o.viewpoints_file.empty())
    throw Error("--scan-index-property needs --viewpoints-file, whose lines are the positions it numbers");
  if (!o.scan_index_property.empty() && !o.sensor_properties[0].empty())
    throw Error("give either --sensor-properties or --scan-index-property, not both");
  if (o.closed_surfaces && (!o.viewpoints_file.empty() || !o.sensor_properties[0].empty()))
    throw Error("--closed applies to the cube's viewpoints: with scanner positions no piece is taken for an open "
                "sheet");
  const bool cv_options = given_neighbors || given_viewpoints || !o.viewpoints_file.empty() || given_weights ||
                          o.contraction_weight || given_solved_points || !o.sensor_properties[0].empty() ||
                          !o.scan_index_property.empty() || o.closed_surfaces;
  if (o.method != Method::contraction_visibility)
  {
    if (cv_options)
      throw Error("--neighbors, --viewpoints(-file), --sensor-properties, --scan-index-property, --closed, "
                  "--hpr-exponent, --normal-offset, --solved-points and the weights apply to --method "
                  "contraction-visibility only");
    if (o.confidence)
      throw Error("--confidence needs --method contraction-visibility (the votes come from it)");
  }
  if (o.method != Method::mst && given_mst_neighbors)
    throw Error("--mst-neighbors applies to --method mst only");
  check_orienter_limits(o);
  return o;
}

} // namespace orient_points

#endif // ORIENT_POINTS_OPTIONS_H
