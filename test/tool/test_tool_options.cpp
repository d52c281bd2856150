// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Unit test of orient_points' command line (examples/orient_points/options.h):
// each row of arguments either fails with the expected error text or gives
// the expected options. The process-level cases (exit status, the one error
// line, nothing written) are in examples/orient_points_error_tests.cmake.

#include "orient_points/options.h"

#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace op = orient_points;

/// Parses `arguments` as the tool's argv (after the program's name).
op::Options parse(const std::vector<std::string>& arguments)
{
  std::vector<std::string> storage{"orient_points"};
  storage.insert(storage.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& a : storage)
    argv.push_back(a.data());
  return op::parse_options(int(argv.size()), argv.data());
}

/// Splits on spaces, as the shell would the rows below.
std::vector<std::string> words(const std::string& text)
{
  std::istringstream is(text);
  std::vector<std::string> result;
  for (std::string w; is >> w;)
    result.push_back(w);
  return result;
}

// ---- arguments that fail -----------------------------------------------

struct Error_row
{
  const char* name;
  const char* arguments;
  const char* expected; // part of the error text
};

// The input and every target, then the options, as most of the tool's process-level error cases gave them.
const std::string input_and_targets = "sphere.xyz -o out.ply --reconstruct mesh.off --render picture.png ";

const Error_row error_rows[] = {
  {"no_arguments", "", "missing INPUT"},
  {"missing_output", "sphere.xyz --reconstruct mesh.off", "missing -o OUTPUT"},
  {"two_inputs", "sphere.xyz sphere.xyz -o out.ply --reconstruct mesh.off --render picture.png",
   "one INPUT expected"},
  {"output_extension", "sphere.xyz -o out.txt --render picture.png", "must end in .ply, .xyz or .pwn"},
  {"mesh_extension", "sphere.xyz -o out.ply --reconstruct mesh.stl --render picture.png",
   "must end in .off, .ply or .obj"},
  {"picture_extension", "sphere.xyz -o out.ply --reconstruct mesh.off --render picture.jpg", "must end in .png"},
  {"confidence_xyz", "sphere.xyz -o out.xyz --confidence --render picture.png", "--confidence needs a .ply OUTPUT"},
  {"size_without_render", "sphere.xyz -o out.ply --size 100x100", "need --render"},
  {"trim_without_reconstruct", "sphere.xyz -o out.ply --trim 2", "--mesh-resolution and --trim need --reconstruct"},
};

