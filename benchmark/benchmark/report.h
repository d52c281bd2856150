// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The results as Markdown, from the templates of benchmark/templates (BENCHMARK_TEMPLATE_DIR):
// results_page.md (the page of the full run), quick_results.md (what --quick prints) and
// pictures.md (the pictures' section of both). A template names its values @LIKE_THIS@.

#ifndef ORIENTATION_BENCHMARK_REPORT_H
#define ORIENTATION_BENCHMARK_REPORT_H

#include "cases.h"
#include "measures.h"
#include "runs.h"
#include "tables.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#ifndef BENCHMARK_TEMPLATE_DIR
#define BENCHMARK_TEMPLATE_DIR "templates"
#endif

namespace benchmark {

using Template_values = std::map<std::string, std::string>;

// Whether name can be a placeholder's: capitals, digits and underscores.
inline bool is_value_name(const std::string& name)
{
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isupper(static_cast<unsigned char>(ch)) || std::isdigit(static_cast<unsigned char>(ch)) || ch == '_';
  });
}

// The templates a run fills, read before it runs so that a missing one stops it at once.
struct Templates
{
  std::string results;  // results_page.md, or quick_results.md for --quick
  std::string pictures; // pictures.md
};

// The text of the template file name, or false with error set.
inline bool read_template(const std::string& name, std::string& text, std::string& error)
{
  const std::string path = std::string(BENCHMARK_TEMPLATE_DIR) + "/" + name;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  if (!in || !(buffer << in.rdbuf()))
  {
    error = "cannot read template " + path;
    return false;
  }
  text = buffer.str();
  return true;
}

inline bool read_templates(bool quick, Templates& templates, std::string& error)
{
  return read_template(quick ? "quick_results.md" : "results_page.md", templates.results, error) &&
         read_template("pictures.md", templates.pictures, error);
}

// source with its placeholders replaced by values. A value that ends a line (a table, a list)
// takes the line end that follows its placeholder, so that it stands on its own lines in the
// template as in the result. False, with error set, if source names a value it is not given.
inline bool fill_template(const std::string& source, const Template_values& values, std::string& text,
                          std::string& error)
{
  text.clear();
  for (std::size_t i = 0; i < source.size();)
  {
    const std::size_t end = source[i] == '@' ? source.find('@', i + 1) : std::string::npos;
    const std::string key = end == std::string::npos ? "" : source.substr(i + 1, end - i - 1);
    if (!is_value_name(key))
    {
      text += source[i++];
      continue;
    }
    const auto value = values.find(key);
    if (value == values.end())
    {
      error = "a template names @" + key + "@, which the benchmark does not give";
      return false;
    }
    text += value->second;
    i = end + 1;
    if (!value->second.empty() && value->second.back() == '\n' && i < source.size() && source[i] == '\n')
      ++i;
  }
  return true;
}

// How Open3D was run, or that it was not, for the console and the results.
inline std::string open3d_note(const std::string& version)
{
  return version.empty() ? "Open3D was not installed (`" OPEN3D_PYTHON " -c \"import open3d\"` failed; Debian: "
                           "python3-open3d): no Open3D column.\n"
                         : "Open3D " + version + ": `PointCloud.orient_normals_consistent_tangent_plane(" +
                             std::to_string(k_normals) + ")` run by benchmark/open3d_orient.py, stopped after " +
                             fixed(open3d_accuracy_timeout, 0) + " s per accuracy case (\"timeout\").\n";
}

// What a run measured, for its results.
struct Results
{
  const Context& context;
  const Case_lists& lists;
  const Accuracy_results& accuracy;
  const std::vector<Scale_row>& scale;
  const std::string& open3d_note;
};

// The values that both the page and the quick results show.
inline Template_values result_values(const Results& r, bool full)
{
  const std::vector<Method>& methods = r.context.methods;
  return {{"OPEN3D_NOTE", r.open3d_note},
          {"NEIGHBOURS", std::to_string(k_normals)},
          {"SUMMARY_TABLE", summary_table(methods, r.accuracy.rows, r.lists.defects, r.lists.estimators)},
          {"ACCURACY_TABLE", accuracy_table(methods, r.accuracy.rows, full)},
          {"POISSON_TABLE", poisson_table(methods, r.accuracy.poisson)},
          {"SCALE_MODEL", r.lists.scale_model},
          {"SCALE_TABLE", scale_table(methods, r.scale)},
          {"STAGE_TABLE", stage_table(r.scale)}};
}

// The pictures' section; in_folder is "" or " (in FOLDER)", after its title.
inline bool pictures_section(const Templates& templates, const Accuracy_results& accuracy,
                             const std::string& in_folder, std::string& text, std::string& error)
{
  return fill_template(templates.pictures, {{"IN_FOLDER", in_folder}, {"PICTURES", accuracy.pictures_md}}, text,
                       error);
}

// What --quick prints: the tables, and the pictures' section when pictures were rendered into
// pictures_folder ("" when none were).
inline bool quick_results(const Templates& templates, const Results& results, const std::string& pictures_folder,
                          std::string& text, std::string& error)
{
  Template_values values = result_values(results, false);
  values["POINTS"] = std::to_string(results.lists.points);
  if (!fill_template(templates.results, values, text, error))
    return false;
  if (pictures_folder.empty())
    return true;
  std::string pictures;
  if (!pictures_section(templates, results.accuracy, " (in " + pictures_folder + ")", pictures, error))
    return false;
  text += "\n" + pictures;
  return true;
}

// Facts of the full run that its page states beside the tables.
struct Run_facts
{
  bool open3d = false; // Open3D was compared
  bool large = false;  // --large
  std::string date;
  unsigned hardware_threads = 0;
  double minutes = 0.;
  std::string models_table;
};

// The page of the full run.
inline bool results_page(const Templates& templates, const Results& results, const Run_facts& facts,
                         std::string& text, std::string& error)
{
  const std::vector<Accuracy_row>& rows = results.accuracy.rows;
  Template_values values = result_values(results, true);
  std::string pictures;
  if (!pictures_section(templates, results.accuracy, "", pictures, error))
    return false;
  values.insert({{"OTHER_METHODS", facts.open3d ? "mst_orient_normals and Open3D" : "mst_orient_normals"},
                 {"OPTIONS", facts.large ? " --large" : ""},
                 {"DATE", facts.date},
                 {"HARDWARE_THREADS", std::to_string(facts.hardware_threads)},
                 {"MINUTES", fixed(facts.minutes, 1)},
                 {"MODELS_TABLE", facts.models_table},
                 {"BEFORE_LABEL", before_method.label},
                 {"BEFORE_TITLE", before_method.title},
                 {"BELOW_MST", below_mst(rows)},
                 {"SLOWER_THAN_MST", slower_than_mst(rows, paired_timing_from)},
                 {"TIMING_PAIRS", std::to_string(timing_pairs)},
                 {"PAIRED_FROM", std::to_string(paired_timing_from)},
                 {"ALL_SOLVED_LABEL", all_solved_method.label},
                 {"ALL_SOLVED_UP_TO", std::to_string(all_solved_up_to)},
                 {"PICTURES_SECTION", pictures}});
  return fill_template(templates.results, values, text, error);
}

} // namespace benchmark

#endif // ORIENTATION_BENCHMARK_REPORT_H
