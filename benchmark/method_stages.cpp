// SPDX-License-Identifier: GPL-3.0-or-later
// Writes the intermediate results of orient_by_contraction_visibility, stage
// by stage, as point files for the manual's figures (the paper's Fig. 2), and
// prints the share of outward normals at each stage.
//
// Usage: method_stages MESH POINTS NOISE OUTPUT_FOLDER
//   MESH a mesh of CGAL's data (meshes/MESH.off), sampled with its face
//   normals as truth; NOISE as a fraction of the bounding-box diagonal.
// Writes OUTPUT_FOLDER/stage_<name>.pwn ("x y z nx ny nz", normalized frame).

#include "ground_truth.h"

#include <CGAL/orient_by_contraction_visibility.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#ifndef CGAL_DATA_DIR
#define CGAL_DATA_DIR ""
#endif

int main(int argc, char** argv)
{
  if (argc != 5)
  {
    std::fprintf(stderr, "usage: method_stages MESH POINTS NOISE OUTPUT_FOLDER\n");
    return 2;
  }
  ground_truth::Mesh mesh;
  if (!ground_truth::load_mesh(std::string(CGAL_DATA_DIR) + "/meshes/" + argv[1] + ".off", mesh))
  {
    std::fprintf(stderr, "method_stages: cannot read mesh %s\n", argv[1]);
    return 1;
  }
  ground_truth::Sample s = ground_truth::sample_mesh(mesh, std::size_t(std::atol(argv[2])), 7);
  if (std::atof(argv[3]) > 0.)
    ground_truth::add_fixed_distance_noise(s, std::atof(argv[3]), 11);
  const std::string folder = argv[4];

  typedef std::pair<ground_truth::Point_3, ground_truth::Vector_3> Point_with_normal;
  std::vector<Point_with_normal> points;
  const std::vector<ground_truth::Vector_3> unoriented = ground_truth::pca_normals(s.points, 18);
  for (std::size_t i = 0; i < s.points.size(); ++i)
    points.emplace_back(s.points[i], unoriented[i]);

  bool written = true;
  // Sampled meshes have no duplicates and no bad points: stage i is point i.
  const auto write_stage = [&](const char* stage, const std::vector<ground_truth::Point_3>& where,
                               const std::vector<ground_truth::Vector_3>& normals) {
    std::string name = stage;
    for (char& c : name)
      if (c == ' ')
        c = '_';
    std::ofstream out(folder + "/stage_" + name + ".pwn");
    out.precision(9);
    for (std::size_t i = 0; i < where.size(); ++i)
      out << where[i] << ' ' << normals[i] << '\n';
    written = written && bool(out);
    std::printf("%-16s %6.2f %% outward\n", stage, 100. * ground_truth::outward_share(normals, s.true_normals));
  };
  CGAL::orient_by_contraction_visibility(
    points, CGAL::parameters::orientation_parameters()
              .point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
              .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>())
              .stage_observer(CGAL::Orient_by_contraction_visibility::internal::Stage_observer(write_stage)));
  if (!written)
  {
    std::fprintf(stderr, "method_stages: cannot write into %s\n", folder.c_str());
    return 1;
  }
  return 0;
}