// Options after the input and every target.
const Error_row option_error_rows[] = {
  {"unknown_option", "--frobnicate", "unknown option '--frobnicate'"},
  {"missing_value", "--neighbors", "--neighbors needs a value"},
  {"neighbors_zero", "--neighbors 0", "--neighbors: the orienter's number_of_neighbors must be at least 1"},
  {"neighbors_text", "--neighbors ten", "--neighbors expects a whole number"},
  {"neighbors_negative", "--neighbors -3", "--neighbors expects a whole number"},
  {"remove_outliers_zero", "--remove-outliers 0", "--remove-outliers must be positive"},
  {"simplify_text", "--simplify fine", "--simplify expects a number"},
  {"normal_neighbors_small", "--normal-neighbors 4", "at least 6 for jet"},
  {"normal_neighbors_text", "--normal-neighbors many", "--normal-neighbors expects a whole number, not 'many'"},
  {"normal_offset_negative", "--normal-offset -0.25",
   "--normal-offset: the orienter's normal_offset must be zero or positive"},
  {"normal_offset_text", "--normal-offset quarter", "--normal-offset expects a number"},
  {"normal_offset_huge", "--normal-offset 1e300",
   "--normal-offset: the orienter's normal_offset must be zero or positive, at most 1e50"},
  {"attraction_negative", "--attraction-weight -2",
   "--attraction-weight: the orienter's attraction_weight must be positive"},
  {"attraction_zero", "--attraction-weight 0",
   "--attraction-weight: the orienter's attraction_weight must be positive"},
  {"contraction_negative", "--contraction-weight -0.5",
   "--contraction-weight: the orienter's contraction_weight must be positive"},
  {"contraction_text", "--contraction-weight 0.5x", "--contraction-weight expects a number"},
  {"hpr_nan", "--hpr-exponent nan", "--hpr-exponent expects a number"},
  {"hpr_negative", "--hpr-exponent -1", "--hpr-exponent: the orienter's hpr_radius_exponent must be positive"},
  {"hpr_zero", "--hpr-exponent 0", "--hpr-exponent: the orienter's hpr_radius_exponent must be positive"},
  {"hpr_huge", "--hpr-exponent 400",
   "--hpr-exponent: the orienter's hpr_radius_exponent must be positive, at most 100"},
  {"confidence_scales_zero", "--confidence-scales 1,0",
   "--confidence-scales: the orienter's confidence_weight_scales must be positive"},
  {"solved_points_zero", "--solved-points 0",
   "--solved-points: the orienter's maximum_number_of_solved_points must be at least 1"},
  {"solved_points_text", "--solved-points some", "--solved-points expects a whole number"},
  {"viewpoints_7", "--viewpoints 7",
   "--viewpoints: the orienter's number_of_viewcube_viewpoints must be 6, 14 or 26"},
  {"viewpoints_both", "--viewpoints 6 --viewpoints-file views.xyz", "not both"},
  {"sensor_properties_two", "--sensor-properties sx,sy",
   "--sensor-properties expects three property names X,Y,Z, not 'sx,sy'"},
  {"sensor_properties_four", "--sensor-properties sx,sy,sz,sw",
   "--sensor-properties expects three property names X,Y,Z, not 'sx,sy,sz,sw'"},
  {"sensor_properties_empty_name", "--sensor-properties sx,,sz",
   "--sensor-properties expects three property names X,Y,Z, not 'sx,,sz'"},
  {"sensor_properties_with_mst", "--method mst --sensor-properties sx,sy,sz",
   "apply to --method contraction-visibility only"},
  {"scan_index_empty", "--viewpoints-file views.xyz --scan-index-property=",
   "--scan-index-property expects the name of a property of INPUT"},
  {"scan_index_without_positions", "--scan-index-property scan", "--scan-index-property needs --viewpoints-file"},
  {"scan_index_with_sensors", "--viewpoints-file views.xyz --scan-index-property scan --sensor-properties sx,sy,sz",
   "give either --sensor-properties or --scan-index-property, not both"},
  {"scan_index_with_mst", "--method mst --viewpoints-file views.xyz --scan-index-property scan",
   "apply to --method contraction-visibility only"},
  {"closed_with_scanners", "--closed --viewpoints-file views.xyz", "--closed applies to the cube's viewpoints"},
  {"closed_with_sensors", "--closed --sensor-properties sx,sy,sz", "--closed applies to the cube's viewpoints"},
  {"closed_with_mst", "--method mst --closed", "apply to --method contraction-visibility only"},
  {"closed_with_a_value", "--closed=yes", "--closed takes no value"},
  {"normals_unknown", "--normals magic", "--normals must be jet, pca or input"},
  {"method_unknown", "--method magic", "--method must be"},
  {"mst_option_with_cv", "--mst-neighbors 12", "--mst-neighbors applies to --method mst only"},
  {"cv_option_with_mst", "--method mst --viewpoints 6", "apply to --method contraction-visibility only"},
  {"confidence_mst", "--method mst --confidence", "--confidence needs --method contraction-visibility"},
  {"size_zero", "--size 0x100", "--size must be between 1"},
  {"size_text", "--size big", "--size expects WxH"},
  {"view_zero", "--view 0,0,0", "--view must not be the zero vector"},
  {"trim_negative", "--trim -1", "--trim must not be negative"},
  {"mesh_resolution_zero", "--mesh-resolution 0", "--mesh-resolution must be positive"},
};

/// The error text of parsing `arguments`, or a note that it parsed.
std::string error_text(const std::string& arguments)
{
  try
  {
    parse(words(arguments));
    return "(no error)";
  }
  catch (const op::Error& e)
  {
    return e.what();
  }
}

void expect_error(const Error_row& row, const std::string& arguments)
{
  const std::string text = error_text(arguments);
  EXPECT_NE(text.find(row.expected), std::string::npos)
    << "arguments: " << arguments << "\nexpected: " << row.expected << "\ngot: " << text;
  EXPECT_EQ(text.find('\n'), std::string::npos) << "not one line: " << text;
}

struct Parse_error : testing::TestWithParam<Error_row>
{};

