// SPDX-License-Identifier: GPL-3.0-or-later
// orient_points: orients the normals of a point set file with
// CGAL::orient_by_contraction_visibility() (or CGAL::mst_orient_normals()),
// and optionally reconstructs a surface (Poisson) and renders a picture.
//
//   orient_points INPUT -o OUTPUT [options]        (see --help)
//
// Stages: read, normals (jet / PCA / the file's), orient, write, render,
// reconstruct. Each prints one summary line with its time on stderr as it
// ends. Every file is written to a temporary beside its target and renamed
// when the stage that wrote it has succeeded (staged_files.h): a failed
// reconstruction keeps OUTPUT.
//
// Points whose normal cannot be oriented (non-finite coordinates, zero or
// non-finite normal) are written in place, in the input's order, with the
// normal 0 0 0; --drop-unoriented leaves them out. They are never passed to
// the reconstruction, and drawn in grey.

#include <CGAL/compute_average_spacing.h>
#include <CGAL/grid_simplify_point_set.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/orient_by_contraction_visibility.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/remove_outliers.h>

#include "orient_points/mst_each_piece.h"
#include "orient_points/options.h"
#include "orient_points/progress.h"
#include "orient_points/read_input.h"
#include "orient_points/reconstruct.h"
#include "orient_points/render.h"
#include "orient_points/staged_files.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <sys/stat.h>

namespace op = orient_points;

using op::Kernel;
using op::Point;
using op::Vector;
using op::Entry;
using op::Log;
using op::Stopwatch;
using op::format_number;
using op::format_fixed;
using op::check_input_file;
using op::internal::first_line;
using op::internal::one_line;
using op::Point_map;
using op::Normal_map;

typedef CGAL::Parallel_if_available_tag Concurrency;

/// Writable property map Entry -> int storing the vote by the entry's INPUT
/// index (its key is taken by const reference, as the orienter passes it).
struct Vote_map
{
  typedef Entry key_type;
  typedef int value_type;
  typedef int reference;
  typedef boost::writable_property_map_tag category;
  std::vector<int>* votes;
  friend void put(const Vote_map& map, const Entry& e, int vote) { (*map.votes)[std::get<2>(e)] = vote; }
};

namespace {

bool usable_normal(const Vector& n)
{
  return std::isfinite(n.x()) && std::isfinite(n.y()) && std::isfinite(n.z()) && n.squared_length() > 0.;
}

Vector unit(const Vector& n) { return n / std::sqrt(n.squared_length()); }

/// Refuses a target that is INPUT, by the same or another path: writing it would lose the input.
void check_not_input(const std::string& target, const std::string& what, const std::string& input)
{
  struct stat target_status, input_status;
  const bool same_file = ::stat(target.c_str(), &target_status) == 0 && ::stat(input.c_str(), &input_status) == 0 &&
                         target_status.st_dev == input_status.st_dev && target_status.st_ino == input_status.st_ino;
  if(target == input || same_file)
    throw op::Error(what + " '" + target + "' is INPUT; nothing was written");
}

/// Calls f(np), with np extended by contraction_weight when it was given (its
/// default, 1/(5E), depends on the input and has no value to pass) and by the
/// scanner positions when a file gave them (the default is the viewcube).
template <typename NP, typename F>
void with_optional_parameters(const NP& np, const op::Options& o, const std::vector<Point>& scanners, F&& f)
{
  const auto with_scanners = [&](const auto& chain) {
    if(scanners.empty())
      f(chain);
    else
      f(chain.viewpoints(scanners));
  };
  if(o.contraction_weight)
    with_scanners(np.contraction_weight(*o.contraction_weight));
  else
    with_scanners(np);
}

/// Writes `points` (INPUT as read, with the oriented normals) with every
/// property to a PLY file; to .xyz and .pwn files, points and normals only.
void write_points(const std::string& path, const std::string& extension, const op::Point_set& points, bool ascii)
{
  std::ofstream os(path, std::ios::binary);
  bool ok = bool(os);
  if(ok)
  {
    if(extension == "ply")
    {
      if(ascii)
        CGAL::IO::set_ascii_mode(os);
      else
        CGAL::IO::set_binary_mode(os);
      ok = CGAL::IO::write_PLY(os, points, CGAL::parameters::stream_precision(17));
    }
    else
      ok = CGAL::IO::write_XYZ(os, points, CGAL::parameters::stream_precision(17));
    os.close();
    ok = ok && bool(os);
  }
  if(!ok)
    throw op::Error("cannot write OUTPUT: " + std::string(std::strerror(errno)));
}

/// One run of the tool. run() calls the stages in order; each prints its
/// summary line as it ends, and each file is renamed onto its target as soon
/// as the stage that wrote it has succeeded.
class Tool_run
{
public:
  /// `stage` names the work in progress, for the error line of a failure.
  Tool_run(const op::Options& options, std::ostream& err, std::ostringstream& chatter, std::string& stage)
    : o_(options), chatter_(chatter), stage_(stage), log_{err, options.quiet}, bar_(err, !options.quiet)
  {}

