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
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/orient_by_contraction_visibility.h>
#include <CGAL/pca_estimate_normals.h>

#include "orient_points/help_text.h"
#include "orient_points/mst_each_piece.h"
#include "orient_points/normal_neighbors.h"
#include "orient_points/options.h"
#include "orient_points/orienter_parameters.h"
#include "orient_points/progress.h"
#include "orient_points/read_input.h"
#include "orient_points/reconstruct.h"
#include "orient_points/render.h"
#include "orient_points/staged_files.h"
#include "orient_points/thin.h"
#include "orient_points/unoriented.h"
#include "orient_points/write_output.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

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
using op::Concurrency;
using op::usable_normal;

namespace {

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
    op::check_not_input(o_.output, "OUTPUT", o_.input);
    if (!o_.reconstruct.empty())
      op::check_not_input(o_.reconstruct, "MESH", o_.input);
    if (!o_.render.empty())
      op::check_not_input(o_.render, "PICTURE", o_.input);
    output_temp_ = staged_.add(o_.output, "OUTPUT");
    mesh_temp_ = o_.reconstruct.empty() ? std::string() : staged_.add(o_.reconstruct, "MESH");
    picture_temp_ = o_.render.empty() ? std::string() : staged_.add(o_.render, "PICTURE");
    check_input_file(o_.input);
    if (o_.method == op::Method::contraction_visibility && !o_.viewpoints_file.empty())
      scanners_ = op::read_viewpoints(o_.viewpoints_file);
  }

  void read()
  {
    stage_ = "reading INPUT";
    const Stopwatch watch;
    bar_.start_untold("read");
    op::Input_points input = op::read_input(o_.input, chatter_);
    bar_.finish();
    if (o_.normals == op::Normals::input && !input.has_normals)
      throw op::Error("INPUT '" + o_.input + "' has no normals (--normals input needs them)" +
                      (input.columns_note.empty() ? std::string() : ": its " + input.columns_note));
    file_points_ = std::move(input.file_points);
    if (!o_.sensor_properties[0].empty())
      op::check_sensor_properties(file_points_, o_.sensor_properties, o_.input);
    if (!o_.scan_index_property.empty())
      op::check_scan_indices(file_points_, o_.scan_index_property, scanners_.size(), o_.input);
    const std::vector<std::string> properties = file_points_.base().properties();
    if (o_.confidence && std::count(properties.begin(), properties.end(), "confidence") > 0 &&
        !file_points_.property_map<int>("confidence").second)
      throw op::Error("INPUT '" + o_.input +
                      "' has a property \"confidence\" that is not an int: --confidence "
                      "would write a second one");
    size_ = input.size;
    // Points with finite coordinates are the work; the others are kept aside.
    work_ = std::move(input.finite);
    non_finite_ = std::move(input.non_finite);
    if (!o_.reconstruct.empty())
      op::check_reconstructible(op::positions(work_), "INPUT");
    log_.stage("read", watch.seconds(),
               std::to_string(size_) + " points " + (input.has_normals ? "with" : "without") + " normals from " +
                 o_.input +
                 (non_finite_.empty() ? std::string()
                                      : ", " + std::to_string(non_finite_.size()) + " with non-finite coordinates"));
    if (!input.columns_note.empty())
      log_.note("INPUT's " + input.columns_note);
  }

  /// --remove-outliers and --simplify, on the points with finite coordinates.
  void thin()
  {
    if (!o_.outlier_factor && !o_.simplify_factor)
      return;
    stage_ = "thinning";
    const Stopwatch watch;
    const std::string options =
      (o_.outlier_factor ? "--remove-outliers " + format_number(*o_.outlier_factor) : std::string()) +
      (o_.outlier_factor && o_.simplify_factor ? " and " : "") +
      (o_.simplify_factor ? "--simplify " + format_number(*o_.simplify_factor) : std::string());
    if (work_.size() < 25)
      throw op::Error(options + ": thinning needs at least 25 points with finite coordinates, INPUT has " +
                      std::to_string(work_.size()));
    bar_.start_untold("thin");
    const std::size_t finite_before = work_.size();
    std::string text;
    if (o_.outlier_factor)
      text = op::remove_outliers_beyond(work_, *o_.outlier_factor);
    if (o_.simplify_factor && work_.size() > 6)
      text += (text.empty() ? "" : "; ") + op::simplify_by_grid(work_, *o_.simplify_factor);
    bar_.finish();
    // What is left must still be a surface for the normals, as read_input() asks of INPUT.
    const std::size_t needed = o_.normals == op::Normals::jet ? 6 : 3;
    const std::vector<Point> left = op::positions(work_);
    if (left.size() < needed || op::internal::affine_dimension(left) < 2)
      throw op::Error(options + " left " + std::to_string(left.size()) + " of the " + std::to_string(finite_before) +
                      " points with finite coordinates, too few to span a surface (at least " +
                      std::to_string(needed) + " not on a line): use a larger factor");
    size_ = op::keep_only(size_, work_, non_finite_, file_points_);
    log_.stage("thin", watch.seconds(), text + ": " + std::to_string(size_) + " points left");
    if (!o_.reconstruct.empty())
      op::check_reconstructible(left, "the set of points left by thinning");
  }

  void estimate_normals()
  {
    stage_ = "estimating normals";
    const Stopwatch watch;
    if (o_.normals != op::Normals::input)
    {
      const std::size_t minimum = o_.normals == op::Normals::jet ? 6 : 3;
      if (work_.size() < minimum)
        throw op::Error(
          "INPUT '" + o_.input + "' has " + std::to_string(work_.size()) + " points with finite coordinates; " +
          (o_.normals == op::Normals::jet ? "jet fitting" : "PCA") + " needs " + std::to_string(minimum));
      bar_.start("normals");
      const std::size_t k = o_.normal_neighbors ? *o_.normal_neighbors : op::automatic_normal_neighbors(work_);
      const auto np = CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()).callback(progress());
      if (o_.normals == op::Normals::jet)
        CGAL::jet_estimate_normals<Concurrency>(work_, (unsigned int)k, np);
      else
        CGAL::pca_estimate_normals<Concurrency>(work_, (unsigned int)k, np);
      bar_.finish();
      log_.stage("normals", watch.seconds(),
                 std::string(o_.normals == op::Normals::jet ? "jet fitting" : "PCA") + ", " + std::to_string(k) +
                   " neighbours" + (o_.normal_neighbors ? "" : " (auto)"));
    }
    else
      log_.stage("normals", watch.seconds(), "the file's");
    for (Entry& e : work_)
      op::make_unit(std::get<1>(e));
  }

  void orient()
  {
    stage_ = "orienting normals";
    const Stopwatch watch;
    const std::size_t without_normal = std::size_t(
      std::count_if(work_.begin(), work_.end(), [](const Entry& e) { return !usable_normal(std::get<1>(e)); }));
    const std::size_t non_finite = non_finite_.size();
    const std::string text =
      o_.method == op::Method::contraction_visibility ? orient_by_contraction_visibility() : orient_otherwise();
    for (std::size_t i = 0; i < work_.size(); ++i)
    {
      if (i < oriented_)
        op::make_unit(std::get<1>(work_[i]));
      else
      {
        std::get<1>(work_[i]) = CGAL::NULL_VECTOR;
        std::get<3>(work_[i]) = 0;
      }
    }
    put_in_input_order();
    const std::size_t unoriented = size_ - oriented_;
    log_.stage("orient", watch.seconds(),
               text + ": " + std::to_string(oriented_) +
                 (o_.method == op::Method::none ? " kept, " : " oriented, ") + std::to_string(unoriented) +
                 " unoriented");
    if (unoriented > 0)
      log_.warning(op::unoriented_note(unoriented, non_finite, without_normal, o_.drop_unoriented));
  }

  /// Returns the orient stage's description.
  std::string orient_by_contraction_visibility()
  {
    bar_.start("orient");
    std::vector<int> votes(size_, 0);
    // By index in file_points_, as the entries (thinning renumbers both alike).
    const std::vector<Point> sensors =
      !o_.sensor_properties[0].empty()  ? op::sensor_positions(file_points_, o_.sensor_properties)
      : !o_.scan_index_property.empty() ? op::scanner_of_each_point(file_points_, o_.scan_index_property, scanners_)
                                        : std::vector<Point>();
    op::with_orienter_parameters(o_, scanners_, sensors, votes, progress(), [&](const auto& np) {
      const auto first_unoriented = CGAL::orient_by_contraction_visibility<Concurrency>(work_, np);
      oriented_ = std::size_t(first_unoriented - work_.begin());
    });
    bar_.finish();
    std::size_t voted = 0;
    for (Entry& e : work_)
      std::get<3>(e) = votes[std::get<2>(e)];
    for (std::size_t i = 0; i < oriented_; ++i)
      voted += std::get<3>(work_[i]) != 0 ? 1 : 0;
    std::string text = "contraction-visibility, " + std::to_string(o_.neighbors) + " neighbours, " +
                       (scanners_.empty() ? std::to_string(o_.viewpoint_count) + " viewpoints"
                                          : std::to_string(scanners_.size()) +
                                              (scanners_.size() == 1 ? " scanner position" : " scanner positions"));
    if (!o_.sensor_properties[0].empty())
      text += ", the scanner of each point from " + o_.sensor_properties[0] + ", " + o_.sensor_properties[1] + ", " +
              o_.sensor_properties[2];
    else if (!o_.scan_index_property.empty())
      text += ", the scanner of each point numbered by " + o_.scan_index_property;
    if (o_.closed_surfaces)
      text += ", every surface closed";
    if (oriented_ > 0)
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
    if (o_.method == op::Method::none)
      return "none (the normals are kept as they are)";
    std::size_t pieces = 0;
    if (oriented_ > 0)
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
    for (Entry& e : work_)
      points_[std::get<2>(e)] = std::move(e);
    for (Entry& e : non_finite_)
      points_[std::get<2>(e)] = std::move(e);
    std::vector<Entry>().swap(work_);
    std::vector<Entry>().swap(non_finite_);
  }

  void write_output()
  {
    stage_ = "writing OUTPUT";
    const Stopwatch watch;
    // file_points_ is INPUT in its order, as points_: the normals and votes go in place.
    op::put_normals(points_, o_.confidence, o_.drop_unoriented, file_points_);
    const std::string extension = op::internal::lower_extension(o_.output);
    bar_.start_untold("write");
    op::write_points(output_temp_, extension, file_points_, o_.ascii);
    bar_.finish();
    staged_.commit(o_.output);
    log_.stage("write", watch.seconds(),
               o_.output + ": " + op::output_summary(file_points_, extension, o_.ascii, o_.confidence));
  }

  void render()
  {
    if (o_.render.empty())
      return;
    stage_ = "rendering";
    const Stopwatch watch;
    // All the points with finite coordinates: the view and the frame are the same whatever the method.
    std::vector<op::Vec3> positions, normals;
    for (const Entry& e : points_)
    {
      const Point& p = std::get<0>(e);
      const Vector& n = std::get<1>(e);
      if (op::internal::finite(p))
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
    const op::Render_result r =
      op::render_points(positions, normals, op::splat_radii(positions), settings, picture_temp_);
    bar_.finish();
    staged_.commit(o_.render);
    log_.stage("render", watch.seconds(), o_.render + ": " + op::render_summary(r, o_.width, o_.height));
  }

  void reconstruct()
  {
    if (o_.reconstruct.empty())
      return;
    stage_ = "reconstructing the surface";
    const Stopwatch watch;
    typedef std::pair<Point, Vector> Pwn;
    const std::vector<Pwn> oriented = oriented_points();
    std::vector<Point> oriented_positions;
    oriented_positions.reserve(oriented.size());
    for (const Pwn& pn : oriented)
      oriented_positions.push_back(pn.first);
    op::check_reconstructible(oriented_positions, "the set of oriented points");
    const double spacing = CGAL::compute_average_spacing<Concurrency>(
      oriented, 6, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Pwn>()));
    CGAL::Surface_mesh<Point> mesh;
    chatter_.str("");
    bar_.start_untold("reconstruct");
    const bool reconstructed =
      op::poisson_reconstruction(oriented, CGAL::First_of_pair_property_map<Pwn>(),
                                 CGAL::Second_of_pair_property_map<Pwn>(), mesh, spacing, o_.mesh_resolution);
    if (!reconstructed || mesh.number_of_faces() == 0)
    {
      const std::string why = first_line(chatter_.str());
      throw op::Error("Poisson reconstruction failed" + (why.empty() ? std::string() : ": " + why));
    }
    double mean_distance = 0.;
    const std::size_t trimmed = op::trim_far_faces(mesh, oriented_positions, o_.trim * spacing, mean_distance);
    bar_.finish();
    if (mesh.number_of_faces() == 0)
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
    for (const Entry& e : points_)
      if (std::get<1>(e) != CGAL::NULL_VECTOR)
        oriented.emplace_back(std::get<0>(e), std::get<1>(e));
    return oriented;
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
  std::vector<Point> scanners_;   // --viewpoints-file
  std::size_t size_ = 0;          // INPUT's points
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
    if (options.help)
    {
      std::cout << op::help_text();
      return 0;
    }
    Tool_run run(options, err, capture.buffer, stage);
    try
    {
      run.run();
    }
    catch (...)
    {
      written = run.written();
      throw;
    }
    return 0;
  }
  catch (const op::Error& e)
  {
    return fail(": " + one_line(e.what()));
  }
  catch (const CGAL::Failure_exception& e)
  {
    // CGAL's message first when there is one, then the check and where it failed.
    const std::string where = e.filename() + ":" + std::to_string(e.line_number());
    const std::string message = one_line(e.message());
    const std::string check = e.expression().empty() ? std::string() : "check '" + e.expression() + "' failed in ";
    return fail(" while " + stage +
                ": CGAL: " + (message.empty() ? check + where : message + " (" + check + where + ")"));
  }
  catch (const std::bad_alloc&)
  {
    return fail(" while " + stage + ": out of memory");
  }
  catch (const std::exception& e)
  {
    return fail(" while " + stage + ": " + one_line(e.what()));
  }
}
