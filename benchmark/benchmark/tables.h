// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The Markdown tables and lists of the results, and the formatting of their cells (also used
// in the progress messages).

#ifndef ORIENTATION_BENCHMARK_TABLES_H
#define ORIENTATION_BENCHMARK_TABLES_H

#include "cases.h"
#include "measures.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace benchmark {

inline std::string fixed(double v, int digits)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// An error without its explanation (the part before ':'), for table cells.
inline std::string short_error(const std::string& e) { return e.substr(0, e.find(':')); }

inline std::string percent(const Orientation& o, double share) { return o.ok ? fixed(100. * share, 2) : "fail"; }

inline std::string seconds(const Orientation& o)
{
  return o.ok ? fixed(o.seconds, o.seconds < 10 ? 2 : 1) : short_error(o.error);
}

inline std::string megabytes(const Orientation& o) { return o.ok ? fixed(o.memory_mb, 0) : "-"; }

inline std::string distances(const Distance& d)
{
  if (!d.ok)
    return short_error(d.error) + " | | ";
  return fixed(d.to_truth, 2) + " | " + fixed(d.from_truth, 2) + " | " + fixed(d.mean, 3);
}

// Appends " (k unoriented)" when an orienter left points unoriented.
inline std::string unoriented_note(const Orientation& o)
{
  return o.ok && o.unoriented > 0 ? " (" + std::to_string(o.unoriented) + " unoriented)" : "";
}

// Our time over MST's in the same row (the median over its timing pairs), or "-".
inline std::string time_ratio(const Accuracy_row& row)
{
  const double ratio = median_time_ratio(row);
  return ratio >= 0. ? fixed(ratio, 2) : "-";
}

// Column headers: for each method, its label before each of the given headers.
inline std::string method_columns(const std::vector<Method>& methods, const std::vector<std::string>& headers)
{
  std::string t;
  for (const Method& m : methods)
    for (const std::string& h : headers)
      t += " " + m.label + " " + h + " |";
  return t;
}

// The Markdown alignment row of a table with left columns then right-aligned numeric ones.
inline std::string rule(std::size_t left, std::size_t right)
{
  std::string t = "|";
  for (std::size_t i = 0; i < left; ++i)
    t += "---|";
  for (std::size_t i = 0; i < right; ++i)
    t += "---:|";
  return t + "\n";
}

// The models with their facts, in the order of names.
inline std::string models_table(const std::vector<std::string>& names, const std::map<std::string, Model>& models)
{
  std::ostringstream t;
  t << "| model | triangles | closed | components |\n|---|---:|---|---:|\n";
  for (const std::string& name : names)
  {
    const Model& m = models.at(name);
    t << "| " << name << " | " << num_faces(m.mesh) << " | " << (m.closed ? "yes" : "no") << " | " << m.components
      << " |\n";
  }
  return t.str();
}

// Every accuracy row; full adds the estimator column and memory.
inline std::string accuracy_table(const std::vector<Method>& methods, const std::vector<Accuracy_row>& rows,
                                  bool full)
{
  std::ostringstream t;
  if (full)
  {
    t << "| case | normals | n | input outward % |"
      << method_columns(methods, {"outward %", "consistent %", "s", "MB"}) << " ours s / MST s | "
      << before_method.label << " outward % | " << before_method.label << " s |\n"
      << rule(2, 5 + 4 * methods.size());
    for (const auto& r : rows)
    {
      t << "| " << r.model << " " << r.defect << " | " << r.estimator << " | " << r.n << " | "
        << fixed(100. * r.input_outward, 2) << " |";
      for (const Orientation& o : r.results)
        t << " " << percent(o, o.outward) << unoriented_note(o) << " | " << percent(o, o.consistent) << " | "
          << seconds(o) << " | " << megabytes(o) << " |";
      t << " " << time_ratio(r) << " | " << (r.before.ok ? percent(r.before, r.before.outward) : "-") << " | "
        << (r.before.ok ? seconds(r.before) : "-") << " |\n";
    }
  }
  else
  {
    t << "| case | n |" << method_columns(methods, {"outward %", "consistent %", "s"}) << " ours s / MST s | "
      << before_method.label << " outward % | " << before_method.label << " s |\n"
      << rule(1, 4 + 3 * methods.size());
    for (const auto& r : rows)
    {
      t << "| " << r.model << " " << r.defect << " " << r.estimator << " | " << r.n << " |";
      for (const Orientation& o : r.results)
        t << " " << percent(o, o.outward) << unoriented_note(o) << " | " << percent(o, o.consistent) << " | "
          << seconds(o) << " |";
      t << " " << time_ratio(r) << " | " << (r.before.ok ? percent(r.before, r.before.outward) : "-") << " | "
        << (r.before.ok ? seconds(r.before) : "-") << " |\n";
    }
  }
  return t.str();
}