  void run()
  {
    check_before_work();
    read();
    thin();
    estimate_normals();
    orient();
    write_output();
    render();
    reconstruct();
  }

  /// The files already written, for the error line of a later failure.
  const std::string& written() const { return staged_.committed(); }

private:
  /// The `callback` named parameter, by reference: CGAL 5.5's jet and PCA estimators keep a
  /// reference to the callback they were given, which a temporary copy would leave dangling.
  auto progress() const { return std::cref(progress_); }

  /// Everything that can be checked before the work: the targets can be
  /// created and are not INPUT, the input can be opened, the viewpoints file parses.
  void check_before_work()
  {
    check_not_input(o_.output, "OUTPUT", o_.input);
    if(!o_.reconstruct.empty())
      check_not_input(o_.reconstruct, "MESH", o_.input);
    if(!o_.render.empty())
      check_not_input(o_.render, "PICTURE", o_.input);
    output_temp_ = staged_.add(o_.output, "OUTPUT");
    mesh_temp_ = o_.reconstruct.empty() ? std::string() : staged_.add(o_.reconstruct, "MESH");
    picture_temp_ = o_.render.empty() ? std::string() : staged_.add(o_.render, "PICTURE");
    check_input_file(o_.input);
    if(o_.method == op::Method::contraction_visibility && !o_.viewpoints_file.empty())
      scanners_ = op::read_viewpoints(o_.viewpoints_file);
  }

  void read()
  {
    stage_ = "reading INPUT";
    const Stopwatch watch;
    bar_.start_untold("read");
    op::Input_points input = op::read_input(o_.input, chatter_);
    bar_.finish();
    if(o_.normals == op::Normals::input && !input.has_normals)
      throw op::Error("INPUT '" + o_.input + "' has no normals (--normals input needs them)" +
                      (input.columns_note.empty() ? std::string() : ": its " + input.columns_note));
    file_points_ = std::move(input.file_points);
    const std::vector<std::string> properties = file_points_.base().properties();
    if(o_.confidence && std::count(properties.begin(), properties.end(), "confidence") > 0 &&
       !file_points_.property_map<int>("confidence").second)
      throw op::Error("INPUT '" + o_.input + "' has a property \"confidence\" that is not an int: --confidence "
                      "would write a second one");
    size_ = input.size;
    // Points with finite coordinates are the work; the others are kept aside.
    work_ = std::move(input.finite);
    non_finite_ = std::move(input.non_finite);
    if(!o_.reconstruct.empty())
      op::check_reconstructible(op::positions(work_), "INPUT");
    log_.stage("read", watch.seconds(),
               std::to_string(size_) + " points " + (input.has_normals ? "with" : "without") + " normals from " +
                 o_.input +
                 (non_finite_.empty() ? std::string()
                                      : ", " + std::to_string(non_finite_.size()) + " with non-finite coordinates"));
    if(!input.columns_note.empty())
      log_.note("INPUT's " + input.columns_note);
  }