TEST_P(Parse_error, names_the_mistake) { expect_error(GetParam(), GetParam().arguments); }

struct Option_error : testing::TestWithParam<Error_row>
{};

TEST_P(Option_error, names_the_mistake) { expect_error(GetParam(), input_and_targets + GetParam().arguments); }

std::string row_name(const testing::TestParamInfo<Error_row>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Rows, Parse_error, testing::ValuesIn(error_rows), row_name);
INSTANTIATE_TEST_SUITE_P(Rows, Option_error, testing::ValuesIn(option_error_rows), row_name);

// ---- arguments that parse ------------------------------------------------

/// Every field of `o`, one "name=value" line each, so that a difference names the field.
std::string describe(const op::Options& o)
{
  std::ostringstream os;
  os.precision(17);
  const auto optional_number = [](const std::optional<double>& v) {
    std::ostringstream s;
    s.precision(17);
    if (v)
      s << *v;
    else
      s << "unset";
    return s.str();
  };
  const auto direction = [](const std::optional<std::array<double, 3>>& d) {
    std::ostringstream s;
    if (d)
      s << (*d)[0] << "," << (*d)[1] << "," << (*d)[2];
    else
      s << "unset";
    return s.str();
  };
  os << "input=" << o.input << "\noutput=" << o.output << "\noutlier_factor=" << optional_number(o.outlier_factor)
     << "\nsimplify_factor=" << optional_number(o.simplify_factor) << "\nnormals=" << int(o.normals)
     << "\nnormal_neighbors=" << (o.normal_neighbors ? std::to_string(*o.normal_neighbors) : "auto")
     << "\nmethod=" << int(o.method) << "\nneighbors=" << o.neighbors << "\nviewpoint_count=" << o.viewpoint_count
     << "\nviewpoints_file=" << o.viewpoints_file << "\nsensor_properties=" << o.sensor_properties[0] << ";"
     << o.sensor_properties[1] << ";" << o.sensor_properties[2] << "\nscan_index_property=" << o.scan_index_property
     << "\nclosed_surfaces=" << o.closed_surfaces << "\nhpr_exponent=" << o.hpr_exponent
     << "\nattraction_weight=" << o.attraction_weight
     << "\ncontraction_weight=" << optional_number(o.contraction_weight) << "\nconfidence_scales=";
  for (double a : o.confidence_scales)
    os << a << ";";
  os << "\nsolved_points=" << o.solved_points << "\nmst_neighbors=" << o.mst_neighbors << "\nascii=" << o.ascii
     << "\nconfidence=" << o.confidence << "\ndrop_unoriented=" << o.drop_unoriented
     << "\nreconstruct=" << o.reconstruct << "\nmesh_resolution=" << o.mesh_resolution << "\ntrim=" << o.trim
     << "\nrender=" << o.render << "\nwidth=" << o.width << "\nheight=" << o.height << "\nview=" << direction(o.view)
     << "\nup=" << direction(o.up) << "\nquiet=" << o.quiet << "\nhelp=" << o.help << "\n";
  return os.str();
}

struct Parsed_row
{
  const char* name;
  const char* arguments;
  std::function<void(op::Options&)> expected; // the changes to the defaults, with INPUT in.xyz, OUTPUT out.ply
};