inline std::string poisson_table(const std::vector<Method>& methods, const std::vector<Poisson_row>& rows)
{
  std::ostringstream t;
  t << "| case | n | true normals: rec→mesh | mesh→rec | mean |";
  for (const Method& m : methods)
    t << " " << m.label << ": rec→mesh | mesh→rec | mean |";
  t << "\n" << rule(1, 4 + 3 * methods.size());
  for (const auto& r : rows)
  {
    t << "| " << r.name << " | " << r.n << " | " << distances(r.truth) << " |";
    for (const Distance& d : r.results)
      t << " " << distances(d) << " |";
    t << "\n";
  }
  return t.str();
}

// Mean outward % over models for each defect and estimator.
inline std::string summary_table(const std::vector<Method>& methods, const std::vector<Accuracy_row>& rows,
                                 const std::vector<std::string>& defects, const std::vector<std::string>& estimators)
{
  std::ostringstream t;
  t << "| defect | normals | models |" << method_columns(methods, {"mean outward %", "worst %"}) << " "
    << before_method.label << " mean outward % | ours s / MST s: mean | worst |\n"
    << rule(2, 4 + 2 * methods.size());
  for (const std::string& d : defects)
    for (const std::string& e : estimators)
    {
      std::vector<double> sum(methods.size(), 0.), worst(methods.size(), 1.);
      double before_sum = 0., ratio_sum = 0., worst_ratio = 0.;
      std::size_t count = 0, before_count = 0, ratio_count = 0;
      for (const auto& r : rows)
        if (r.defect == d && r.estimator == e)
        {
          ++count;
          for (std::size_t m = 0; m < methods.size(); ++m)
          {
            const double share = r.results[m].ok ? r.results[m].outward : 0.; // failure = 0 %
            sum[m] += share;
            worst[m] = std::min(worst[m], share);
          }
          if (r.before.error != "not run")
          {
            ++before_count;
            before_sum += r.before.ok ? r.before.outward : 0.;
          }
          const double ratio = median_time_ratio(r);
          if (ratio >= 0.)
          {
            ++ratio_count;
            ratio_sum += ratio;
            worst_ratio = std::max(worst_ratio, ratio);
          }
        }
      if (count == 0)
        continue;
      t << "| " << d << " | " << e << " | " << count << " |";
      for (std::size_t m = 0; m < methods.size(); ++m)
        t << " " << fixed(100. * sum[m] / count, 2) << " | " << fixed(100. * worst[m], 2) << " |";
      t << " " << (before_count ? fixed(100. * before_sum / before_count, 2) : "-") << " | "
        << (ratio_count ? fixed(ratio_sum / ratio_count, 2) : "-") << " | "
        << (ratio_count ? fixed(worst_ratio, 2) : "-") << " |\n";
    }
  return t.str();
}

// Rows where our outward share is more than 0.5 points below MST's (or ours failed), as a Markdown list.
inline std::string below_mst(const std::vector<Accuracy_row>& rows)
{
  std::ostringstream t;
  for (const auto& r : rows)
  {
    const Orientation &mst = r.results[mst_index], &ours = r.results[ours_index];
    if (mst.ok && (!ours.ok || ours.outward < mst.outward - 0.005))
      t << "- " << r.model << " " << r.defect << " " << r.estimator << ": ours "
        << (ours.ok ? fixed(100. * ours.outward, 2) + " %" : ours.error) << ", MST " << fixed(100. * mst.outward, 2)
        << " %\n";
  }
  const std::string list = t.str();
  return list.empty() ? "none\n" : list;
}