  /// --remove-outliers and --simplify, on the points with finite coordinates.
  void thin()
  {
    if(!o_.outlier_factor && !o_.simplify_factor)
      return;
    stage_ = "thinning";
    const Stopwatch watch;
    const std::string options =
      (o_.outlier_factor ? "--remove-outliers " + format_number(*o_.outlier_factor) : std::string()) +
      (o_.outlier_factor && o_.simplify_factor ? " and " : "") +
      (o_.simplify_factor ? "--simplify " + format_number(*o_.simplify_factor) : std::string());
    if(work_.size() < 25)
      throw op::Error(options + ": thinning needs at least 25 points with finite coordinates, INPUT has " +
                      std::to_string(work_.size()));
    bar_.start_untold("thin");
    const std::size_t finite_before = work_.size();
    const auto np = CGAL::parameters::point_map(Point_map());
    std::string text;
    if(o_.outlier_factor)
    {
      const unsigned k = 24;
      const double mean = CGAL::compute_average_spacing<Concurrency>(work_, k, np);
      const std::size_t before = work_.size();
      work_.erase(CGAL::remove_outliers<Concurrency>(
                    work_, k, np.threshold_percent(100.).threshold_distance(*o_.outlier_factor * mean)),
                  work_.end());
      const std::size_t removed = before - work_.size();
      // CGAL's score: the root mean square of the distances to the k neighbours.
      text = std::to_string(removed) + (removed == 1 ? " outlier" : " outliers") +
             " removed (root mean square distance to 24 neighbours above " + format_number(*o_.outlier_factor) +
             " x the points' mean distance to 24 neighbours, " + format_number(mean) + ")";
    }
    if(o_.simplify_factor && work_.size() > 6)
    {
      const double spacing = CGAL::compute_average_spacing<Concurrency>(work_, 6, np);
      const std::size_t before = work_.size();
      work_.erase(CGAL::grid_simplify_point_set(work_, *o_.simplify_factor * spacing, np), work_.end());
      text += (text.empty() ? "" : "; ") + std::to_string(before - work_.size()) +
              " removed by the grid of cell " + format_number(*o_.simplify_factor * spacing);
    }
    bar_.finish();
    // What is left must still be a surface for the normals, as read_input() asks of INPUT.
    const std::size_t needed = o_.normals == op::Normals::jet ? 6 : 3;
    const std::vector<Point> left = op::positions(work_);
    if(left.size() < needed || op::internal::affine_dimension(left) < 2)
      throw op::Error(options + " left " + std::to_string(left.size()) + " of the " + std::to_string(finite_before) +
                      " points with finite coordinates, too few to span a surface (at least " +
                      std::to_string(needed) + " not on a line): use a larger factor");
    keep_only_work_and_non_finite();
    log_.stage("thin", watch.seconds(), text + ": " + std::to_string(size_) + " points left");
    if(!o_.reconstruct.empty())
      op::check_reconstructible(left, "the set of points left by thinning");
  }

  /// After points were left out of work_: INPUT's points are those of work_ and non_finite_,
  /// renumbered in INPUT's order, and file_points_ keeps only those.
  void keep_only_work_and_non_finite()
  {
    std::vector<std::size_t> new_index(size_, std::size_t(-1));
    for(const Entry& e : work_)
      new_index[std::get<2>(e)] = 0;
    for(const Entry& e : non_finite_)
      new_index[std::get<2>(e)] = 0;
    std::size_t count = 0;
    for(std::size_t& index : new_index)
      if(index == 0)
        index = count++;
    std::sort(work_.begin(), work_.end(),
              [](const Entry& a, const Entry& b) { return std::get<2>(a) < std::get<2>(b); });
    for(Entry& e : work_)
      std::get<2>(e) = new_index[std::get<2>(e)];
    for(Entry& e : non_finite_)
      std::get<2>(e) = new_index[std::get<2>(e)];
    // A freshly read Point_set_3's index is the point's place in INPUT.
    file_points_.remove(std::stable_partition(file_points_.begin(), file_points_.end(),
                                              [&new_index](op::Point_set::Index i) {
                                                return new_index[std::size_t(i)] != std::size_t(-1);
                                              }),
                        file_points_.end());
    file_points_.collect_garbage();
    size_ = count;
  }

