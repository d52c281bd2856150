// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The two runs of the benchmark: accuracy (every method on every case, with Poisson
// reconstructions and pictures of a few) and scale (time and memory against the number of
// points), with their progress on stderr.

#ifndef ORIENTATION_BENCHMARK_RUNS_H
#define ORIENTATION_BENCHMARK_RUNS_H

#include "cases.h"
#include "measures.h"
#include "pictures.h"
#include "tables.h"

#include <CGAL/Real_timer.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace benchmark {

// What the accuracy run gives the report.
struct Accuracy_results
{
  std::vector<Accuracy_row> rows;
  std::vector<Poisson_row> poisson;
  std::string pictures_md; // the Markdown of the pictures
  bool pictures_ok = true; // false if a picture failed
};

// The time ratio of the row's scored MST and ours, then, from paired_timing_from points, of
// timing_pairs - 1 more pairs run for their time alone.
inline void add_time_ratios(Context& context, const gt::Sample& sample, const std::vector<Vector_3>& normals,
                            Accuracy_row& row)
{
  const Method &mst = context.methods[mst_index], &ours = context.methods[ours_index];
  const auto add = [&](const Orientation& m, const Orientation& o) {
    if (m.ok && o.ok && m.seconds > 0.)
      row.time_ratios.push_back(o.seconds / m.seconds);
    return m.ok && o.ok;
  };
  if (!add(row.results[mst_index], row.results[ours_index]) || row.n < paired_timing_from)
    return;
  for (std::size_t pair = 1; pair < timing_pairs; ++pair)
  {
    const Orientation m = orient(context.exchange, mst, sample, normals, mst.accuracy_timeout);
    if (!add(m, orient(context.exchange, ours, sample, normals, ours.accuracy_timeout)))
      return;
  }
}

// Scores every method on every case with every estimator of lists. With the first estimator,
// reconstructs the cases named in lists.poisson_cases and, unless output_dir is empty, renders
// those named in lists.picture_cases into it.
inline Accuracy_results run_accuracy(Context& context, const std::vector<Case>& cases, const Case_lists& lists,
                                     const std::string& output_dir)
{
  const std::vector<Method>& methods = context.methods;
  const std::vector<std::string>& estimators = lists.estimators;
  Accuracy_results results;
  std::size_t done = 0;
  for (const Case& c : cases)
  {
    for (const std::string& estimator : estimators)
    {
      ++done;
      Accuracy_row row;
      row.model = c.model;
      row.defect = c.defect;
      row.estimator = estimator;
      row.n = c.sample.points.size();
      const std::vector<Vector_3> normals = estimate(estimator, c.sample.points);
      row.input_outward = gt::outward_share(normals, c.sample.true_normals);
      for (const Method& m : methods)
        row.results.push_back(orient(context.exchange, m, c.sample, normals, m.accuracy_timeout));
      add_time_ratios(context, c.sample, normals, row);
      if (estimator == "PCA")
        row.before = orient(context.exchange, before_method, c.sample, normals, before_method.accuracy_timeout);
      else
        row.before.error = "not run";
      std::cerr << "[" << done << "/" << cases.size() * estimators.size() << "] " << c.name() << " " << estimator
                << " n=" << row.n << ":";
      for (std::size_t m = 0; m < methods.size(); ++m)
      {
        const Orientation& o = row.results[m];
        std::cerr << (m == 0 ? " " : ", ") << methods[m].label << " " << percent(o, o.outward) << " % in "
                  << seconds(o) << " s";
      }
      if (!row.time_ratios.empty())
        std::cerr << ", ours / MST " << time_ratio(row) << " (" << row.time_ratios.size()
                  << (row.time_ratios.size() == 1 ? " pair)" : " pairs)");
      if (row.before.ok)
        std::cerr << ", " << before_method.label << " " << percent(row.before, row.before.outward) << " % in "
                  << seconds(row.before) << " s";
      std::cerr << std::endl;
      for (std::size_t m = 0; m < methods.size(); ++m)
        if (!row.results[m].ok)
          std::cerr << "    " << methods[m].label << " failed: " << row.results[m].error << std::endl;
      const bool first = estimator == estimators.front();
      if (first &&
          std::find(lists.poisson_cases.begin(), lists.poisson_cases.end(), c.name()) != lists.poisson_cases.end())
      {
        Poisson_row p;
        p.name = c.name() + " " + estimator;
        p.n = row.n;
        p.truth = reconstruct(context.exchange, c.sample, c.sample.true_normals, c.source->mesh, 900);
        for (const Orientation& o : row.results)
        {
          Distance d;
          if (o.ok)
            d = reconstruct(context.exchange, c.sample, o.normals, c.source->mesh, 900);
          else
            d.error = "no normals";
          p.results.push_back(d);
        }
        const auto mean = [](const Distance& d) { return d.ok ? fixed(d.mean, 3) : d.error; };
        double reconstruction_seconds = p.truth.seconds;
        std::cerr << "    Poisson mean distance (% diag): truth " << mean(p.truth);
        for (std::size_t m = 0; m < methods.size(); ++m)
        {
          std::cerr << ", " << methods[m].label << " " << mean(p.results[m]);
          reconstruction_seconds += p.results[m].seconds;
        }
        std::cerr << " (reconstructions " << fixed(reconstruction_seconds, 1) << " s)" << std::endl;
        results.poisson.push_back(std::move(p));
      }
      const auto pictured = std::find_if(lists.picture_cases.begin(), lists.picture_cases.end(),
                                         [&](const Picture_case& p) { return p.name == c.name(); });
      if (first && !output_dir.empty() && pictured != lists.picture_cases.end())
        results.pictures_md +=
          "\n" + render_case(context, c, *pictured, row, normals, output_dir, results.pictures_ok);
      for (Orientation& o : row.results)
      {
        o.normals.clear();
        o.normals.shrink_to_fit();
      }
      row.before.normals.clear();
      results.rows.push_back(std::move(row));
    }
  }
  return results;
}

