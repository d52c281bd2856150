// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// What the benchmark runs on: the models (CGAL's meshes and a thin plate), the damaged samples
// of them (the cases), which cases are reconstructed and pictured, and the sizes of the scale
// test, for the quick run and for the full one.

#ifndef ORIENTATION_BENCHMARK_CASES_H
#define ORIENTATION_BENCHMARK_CASES_H

#include "child_process.h"

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/helpers.h>

#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace benchmark {

namespace PMP = CGAL::Polygon_mesh_processing;

// A mesh with its name and a few facts.
struct Model
{
  std::string name;
  Mesh mesh;
  bool closed = false;
  std::size_t components = 0;
};

// Thin closed box 1 x 1 x thickness: two parallel sheets close together.
inline Mesh make_plate(double thickness)
{
  Mesh m;
  const double t = thickness;
  CGAL::make_hexahedron(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1, 1, 0), Point_3(0, 1, 0), Point_3(0, 1, t),
                        Point_3(0, 0, t), Point_3(1, 0, t), Point_3(1, 1, t), m);
  PMP::triangulate_faces(m);
  return m;
}

// Loads a model of the data folder (or builds "plate"); makes closed meshes outward oriented.
inline bool load_model(const std::string& data, const std::string& name, Model& model)
{
  model.name = name;
  if (name == "plate")
    model.mesh = make_plate(0.02);
  else if (!gt::load_mesh(data + "/meshes/" + name + ".off", model.mesh))
    return false;
  model.closed = CGAL::is_closed(model.mesh);
  if (model.closed && !PMP::is_outward_oriented(model.mesh))
  {
    std::cerr << "note: " << name << " is inward oriented; reversing it" << std::endl;
    PMP::reverse_face_orientations(model.mesh);
  }
  auto fcc = model.mesh.add_property_map<Mesh::Face_index, std::size_t>("f:cc").first;
  model.components = PMP::connected_components(model.mesh, fcc);
  model.mesh.remove_property_map(fcc);
  return true;
}

// One benchmark input: a damaged sample of a model.
struct Case
{
  std::string model, defect;
  const Model* source = nullptr;
  gt::Sample sample;
  std::string name() const { return model + " " + defect; }
};

// Samples model with n points and applies defect ("clean", "noise X%", "non-uniform", "holes", "sparse").
inline Case make_case(const Model& model, const std::string& defect, std::size_t n, unsigned seed)
{
  Case c;
  c.model = model.name;
  c.defect = defect;
  c.source = &model;
  const std::size_t sparse_n = 3000;
  c.sample = gt::sample_mesh(model.mesh, defect == "sparse" ? sparse_n : n, seed);
  if (defect.compare(0, 6, "noise ") == 0)
    gt::add_fixed_distance_noise(c.sample, std::atof(defect.c_str() + 6) / 100., seed + 1);
  else if (defect == "non-uniform")
    gt::make_nonuniform(c.sample, seed + 1);
  else if (defect == "holes")
    gt::cut_holes(c.sample, 8, 0.04, seed + 1);
  return c;
}

// A case to picture: orient_points' --size, and a picture per view: file name suffix and --view
// direction ("": orient_points' automatic view).
struct Picture_case
{
  std::string name, size;
  std::vector<std::pair<std::string, std::string>> views;
};

// The names of everything a run measures.
struct Case_lists
{
  std::vector<std::string> models;
  std::vector<std::string> defects;    // of the summary, in its order
  std::size_t points = 0;              // of every case but the sparse ones
  std::vector<std::string> estimators; // of the unoriented normals
  std::vector<std::string> poisson_cases;
  std::vector<Picture_case> picture_cases;
  std::string scale_model;
  std::vector<std::size_t> sizes; // of the scale test
};

inline Case_lists case_lists(bool quick, bool large)
{
  Case_lists l;
  // Models: closed and open, thin parts (blade), several components (blobby_3cc), nearby sheets (plate).
  l.models = quick ? std::vector<std::string>{"bunny00", "blade", "man", "blobby_3cc", "plate"}
                   : std::vector<std::string>{"bunny00", "armadillo", "blade",      "man",  "lion",
                                              "dino",    "elephant",  "blobby_3cc", "plate"};
  l.defects = {"clean", "noise 0.5%", "noise 1%", "noise 3%", "non-uniform", "holes", "sparse"};
  l.points = quick ? 30000 : 50000;
  l.estimators = quick ? std::vector<std::string>{"PCA"} : std::vector<std::string>{"PCA", "jet"};
  if (quick)
    l.poisson_cases = {"bunny00 clean", "blade noise 1%"};
  else
    for (const std::string& name : l.models)
      for (const char* d : {"clean", "noise 1%"})
        l.poisson_cases.push_back(name + " " + d);
  // Every method right; MST right on one side of the thin blade only (seen from behind), and the
  // blade under noise. The blade, long along y and thin along z, is shown from both sides.
  const std::vector<std::pair<std::string, std::string>> both_sides = {{"_front", "0.3,0,1"},
                                                                       {"_back", "-0.3,0,-1"}};
  l.picture_cases = {{"bunny00 clean", "400x400", {{"", ""}}},
                     {"blade clean", "120x500", both_sides},
                     {"blade noise 1%", "120x500", both_sides}};
  l.scale_model = "armadillo";
  l.sizes = quick ? std::vector<std::size_t>{10000, 100000} : std::vector<std::size_t>{10000, 100000, 1000000};
  if (large)
    l.sizes.push_back(10000000);
  return l;
}

// The cases of lists on models: every defect of every model, or for the quick run two defects of
// every model and three more of the bunny. Each model has its own seeds.
inline std::vector<Case> make_cases(const Case_lists& lists, const std::map<std::string, Model>& models, bool quick)
{
  std::vector<Case> cases;
  unsigned seed = 1;
  for (const std::string& name : lists.models)
  {
    seed += 10;
    const Model& model = models.at(name);
    if (quick)
    {
      for (const char* d : {"clean", "noise 1%"})
        cases.push_back(make_case(model, d, lists.points, seed));
      if (name == "bunny00")
        for (const char* d : {"non-uniform", "holes", "sparse"})
          cases.push_back(make_case(model, d, lists.points, seed));
    }
    else
    {
      for (const std::string& d : lists.defects)
        cases.push_back(make_case(model, d, lists.points, seed));
    }
  }
  return cases;
}

} // namespace benchmark

#endif // ORIENTATION_BENCHMARK_CASES_H