  void estimate_normals()
  {
    stage_ = "estimating normals";
    const Stopwatch watch;
    if(o_.normals != op::Normals::input)
    {
      const std::size_t minimum = o_.normals == op::Normals::jet ? 6 : 3;
      if(work_.size() < minimum)
        throw op::Error("INPUT '" + o_.input + "' has " + std::to_string(work_.size()) +
                        " points with finite coordinates; " +
                        (o_.normals == op::Normals::jet ? "jet fitting" : "PCA") + " needs " +
                        std::to_string(minimum));
      bar_.start("normals");
      const auto np = CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()).callback(progress());
      if(o_.normals == op::Normals::jet)
        CGAL::jet_estimate_normals<Concurrency>(work_, (unsigned int)o_.normal_neighbors, np);
      else
        CGAL::pca_estimate_normals<Concurrency>(work_, (unsigned int)o_.normal_neighbors, np);
      bar_.finish();
      log_.stage("normals", watch.seconds(),
                 std::string(o_.normals == op::Normals::jet ? "jet fitting" : "PCA") + ", " +
                   std::to_string(o_.normal_neighbors) + " neighbours");
    }
    else
      log_.stage("normals", watch.seconds(), "the file's");
    for(Entry& e : work_)
      if(usable_normal(std::get<1>(e)))
        std::get<1>(e) = unit(std::get<1>(e));
  }

  void orient()
  {
    stage_ = "orienting normals";
    const Stopwatch watch;
    const std::size_t without_normal = std::size_t(std::count_if(
      work_.begin(), work_.end(), [](const Entry& e) { return !usable_normal(std::get<1>(e)); }));
    const std::size_t non_finite = non_finite_.size();
    const std::string text = o_.method == op::Method::contraction_visibility ? orient_by_contraction_visibility()
                                                                              : orient_otherwise();
    for(std::size_t i = 0; i < work_.size(); ++i)
    {
      if(i < oriented_)
        std::get<1>(work_[i]) = unit(std::get<1>(work_[i]));
      else
      {
        std::get<1>(work_[i]) = CGAL::NULL_VECTOR;
        std::get<3>(work_[i]) = 0;
      }
    }
    put_in_input_order();
    const std::size_t unoriented = size_ - oriented_;
    log_.stage("orient", watch.seconds(),
               text + ": " + std::to_string(oriented_) + (o_.method == op::Method::none ? " kept, " : " oriented, ") +
                 std::to_string(unoriented) + " unoriented");
    if(unoriented > 0)
    {
      // Why, for each cause that applies.
      std::string causes;
      const auto cause = [&causes](std::size_t count, const std::string& why) {
        if(count > 0)
          causes += (causes.empty() ? "" : ", ") + std::to_string(count) + " " + why;
      };
      cause(non_finite, "with non-finite coordinates");
      cause(without_normal, "with a zero or non-finite normal");
      cause(unoriented > non_finite + without_normal ? unoriented - non_finite - without_normal : 0,
            "that the method left unoriented");
      log_.warning(std::to_string(unoriented) + " point" + (unoriented > 1 ? "s" : "") +
                   " could not be oriented (" + causes + "): " +
                   (o_.drop_unoriented ? "left out of OUTPUT (--drop-unoriented)"
                                       : "written in place with the normal 0 0 0 (--drop-unoriented leaves them out)"));
    }
  }