const Parsed_row parsed_rows[] = {
  {"defaults", "in.xyz -o out.ply", [](op::Options&) {}},
  {"output_first_long_name", "--output out.ply in.xyz", [](op::Options&) {}},
  {"inline_values", "in.xyz --output=out.ply --neighbors=12 --method=contraction-visibility",
   [](op::Options& o) { o.neighbors = 12; }},
  {"input_after_double_dash", "-o out.ply -- -in.xyz", [](op::Options& o) { o.input = "-in.xyz"; }},
  {"flags", "in.xyz -o out.ply --ascii --confidence --drop-unoriented -q",
   [](op::Options& o) { o.ascii = o.confidence = o.drop_unoriented = o.quiet = true; }},
  {"thinning", "in.xyz -o out.ply --remove-outliers 2 --simplify 0.5",
   [](op::Options& o) {
     o.outlier_factor = 2.;
     o.simplify_factor = 0.5;
   }},
  {"normals_pca", "in.xyz -o out.ply --normals pca --normal-neighbors 3",
   [](op::Options& o) {
     o.normals = op::Normals::pca;
     o.normal_neighbors = 3;
   }},
  {"normal_neighbors", "in.xyz -o out.ply --normal-neighbors 24", [](op::Options& o) { o.normal_neighbors = 24; }},
  // auto is the default: given or not, the same options.
  {"normal_neighbors_auto", "in.xyz -o out.ply --normal-neighbors 24 --normal-neighbors auto", [](op::Options&) {}},
  {"normals_input", "in.xyz -o out.ply --normals input", [](op::Options& o) { o.normals = op::Normals::input; }},
  {"orienter_parameters",
   "in.xyz -o out.ply --neighbors 1 --viewpoints 26 --hpr-exponent 2 --attraction-weight 3 --contraction-weight 0.5 "
   "--confidence-scales 0.5,2 --solved-points 800 --normal-offset 0.5",
   [](op::Options& o) {
     o.neighbors = 1; // the library's lower limit, the tool's too
     o.viewpoint_count = 26;
     o.hpr_exponent = 2.;
     o.normal_offset = 0.5;
     o.attraction_weight = 3.;
     o.contraction_weight = 0.5;
     o.confidence_scales = {0.5, 2.};
     o.solved_points = 800;
   }},
  {"closed", "in.xyz -o out.ply --closed", [](op::Options& o) { o.closed_surfaces = true; }},
  {"solved_points_all", "in.xyz -o out.ply --solved-points all",
   [](op::Options& o) { o.solved_points = (std::numeric_limits<std::size_t>::max)(); }},
  {"viewpoints_file", "in.xyz -o out.ply --viewpoints-file views.xyz",
   [](op::Options& o) { o.viewpoints_file = "views.xyz"; }},
  {"sensor_properties", "in.xyz -o out.ply --sensor-properties scanner_x,scanner_y,scanner_z",
   [](op::Options& o) {
     o.sensor_properties = {{"scanner_x", "scanner_y", "scanner_z"}};
   }},
  {"scan_index_property", "in.ply -o out.ply --viewpoints-file views.xyz --scan-index-property scan",
   [](op::Options& o) {
     o.input = "in.ply";
     o.viewpoints_file = "views.xyz";
     o.scan_index_property = "scan";
   }},
  {"method_mst", "in.xyz -o out.ply --method mst --mst-neighbors 2",
   [](op::Options& o) {
     o.method = op::Method::mst;
     o.mst_neighbors = 2;
   }},
  {"method_none", "in.xyz -o out.ply --method none", [](op::Options& o) { o.method = op::Method::none; }},
  {"reconstruct", "in.xyz -o out.ply --reconstruct mesh.OBJ --mesh-resolution 0.3 --trim 0",
   [](op::Options& o) {
     o.reconstruct = "mesh.OBJ";
     o.mesh_resolution = 0.3;
     o.trim = 0.;
   }},
  {"ascii_for_a_ply_mesh_only", "in.xyz -o out.xyz --ascii --reconstruct mesh.ply",
   [](op::Options& o) {
     o.output = "out.xyz";
     o.ascii = true;
     o.reconstruct = "mesh.ply";
   }},
  {"render", "in.xyz -o out.ply --render picture.png --size 640X480 --view 0,-1,0.2 --up 1,0,0",
   [](op::Options& o) {
     o.render = "picture.png";
     o.width = 640;
     o.height = 480;
     o.view = std::array<double, 3>{{0., -1., 0.2}};
     o.up = std::array<double, 3>{{1., 0., 0.}};
   }},
  // --help wins over everything after it, even what would be an error.
  {"help", "-o out.ply --help --frobnicate",
   [](op::Options& o) {
     o.input.clear();
     o.help = true;
   }},
};

struct Parsed : testing::TestWithParam<Parsed_row>
{};

TEST_P(Parsed, gives_the_options)
{
  op::Options expected;
  expected.input = "in.xyz";
  expected.output = "out.ply";
  GetParam().expected(expected);
  EXPECT_EQ(describe(parse(words(GetParam().arguments))), describe(expected))
    << "arguments: " << GetParam().arguments;
}

INSTANTIATE_TEST_SUITE_P(Rows, Parsed, testing::ValuesIn(parsed_rows),
                         [](const testing::TestParamInfo<Parsed_row>& info) {
                           return std::string(info.param.name);
                         });

} // namespace