// Time and memory of every method on one model at several sizes (PCA normals, clean).
inline std::vector<Scale_row> run_scale(Context& context, const Model& model, const std::vector<std::size_t>& sizes)
{
  std::vector<Scale_row> rows;
  for (std::size_t n : sizes)
  {
    Scale_row row;
    row.n = n;
    const gt::Sample s = gt::sample_mesh(model.mesh, n, 11);
    CGAL::Real_timer timer;
    timer.start();
    const std::vector<Vector_3> normals = gt::pca_normals(s.points, k_normals);
    timer.stop();
    row.estimation_seconds = timer.time();
    std::cerr << "[scale] " << model.name << " n=" << n << ":";
    for (const Method& m : context.methods)
    {
      row.results.push_back(orient(context.exchange, m, s, normals, m.scale_timeout));
      const Orientation& o = row.results.back();
      std::cerr << " " << m.label << " " << seconds(o) << " s " << megabytes(o) << " MB " << percent(o, o.outward)
                << " %";
    }
    if (n <= all_solved_up_to)
    {
      row.all_solved = orient(context.exchange, all_solved_method, s, normals, all_solved_method.scale_timeout);
      const Orientation &all = row.all_solved, &ours = row.results[ours_index];
      if (all.ok && ours.ok)
        row.agreement = 1. - double(orienters::sign_differences(all.normals, ours.normals)) / double(n);
      std::cerr << " " << all_solved_method.label << " " << seconds(all) << " s " << megabytes(all) << " MB "
                << percent(all, all.outward) << " %";
    }
    else
    {
      row.all_solved.error = "not run";
    }
    std::cerr << std::endl;
    for (Orientation& o : row.results)
    {
      o.normals.clear();
      o.normals.shrink_to_fit();
    }
    row.all_solved.normals.clear();
    rows.push_back(std::move(row));
  }
  return rows;
}

} // namespace benchmark

#endif // ORIENTATION_BENCHMARK_RUNS_H