  /// Returns the orient stage's description.
  std::string orient_by_contraction_visibility()
  {
    bar_.start("orient");
    std::vector<int> votes(size_, 0);
    const auto np = CGAL::parameters::number_of_neighbors(o_.neighbors)
                      .point_map(Point_map())
                      .normal_map(Normal_map())
                      .confidence_map(Vote_map{&votes})
                      .number_of_viewcube_viewpoints(o_.viewpoint_count)
                      .attraction_weight(o_.attraction_weight)
                      .hpr_radius_exponent(o_.hpr_exponent)
                      .confidence_weight_scales(o_.confidence_scales)
                      .maximum_number_of_solved_points(o_.solved_points)
                      .callback(progress());
    with_optional_parameters(np, o_, scanners_, [&](const auto& full_np) {
      const auto first_unoriented = CGAL::orient_by_contraction_visibility<Concurrency>(work_, full_np);
      oriented_ = std::size_t(first_unoriented - work_.begin());
    });
    bar_.finish();
    std::size_t voted = 0;
    for(Entry& e : work_)
      std::get<3>(e) = votes[std::get<2>(e)];
    for(std::size_t i = 0; i < oriented_; ++i)
      voted += std::get<3>(work_[i]) != 0 ? 1 : 0;
    std::string text = "contraction-visibility, " + std::to_string(o_.neighbors) + " neighbours, " +
                       (scanners_.empty() ? std::to_string(o_.viewpoint_count) + " viewpoints"
                                          : std::to_string(scanners_.size()) +
                                              (scanners_.size() == 1 ? " scanner position" : " scanner positions"));
    if(oriented_ > 0)
      text += " (" + std::to_string(voted) + " points got a non-zero vote)";
    return text;
  }

  /// --method mst or none; returns the orient stage's description.
  std::string orient_otherwise()
  {
    // Only points with a usable normal take part; the rest are unoriented.
    const auto usable_end = std::stable_partition(work_.begin(), work_.end(),
                                                  [](const Entry& e) { return usable_normal(std::get<1>(e)); });
    oriented_ = std::size_t(usable_end - work_.begin());
    if(o_.method == op::Method::none)
      return "none (the normals are kept as they are)";
    std::size_t pieces = 0;
    if(oriented_ > 0)
    {
      std::vector<Entry> usable(std::make_move_iterator(work_.begin()), std::make_move_iterator(usable_end));
      oriented_ = op::mst_orient_each_piece(usable, (unsigned int)o_.mst_neighbors, pieces);
      std::move(usable.begin(), usable.end(), work_.begin());
    }
    return "mst, " + std::to_string(o_.mst_neighbors) + " neighbours, " + std::to_string(pieces) +
           (pieces == 1 ? " piece" : " pieces (each its own tree)");
  }

  /// Puts all of INPUT's points, the non-finite ones included, in points_ in
  /// INPUT's order; the unoriented ones have the normal 0 0 0.
  void put_in_input_order()
  {
    points_.resize(size_);
    for(Entry& e : work_)
      points_[std::get<2>(e)] = std::move(e);
    for(Entry& e : non_finite_)
      points_[std::get<2>(e)] = std::move(e);
    std::vector<Entry>().swap(work_);
    std::vector<Entry>().swap(non_finite_);
  }

  void write_output()
  {
    stage_ = "writing OUTPUT";
    const Stopwatch watch;
    // file_points_ is INPUT in its order, as points_: the normals and votes go in place.
    if(!file_points_.has_normal_map())
      file_points_.add_normal_map();
    op::Point_set::Property_map<int> confidence;
    if(o_.confidence)
      confidence = file_points_.add_property_map<int>("confidence", 0).first;
    auto it = file_points_.begin();
    for(const Entry& e : points_)
    {
      file_points_.normal(*it) = std::get<1>(e);
      if(o_.confidence)
        confidence[*it] = std::get<3>(e);
      ++it;
    }
    if(o_.drop_unoriented)
      file_points_.remove(std::stable_partition(file_points_.begin(), file_points_.end(),
                                                [this](op::Point_set::Index i) {
                                                  return file_points_.normal(i) != CGAL::NULL_VECTOR;
                                                }),
                          file_points_.end());
    const std::string extension = op::internal::lower_extension(o_.output);
    bar_.start_untold("write");
    write_points(output_temp_, extension, file_points_, o_.ascii);
    bar_.finish();
    staged_.commit(o_.output);
    log_.stage("write", watch.seconds(),
               o_.output + ": " +
                 (extension == "ply" ? std::string(o_.ascii ? "ASCII" : "binary") + " PLY" : std::string("text")) +
                 ", " + std::to_string(file_points_.size()) + " points with normals" +
                 (o_.confidence ? " and confidence" : "") + kept_properties(extension));
  }

