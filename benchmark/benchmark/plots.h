// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The PNG plots of the full run, drawn by gnuplot: accuracy and time against noise, time and
// memory against the number of points.

#ifndef ORIENTATION_BENCHMARK_PLOTS_H
#define ORIENTATION_BENCHMARK_PLOTS_H

#include "measures.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace benchmark {

// Writes data files into the exchange folder and runs gnuplot on them for the figures into dir,
// then removes them; false if gnuplot failed or is missing.
inline bool plot(const Context& context, const std::string& dir, const std::vector<Accuracy_row>& rows,
                 const std::vector<std::string>& noise_models, const std::vector<Scale_row>& scale,
                 const std::string& scale_model)
{
  const std::vector<Method>& all = context.methods;
  const std::string& folder = context.exchange.folder;
  const auto value = [](const Orientation& o, double v) { return o.ok ? v : NAN; };
  // accuracy against noise: one block per model, columns noise %, then each method's outward %
  const std::string noise_dat = folder + "/noise.dat";
  {
    std::ofstream d(noise_dat);
    for (const std::string& m : noise_models)
    {
      d << "\"" << m << "\"\n";
      for (const std::string level : {"clean", "noise 0.5%", "noise 1%", "noise 3%"})
        for (const auto& r : rows)
          if (r.model == m && r.defect == level && r.estimator == "PCA")
          {
            d << (level == "clean" ? 0. : std::atof(level.c_str() + 6));
            for (const Orientation& o : r.results)
              d << ' ' << value(o, 100. * o.outward);
            d << '\n';
          }
      d << "\n\n";
    }
  }
  // time against noise: columns noise %, each method's mean seconds over the models, then ours before
  const std::string time_dat = folder + "/time_noise.dat";
  {
    std::ofstream d(time_dat);
    for (const std::string level : {"clean", "noise 0.5%", "noise 1%", "noise 3%"})
    {
      std::vector<double> sum(all.size() + 1, 0.);
      std::vector<std::size_t> count(all.size() + 1, 0);
      for (const auto& r : rows)
        if (r.defect == level && r.estimator == "PCA")
          for (std::size_t m = 0; m <= all.size(); ++m)
          {
            const Orientation& o = m < all.size() ? r.results[m] : r.before;
            if (o.ok)
            {
              sum[m] += o.seconds;
              ++count[m];
            }
          }
      d << (level == "clean" ? 0. : std::atof(level.c_str() + 6));
      for (std::size_t m = 0; m <= all.size(); ++m)
        d << ' ' << (count[m] ? sum[m] / double(count[m]) : NAN);
      d << '\n';
    }
  }
  // cost against size: columns n, each method's seconds, each method's MB
  const std::string scale_dat = folder + "/scale.dat";
  {
    std::ofstream d(scale_dat);
    for (const auto& r : scale)
    {
      d << r.n;
      for (const Orientation& o : r.results)
        d << ' ' << value(o, o.seconds);
      for (const Orientation& o : r.results)
        d << ' ' << value(o, o.memory_mb);
      d << '\n';
    }
  }
  const std::size_t methods = all.size();
  // gnuplot plot command: one line per method, its column first_column + method index
  const auto lines = [&](std::size_t first_column) {
    std::string p = "plot '" + scale_dat + "'";
    for (std::size_t m = 0; m < methods; ++m)
      p += (m == 0 ? "" : ", ''") + std::string(" using 1:") + std::to_string(first_column + m) +
           " with linespoints title '" + all[m].title + "'";
    return p + "\n";
  };
  const std::string script = folder + "/plots.gp";
  {
    std::ofstream g(script);
    g << "set terminal pngcairo size " << 600 * methods << ",500 font ',10' noenhanced\n"
      << "set output '" << dir << "/benchmark_accuracy_noise.png'\n"
      << "set multiplot layout 1," << methods
      << " title 'Share of outward normals against noise (PCA normals, k = 18)'\n"
      << "set xlabel 'noise: displacement in % of the bounding-box diagonal'\nset ylabel 'outward %'\n"
      << "set yrange [0:100]\nset xrange [-0.1:3.1]\nset grid\nset key bottom left\n";
    for (std::size_t m = 0; m < methods; ++m)
      g << "set title '" << all[m].title << "'\n"
        << "plot for [i=0:" << noise_models.size() - 1 << "] '" << noise_dat << "' index i using 1:" << 2 + m
        << " with linespoints title columnheader(1)\n";
    g << "unset multiplot\n"
      << "set terminal pngcairo size 800,500 font ',10' noenhanced\n"
      << "set output '" << dir << "/benchmark_time_noise.png'\n"
      << "set title 'Orientation time against noise: mean over " << noise_models.size()
      << " models, PCA normals (k = 18)'\n"
      << "set xlabel 'noise: displacement in % of the bounding-box diagonal'\nset ylabel 'seconds'\n"
      << "set logscale y\nset yrange [*:*]\nset xrange [-0.1:3.1]\nset grid\nset key top left\n"
      << "plot '" << time_dat << "'";
    for (std::size_t m = 0; m <= methods; ++m)
      g << (m == 0 ? "" : ", ''") << " using 1:" << 2 + m << " with linespoints title '"
        << (m < methods ? all[m].title : before_method.title) << "'";
    g << "\nunset logscale y\n"
      << "set terminal pngcairo size 1200,500 font ',10' noenhanced\n"
      << "set output '" << dir << "/benchmark_scale.png'\n"
      << "set multiplot layout 1,2 title 'Cost against size (" << scale_model << ", PCA normals)'\n"
      << "set logscale xy\nset xrange [*:*]\nset yrange [*:*]\nset grid\nset key top left\nset xlabel 'points'\n"
      << "set title 'orientation time'\nset ylabel 'seconds'\n"
      << lines(2) << "set title 'peak memory (extra resident set)'\nset ylabel 'MB'\n"
      << lines(2 + methods) << "unset multiplot\n";
  }
  const bool ok = std::system(("gnuplot '" + script + "'").c_str()) == 0;
  for (const std::string& file : {noise_dat, scale_dat, time_dat, script})
    std::remove(file.c_str());
  return ok;
}

} // namespace benchmark

#endif // ORIENTATION_BENCHMARK_PLOTS_H
