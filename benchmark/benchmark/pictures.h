// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Pictures of a few cases: the unoriented normals and each method's oriented ones (the very
// normals scored in the tables), written as PLY files into BENCHMARK_CASES_DIR and rendered by
// ORIENT_POINTS (`--normals input --method none --render`) into OUTPUT/images.

#ifndef ORIENTATION_BENCHMARK_PICTURES_H
#define ORIENTATION_BENCHMARK_PICTURES_H

#include "cases.h"
#include "measures.h"
#include "tables.h"

#include <CGAL/IO/write_ply_points.h>
#include <CGAL/property_map.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#ifndef BENCHMARK_CASES_DIR
#define BENCHMARK_CASES_DIR "benchmark_cases"
#endif
#ifndef ORIENT_POINTS
#define ORIENT_POINTS "orient_points"
#endif

namespace benchmark {

// "blade noise 1%" -> "blade_noise_1": a case name as a file name.
inline std::string file_name(const std::string& name)
{
  std::string f;
  for (const char ch : name)
    if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '.')
      f += ch;
    else if (!f.empty() && f.back() != '_')
      f += '_';
  while (!f.empty() && f.back() == '_')
    f.pop_back();
  return f;
}

// Writes points with normals as binary PLY, for orient_points.
inline bool write_ply(const std::string& path, const std::vector<Point_3>& points,
                      const std::vector<Vector_3>& normals)
{
  using Pwn = std::pair<Point_3, Vector_3>;
  std::vector<Pwn> pwn(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    pwn[i] = Pwn(points[i], normals[i]);
  return CGAL::IO::write_PLY(path, pwn,
                             CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Pwn>())
                               .normal_map(CGAL::Second_of_pair_property_map<Pwn>()));
}

// Pictures of case c: its unoriented normals and each method's oriented ones, the very normals
// scored in row. They are written as PLY files into BENCHMARK_CASES_DIR (to render them again)
// and rendered by orient_points into output_dir/images/benchmark_<case>_<method><view>.png.
// Returns their Markdown, links relative to output_dir; ok becomes false if a picture failed.
inline std::string render_case(const Context& context, const Case& c, const Picture_case& how,
                               const Accuracy_row& row, const std::vector<Vector_3>& input,
                               const std::string& output_dir, bool& ok)
{
  struct Picture
  {
    std::string name, caption;
    const std::vector<Vector_3>* normals; // nullptr: the method failed, nothing to draw
  };
  std::vector<Picture> pictures = {
    {"unoriented", "unoriented " + row.estimator + " normals: " + fixed(100. * row.input_outward, 2) + " % outward",
     &input}};
  for (std::size_t m = 0; m < context.methods.size(); ++m)
  {
    const Orientation& o = row.results[m];
    const Method& method = context.methods[m];
    pictures.push_back({method.task,
                        method.title + ": " +
                          (o.ok ? fixed(100. * o.outward, 2) + " % outward" + unoriented_note(o)
                                : "failed (" + short_error(o.error) + ")"),
                        o.ok ? &o.normals : nullptr});
  }
  const std::string stem = "benchmark_" + file_name(c.name()), rendered = context.exchange.folder + "/rendered.ply";
  std::string images = "|", alignment = "|", captions = "|";
  for (const Picture& p : pictures)
  {
    const std::string ply = std::string(BENCHMARK_CASES_DIR) + "/" + stem + "_" + p.name + ".ply";
    std::string cell;
    if (p.normals && !write_ply(ply, c.sample.points, *p.normals))
    {
      std::cerr << "orientation_benchmark: error: cannot write " << ply << std::endl;
      ok = false;
    }
    else if (p.normals)
    {
      for (const auto& [suffix, direction] : how.views)
      {
        const std::string png = "images/" + stem + "_" + p.name + suffix + ".png";
        const std::string command = "'" ORIENT_POINTS "' '" + ply + "' -o '" + rendered +
                                    "' --normals input --method none --quiet --size " + how.size +
                                    (direction.empty() ? "" : " --view " + direction) + " --render '" + output_dir +
                                    "/" + png + "'";
        if (std::system(command.c_str()) == 0)
        {
          cell += " ![" + c.name() + ", " + p.name + suffix + "](" + png + ")";
        }
        else
        {
          std::cerr << "orientation_benchmark: error: cannot render " << ply << " into " << output_dir << "/" << png
                    << std::endl;
          ok = false;
        }
        std::remove(rendered.c_str());
      }
    }
    images += cell + " |";
    alignment += ":---:|";
    captions += " " + p.caption + " |";
  }
  return "**" + c.name() + "** (" + row.estimator + " normals, " + std::to_string(row.n) + " points)\n\n" + images +
         "\n" + alignment + "\n" + captions + "\n";
}

} // namespace benchmark

#endif // ORIENTATION_BENCHMARK_PICTURES_H