  void render()
  {
    if(o_.render.empty())
      return;
    stage_ = "rendering";
    const Stopwatch watch;
    // All the points with finite coordinates: the view and the frame are the same whatever the method.
    std::vector<op::Vec3> positions, normals;
    for(const Entry& e : points_)
    {
      const Point& p = std::get<0>(e);
      const Vector& n = std::get<1>(e);
      if(op::internal::finite(p))
      {
        positions.push_back({{p.x(), p.y(), p.z()}});
        normals.push_back({{n.x(), n.y(), n.z()}});
      }
    }
    op::Render_settings settings;
    settings.width = o_.width;
    settings.height = o_.height;
    settings.view = o_.view;
    settings.up = o_.up;
    bar_.start_untold("render");
    const op::Render_result r = op::render_points(positions, normals, op::splat_radii(positions), settings, picture_temp_);
    bar_.finish();
    staged_.commit(o_.render);
    char text[320];
    const double covered = std::max<double>(1., double(r.front_pixels + r.back_pixels + r.unoriented_pixels));
    std::snprintf(text, sizeof(text),
                  "%dx%d, view %.3g,%.3g,%.3g, up %.3g,%.3g,%.3g; of the pixels drawn, %.1f %% show a normal "
                  "towards the eye, %.1f %% away from it, %.1f %% an unoriented point",
                  o_.width, o_.height, r.view[0], r.view[1], r.view[2], r.up[0], r.up[1], r.up[2],
                  100. * double(r.front_pixels) / covered, 100. * double(r.back_pixels) / covered,
                  100. * double(r.unoriented_pixels) / covered);
    log_.stage("render", watch.seconds(), o_.render + ": " + text);
  }

  void reconstruct()
  {
    if(o_.reconstruct.empty())
      return;
    stage_ = "reconstructing the surface";
    const Stopwatch watch;
    typedef std::pair<Point, Vector> Pwn;
    const std::vector<Pwn> oriented = oriented_points();
    std::vector<Point> oriented_positions;
    oriented_positions.reserve(oriented.size());
    for(const Pwn& pn : oriented)
      oriented_positions.push_back(pn.first);
    op::check_reconstructible(oriented_positions, "the set of oriented points");
    const double spacing = CGAL::compute_average_spacing<Concurrency>(
      oriented, 6, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Pwn>()));
    CGAL::Surface_mesh<Point> mesh;
    chatter_.str("");
    bar_.start_untold("reconstruct");
    const bool reconstructed = op::poisson_reconstruction(oriented, CGAL::First_of_pair_property_map<Pwn>(),
                                                      CGAL::Second_of_pair_property_map<Pwn>(), mesh, spacing,
                                                      o_.mesh_resolution);
    if(!reconstructed || mesh.number_of_faces() == 0)
    {
      const std::string why = first_line(chatter_.str());
      throw op::Error("Poisson reconstruction failed" + (why.empty() ? std::string() : ": " + why));
    }
    double mean_distance = 0.;
    const std::size_t trimmed = op::trim_far_faces(mesh, oriented_positions, o_.trim * spacing, mean_distance);
    bar_.finish();
    if(mesh.number_of_faces() == 0)
      throw op::Error("no face of the Poisson surface lies within --trim " + format_number(o_.trim) +
                      " x the average spacing of the points");
    op::write_mesh(mesh_temp_, op::internal::lower_extension(o_.reconstruct), mesh, o_.ascii);
    staged_.commit(o_.reconstruct);
    log_.stage("reconstruct", watch.seconds(),
               o_.reconstruct + ": Poisson, " + std::to_string(mesh.number_of_vertices()) + " vertices, " +
                 std::to_string(mesh.number_of_faces()) + " faces, " +
                 (o_.trim > 0. ? std::to_string(trimmed) + " removed farther than " + format_number(o_.trim) +
                                   " S from the points"
                               : std::string("untrimmed")) +
                 "; its vertices lie " + format_fixed(mean_distance / spacing) +
                 " S from the points on average (S, the average spacing, " + format_number(spacing) + ")");
  }

  /// The oriented points with their normals, in INPUT's order.
  std::vector<std::pair<Point, Vector>> oriented_points() const
  {
    std::vector<std::pair<Point, Vector>> oriented;
    oriented.reserve(oriented_);
    for(const Entry& e : points_)
      if(std::get<1>(e) != CGAL::NULL_VECTOR)
        oriented.emplace_back(std::get<0>(e), std::get<1>(e));
    return oriented;
  }

  /// ", and INPUT's properties red, green, blue" for a PLY OUTPUT; empty when there are none.
  std::string kept_properties(const std::string& extension) const
  {
    std::string names;
    for(const std::string& name : file_points_.base().properties())
      if(name != "index" && name != "point" && name != "normal" && (name != "confidence" || !o_.confidence))
        names += (names.empty() ? "" : ", ") + name;
    if(names.empty())
      return std::string();
    return extension == "ply" ? ", and INPUT's properties " + names : " (a PLY OUTPUT would keep INPUT's " + names + ")";
  }

  const op::Options& o_;
  std::ostringstream& chatter_; // where CGAL's messages go
  std::string& stage_;
  Log log_;
  op::Progress_bar bar_;
  const std::function<bool(double)> progress_ = [this](double x) {
    bar_.update(x);
    return true;
  };
  op::Staged_files staged_;
  std::string output_temp_, mesh_temp_, picture_temp_;
  std::vector<Point> scanners_; // --viewpoints-file
  std::size_t size_ = 0;        // INPUT's points
  std::vector<Entry> work_;       // until orient()'s end: the points with finite coordinates
  std::vector<Entry> non_finite_; // and the others
  std::vector<Entry> points_;     // from orient()'s end: all of INPUT, in its order
  op::Point_set file_points_;     // INPUT as read, with its properties: what OUTPUT writes
  std::size_t oriented_ = 0;      // how many are oriented (a non-zero normal)
};