// Cases of at least min_points points where ours took longer than MST, as a Markdown list.
inline std::string slower_than_mst(const std::vector<Accuracy_row>& rows, std::size_t min_points)
{
  std::ostringstream t;
  std::size_t cases = 0, slower = 0;
  for (const auto& r : rows)
  {
    const Orientation &mst = r.results[mst_index], &ours = r.results[ours_index];
    if (r.n < min_points || !mst.ok)
      continue;
    ++cases;
    if (!ours.ok || median_time_ratio(r) > 1.)
    {
      ++slower;
      t << "- " << r.model << " " << r.defect << " " << r.estimator << ": " << seconds(ours) << " s, MST "
        << seconds(mst) << " s (" << time_ratio(r) << "x)\n";
    }
  }
  return std::to_string(slower) + " of " + std::to_string(cases) + " cases:\n\n" + t.str();
}

inline std::string scale_table(const std::vector<Method>& methods, const std::vector<Scale_row>& rows)
{
  std::ostringstream t;
  t << "| n | PCA normals s |" << method_columns(methods, {"s", "MB", "outward %"}) << "\n"
    << rule(0, 2 + 3 * methods.size());
  for (const auto& r : rows)
  {
    t << "| " << r.n << " | " << fixed(r.estimation_seconds, 2) << " |";
    for (const Orientation& o : r.results)
      t << " " << seconds(o) << " | " << megabytes(o) << " | " << percent(o, o.outward) << " |";
    t << "\n";
  }
  return t.str();
}

// Seconds from stage `from` to stage `to` as the stage observer saw them; "" is the start of the
// call as `from` and its end as `to`.
inline std::string stage_interval(const Orientation& o, const std::string& from, const std::string& to)
{
  const auto at = [&](const std::string& name, double call_boundary) {
    if (name.empty())
      return call_boundary;
    for (const Stage_time& s : o.stages)
      if (s.name == name)
        return s.seconds;
    return std::numeric_limits<double>::quiet_NaN();
  };
  const double begin = at(from, 0.), end = at(to, o.seconds);
  return o.ok && !std::isnan(begin) && !std::isnan(end) ? fixed(end - begin, 2) : "-";
}

inline std::size_t solved_points(const Orientation& o)
{
  for (const Stage_time& s : o.stages)
    if (s.name == "solved")
      return s.points;
  return 0;
}

inline std::string microseconds_per_point(const Orientation& o, std::size_t n)
{
  return o.ok ? fixed(1e6 * o.seconds / double(n), 2) : "-";
}

// Our orienter's time per stage, with and without a solved subset, beside MST's total.
inline std::string stage_table(const std::vector<Scale_row>& rows)
{
  const Orientation* none = nullptr;
  std::ostringstream t;
  t << "| n | run | solved points | prepare | neighbours + contraction | visibility votes | smoothings | "
       "carrying signs | writing | total s | µs / point | MST s | MST µs / point | time / MST | memory / MST | "
       "outward % | agreement with all solved % |\n"
    << rule(2, 15);
  for (const auto& r : rows)
  {
    const Orientation& mst = r.results[mst_index];
    for (const Orientation* o : {&r.results[ours_index], r.all_solved.ok ? &r.all_solved : none})
    {
      if (!o)
        continue;
      const bool ratios = o->ok && mst.ok && mst.seconds > 0. && mst.memory_mb > 0.;
      t << "| " << r.n << " | " << (o == &r.all_solved ? all_solved_method.label : std::string("ours")) << " | "
        << solved_points(*o) << " | " << stage_interval(*o, "", "input") << " | "
        << stage_interval(*o, "input", "contracted") << " | " << stage_interval(*o, "contracted", "voted") << " | "
        << stage_interval(*o, "voted", "solved") << " | " << stage_interval(*o, "solved", "output") << " | "
        << stage_interval(*o, "output", "") << " | " << seconds(*o) << " | " << microseconds_per_point(*o, r.n)
        << " | " << seconds(mst) << " | " << microseconds_per_point(mst, r.n) << " | "
        << (ratios ? fixed(o->seconds / mst.seconds, 2) : "-") << " | "
        << (ratios ? fixed(o->memory_mb / mst.memory_mb, 2) : "-") << " | " << percent(*o, o->outward) << " | "
        << (o == &r.all_solved ? ""
            : r.all_solved.ok  ? fixed(100. * r.agreement, 2)
                               : "-")
        << " |\n";
    }
  }
  return t.str();
}

} // namespace benchmark

#endif // ORIENTATION_BENCHMARK_TABLES_H