/// Sends std::cerr and std::clog (where CGAL reports) to a buffer while alive.
struct Capture_cgal_messages
{
  std::ostringstream buffer;
  std::streambuf* cerr_buffer;
  std::streambuf* clog_buffer;
  Capture_cgal_messages()
    : cerr_buffer(std::cerr.rdbuf(buffer.rdbuf())), clog_buffer(std::clog.rdbuf(buffer.rdbuf()))
  {}
  ~Capture_cgal_messages()
  {
    std::cerr.rdbuf(cerr_buffer);
    std::clog.rdbuf(clog_buffer);
  }
};

} // namespace

int main(int argc, char** argv)
{
  std::ostream err(std::cerr.rdbuf());
  Capture_cgal_messages capture;
  std::string stage = "starting", written;
  const auto fail = [&](const std::string& what) {
    err << "orient_points: error" << what << (written.empty() ? std::string() : " (" + written + " written)")
        << std::endl;
    return 1;
  };
  try
  {
    const op::Options options = op::parse_options(argc, argv);
    if(options.help)
    {
      std::cout << op::help_text();
      return 0;
    }
    Tool_run run(options, err, capture.buffer, stage);
    try
    {
      run.run();
    }
    catch(...)
    {
      written = run.written();
      throw;
    }
    return 0;
  }
  catch(const op::Error& e)
  {
    return fail(": " + one_line(e.what()));
  }
  catch(const CGAL::Failure_exception& e)
  {
    // CGAL's message first when there is one, then the check and where it failed.
    const std::string where = e.filename() + ":" + std::to_string(e.line_number());
    const std::string message = one_line(e.message());
    const std::string check = e.expression().empty() ? std::string() : "check '" + e.expression() + "' failed in ";
    return fail(" while " + stage + ": CGAL: " + (message.empty() ? check + where : message + " (" + check + where + ")"));
  }
  catch(const std::bad_alloc&)
  {
    return fail(" while " + stage + ": out of memory");
  }
  catch(const std::exception& e)
  {
    return fail(" while " + stage + ": " + one_line(e.what()));
  }
}
