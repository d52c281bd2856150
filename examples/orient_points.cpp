// orient_points: orients the normals of a point set file with
// CGAL::orient_by_contraction_visibility() (or CGAL::mst_orient_normals()),
// and optionally reconstructs a surface (Poisson) and renders a picture.
//
//   orient_points INPUT -o OUTPUT [options]        (see --help)
//
// Stages: read, normals (jet / PCA / the file's), orient, write, reconstruct,
// render. Each prints one summary line with its time on stderr. Every file is
// written to a temporary beside its target and renamed only when all stages
// have succeeded (staged_files.h).
//
// Points whose normal cannot be oriented (non-finite coordinates, zero or
// non-finite normal) are written in place, in the input's order, with the
// normal 0 0 0; --drop-unoriented leaves them out. They are never passed to
// the reconstruction nor drawn.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/write_ply_points.h>
#include <CGAL/IO/write_xyz_points.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/orient_by_contraction_visibility.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/poisson_surface_reconstruction.h>
#include <CGAL/property_map.h>

#include "orient_points/options.h"
#include "orient_points/progress.h"
#include "orient_points/read_input.h"
#include "orient_points/render.h"
#include "orient_points/staged_files.h"

#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iterator>
#include <numeric>
#include <fstream>
#include <iostream>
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
using op::check_input_file;
using op::internal::affine_dimension;
using op::internal::first_line;
using op::internal::one_line;
typedef CGAL::Nth_of_tuple_property_map<0, Entry> Point_map;
typedef CGAL::Nth_of_tuple_property_map<1, Entry> Normal_map;
typedef CGAL::Nth_of_tuple_property_map<3, Entry> Confidence_map;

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

std::string format_seconds(double s)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%8.2f s", s);
  return buffer;
}

/// Seconds since construction.
struct Stopwatch
{
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double seconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

/// Summary lines for stderr (unless --quiet). They are kept until the run has
/// succeeded: a failed run prints its error line only.
struct Log
{
  bool quiet;
  std::string lines;
  void stage(const std::string& name, double seconds, const std::string& text)
  {
    if(quiet)
      return;
    std::string padded = name;
    padded.resize(std::max<std::size_t>(padded.size(), 11), ' ');
    lines += padded + format_seconds(seconds) + "   " + text + "\n";
  }
  void note(const std::string& text)
  {
    if(!quiet)
      lines += "note: " + text + "\n";
  }
  /// A note that --quiet keeps: data the user would otherwise not know about.
  void warning(const std::string& text) { lines += "note: " + text + "\n"; }
};

/// Refuses a target that is INPUT, by the same or another path: writing it would lose the input.
void check_not_input(const std::string& target, const std::string& what, const std::string& input)
{
  struct stat target_status, input_status;
  const bool same_file = ::stat(target.c_str(), &target_status) == 0 && ::stat(input.c_str(), &input_status) == 0 &&
                         target_status.st_dev == input_status.st_dev && target_status.st_ino == input_status.st_ino;
  if(target == input || same_file)
    throw op::Error(what + " '" + target + "' is INPUT; nothing was written");
}

std::vector<Point> read_viewpoints(const std::string& path)
{
  struct stat st;
  if(::stat(path.c_str(), &st) != 0 || S_ISDIR(st.st_mode))
    throw op::Error("cannot read --viewpoints-file '" + path + "': " +
                    (S_ISDIR(st.st_mode) ? std::string("it is a folder") : std::string(std::strerror(errno))));
  std::ifstream is(path);
  if(!is)
    throw op::Error("cannot read --viewpoints-file '" + path + "': " + std::strerror(errno));
  std::vector<Point> v;
  std::string line;
  for(std::size_t number = 1; std::getline(is, line); ++number)
  {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if(first == std::string::npos || line[first] == '#')
      continue;
    std::istringstream ls(line);
    double x, y, z;
    if(!(ls >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw op::Error("--viewpoints-file '" + path + "', line " + std::to_string(number) +
                      ": expected \"x y z\", got '" + one_line(line) + "'");
    v.emplace_back(x, y, z);
  }
  if(v.empty())
    throw op::Error("--viewpoints-file '" + path + "' holds no viewpoint");
  return v;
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

template <typename Mesh>
void write_mesh(const std::string& path, const std::string& extension, const Mesh& mesh, bool ascii)
{
  std::ofstream os(path, std::ios::binary);
  bool ok = bool(os);
  if(ok)
  {
    if(extension == "off")
      ok = CGAL::IO::write_OFF(os, mesh, CGAL::parameters::stream_precision(17));
    else if(extension == "obj")
      ok = CGAL::IO::write_OBJ(os, mesh, CGAL::parameters::stream_precision(17));
    else
    {
      if(ascii)
        CGAL::IO::set_ascii_mode(os);
      else
        CGAL::IO::set_binary_mode(os);
      ok = CGAL::IO::write_PLY(os, mesh, CGAL::parameters::stream_precision(17));
    }
    os.close();
    ok = ok && bool(os);
  }
  if(!ok)
    throw op::Error("cannot write MESH: " + std::string(std::strerror(errno)));
}

void write_points(const std::string& path, const std::string& extension, const std::vector<Entry>& points,
                  bool ascii, bool confidence)
{
  std::ofstream os(path, std::ios::binary);
  bool ok = bool(os);
  if(ok)
  {
    if(extension == "ply")
    {
      if(ascii)
      {
        CGAL::IO::set_ascii_mode(os);
        os.precision(17);
      }
      else
        CGAL::IO::set_binary_mode(os);
      if(confidence)
        ok = CGAL::IO::write_PLY_with_properties(
          os, points, CGAL::IO::make_ply_point_writer(Point_map()), CGAL::IO::make_ply_normal_writer(Normal_map()),
          std::make_pair(Confidence_map(), CGAL::IO::PLY_property<int>("confidence")));
      else
        ok = CGAL::IO::write_PLY_with_properties(os, points, CGAL::IO::make_ply_point_writer(Point_map()),
                                                 CGAL::IO::make_ply_normal_writer(Normal_map()));
    }
    else
      ok = CGAL::IO::write_XYZ(
        os, points, CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()).stream_precision(17));
    os.close();
    ok = ok && bool(os);
  }
  if(!ok)
    throw op::Error("cannot write OUTPUT: " + std::string(std::strerror(errno)));
}

/// Splat radius of each point: 0.8 times the distance to its 6th nearest
/// neighbour, so that discs close the gaps of uneven samplings too.
std::vector<double> splat_radii(const std::vector<op::Vec3>& points)
{
  typedef CGAL::Search_traits_3<Kernel> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  std::vector<Point> cgal_points;
  cgal_points.reserve(points.size());
  for(const op::Vec3& p : points)
    cgal_points.emplace_back(p[0], p[1], p[2]);
  Search::Tree tree(cgal_points.begin(), cgal_points.end());
  tree.build();
  std::vector<double> radii(points.size(), 0.);
  const unsigned k = 7; // the point itself and 6 neighbours
  for(std::size_t i = 0; i < cgal_points.size(); ++i)
  {
    Search search(tree, cgal_points[i], k);
    double farthest = 0.;
    for(const auto& neighbour : search)
      farthest = std::max(farthest, neighbour.second);
    radii[i] = 0.8 * std::sqrt(farthest);
  }
  return radii;
}

/// The connected pieces of the graph linking each point to its k nearest
/// neighbours: the piece of each entry, named by one of its entries.
std::vector<std::size_t> neighbour_pieces(const std::vector<Entry>& entries, unsigned k)
{
  typedef CGAL::Orient_by_contraction_visibility::internal::Point_index_search Search;
  std::vector<Point> points;
  points.reserve(entries.size());
  for(const Entry& e : entries)
    points.push_back(std::get<0>(e));
  const Search::Point_of_index point_of_index = CGAL::make_property_map(std::as_const(points));
  Search::Tree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(points.size()),
                    Search::Tree::Splitter(), Search::Traits(point_of_index));
  tree.build();
  // Union-find over the points, with path halving.
  std::vector<std::size_t> parent(points.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  const auto root = [&parent](std::size_t i) {
    while(parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  };
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    Search::Knn_search search(tree, points[i], k + 1, 0, true, Search::Distance(point_of_index));
    for(const auto& neighbour : search)
      parent[root(neighbour.first)] = root(i);
  }
  std::vector<std::size_t> piece(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
    piece[i] = root(i);
  return piece;
}

/// CGAL::mst_orient_normals() alone orients only the part of its neighbour
/// graph that holds its seed, the highest point. Here each connected piece of
/// the k-nearest-neighbour graph gets its own calls, on what is left of it
/// until all of it is oriented (the tree's graph keeps fewer edges than the
/// pieces'), as users of mst_orient_normals do by hand. Returns the number of
/// points oriented, which `entries` then begin with, and the number of pieces.
std::size_t mst_orient_each_piece(std::vector<Entry>& entries, unsigned k, std::size_t& number_of_pieces)
{
  const std::vector<std::size_t> piece = neighbour_pieces(entries, k);
  std::vector<std::vector<Entry>> pieces;
  std::vector<std::size_t> index_of_piece(entries.size(), std::size_t(-1));
  for(std::size_t i = 0; i < entries.size(); ++i)
  {
    std::size_t& index = index_of_piece[piece[i]];
    if(index == std::size_t(-1))
    {
      index = pieces.size();
      pieces.emplace_back();
    }
    pieces[index].push_back(std::move(entries[i]));
  }
  number_of_pieces = pieces.size();
  std::vector<Entry> oriented, unoriented;
  oriented.reserve(entries.size());
  for(std::vector<Entry>& rest : pieces)
    while(!rest.empty())
    {
      const auto first_unoriented =
        CGAL::mst_orient_normals(rest, k, CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()));
      if(first_unoriented == rest.begin())
      {
        std::move(rest.begin(), rest.end(), std::back_inserter(unoriented));
        break;
      }
      std::move(rest.begin(), first_unoriented, std::back_inserter(oriented));
      rest.erase(rest.begin(), first_unoriented);
    }
  const std::size_t count = oriented.size();
  std::move(unoriented.begin(), unoriented.end(), std::back_inserter(oriented));
  entries = std::move(oriented);
  return count;
}

/// CGAL::poisson_surface_reconstruction_delaunay() of CGAL 5.5 with its
/// default parameters, plus the check it lacks: when the surface mesher
/// finds no facet, CGAL's facets_in_complex_2_to_triangle_mesh() reads an
/// empty set and crashes; here the reconstruction fails instead.
template <typename PointRange, typename PointMap, typename NormalMap>
bool poisson_reconstruction(const PointRange& points, PointMap point_map, NormalMap normal_map,
                            CGAL::Surface_mesh<Point>& mesh, double spacing)
{
  typedef CGAL::Poisson_reconstruction_function<Kernel> Function;
  typedef CGAL::Surface_mesher::Surface_mesh_default_triangulation_3_generator<Kernel>::Type Triangulation;
  typedef CGAL::Surface_mesh_complex_2_in_triangulation_3<Triangulation> C2t3;
  typedef CGAL::Implicit_surface_3<Kernel, Function> Surface;
  const double sm_angle = 20., sm_radius = 30., sm_distance = 0.375; // CGAL's defaults

  Function function(points.begin(), points.end(), point_map, normal_map);
  if(!function.compute_implicit_function())
    return false;
  const Point inner_point = function.get_inner_point();
  const Kernel::Sphere_3 bounding_sphere = function.bounding_sphere();
  const double radius = std::sqrt(bounding_sphere.squared_radius());
  const double sm_sphere_radius = 5. * radius;
  const double sm_dichotomy_error = sm_distance * spacing / 1000.;
  const Surface surface(function, Kernel::Sphere_3(inner_point, sm_sphere_radius * sm_sphere_radius),
                        sm_dichotomy_error / sm_sphere_radius);
  const CGAL::Surface_mesh_default_criteria_3<Triangulation> criteria(sm_angle, sm_radius * spacing,
                                                                      sm_distance * spacing);
  Triangulation triangulation;
  C2t3 c2t3(triangulation);
  CGAL::make_surface_mesh(c2t3, surface, criteria, CGAL::Manifold_with_boundary_tag());
  if(triangulation.number_of_vertices() == 0 || c2t3.number_of_facets() == 0)
    return false;
  CGAL::facets_in_complex_2_to_triangle_mesh(c2t3, mesh);
  return true;
}

std::string current_stage = "starting";

int run(const op::Options& o, std::ostream& err, std::ostringstream& chatter)
{
  Log log{o.quiet, std::string()};
  op::Progress_bar bar(err, !o.quiet);
  const std::function<bool(double)> progress = [&bar](double x) {
    bar.update(x);
    return true;
  };

  // Everything that can be checked before the work: targets can be created,
  // the input can be opened, the viewpoints file parses.
  check_not_input(o.output, "OUTPUT", o.input);
  if(!o.reconstruct.empty())
    check_not_input(o.reconstruct, "MESH", o.input);
  if(!o.render.empty())
    check_not_input(o.render, "PICTURE", o.input);
  op::Staged_files staged;
  const std::string output_ext = op::internal::lower_extension(o.output);
  const std::string output_temp = staged.add(o.output, "OUTPUT");
  const std::string mesh_temp = o.reconstruct.empty() ? std::string() : staged.add(o.reconstruct, "MESH");
  const std::string picture_temp = o.render.empty() ? std::string() : staged.add(o.render, "PICTURE");
  check_input_file(o.input);
  std::vector<Point> scanners;
  if(o.method == op::Method::contraction_visibility && !o.viewpoints_file.empty())
    scanners = read_viewpoints(o.viewpoints_file);

  // read
  current_stage = "reading INPUT";
  Stopwatch watch;
  op::Input_points input = op::read_input(o.input, chatter);
  const bool file_has_normals = input.has_normals;
  if(o.normals == op::Normals::input && !file_has_normals)
    throw op::Error("INPUT '" + o.input + "' has no normals (--normals input needs them)");
  const std::size_t n = input.size;
  // Points with finite coordinates are the work; the others are kept aside.
  std::vector<Entry> work = std::move(input.finite);
  std::vector<Entry> non_finite = std::move(input.non_finite);
  log.stage("read", watch.seconds(),
            std::to_string(n) + " points " + (file_has_normals ? "with" : "without") + " normals from " + o.input +
              (non_finite.empty() ? std::string() : ", " + std::to_string(non_finite.size()) +
                                                      " with non-finite coordinates"));

  // normals
  current_stage = "estimating normals";
  watch = Stopwatch();
  if(o.normals != op::Normals::input)
  {
    const std::size_t minimum = o.normals == op::Normals::jet ? 6 : 3;
    if(work.size() < minimum)
      throw op::Error("INPUT '" + o.input + "' has " + std::to_string(work.size()) + " points with finite "
                      "coordinates; " + (o.normals == op::Normals::jet ? "jet fitting" : "PCA") + " needs " +
                      std::to_string(minimum));
    bar.start("normals");
    const auto np = CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()).callback(progress);
    if(o.normals == op::Normals::jet)
      CGAL::jet_estimate_normals<Concurrency>(work, (unsigned int)o.normal_neighbors, np);
    else
      CGAL::pca_estimate_normals<Concurrency>(work, (unsigned int)o.normal_neighbors, np);
    bar.finish();
    log.stage("normals", watch.seconds(),
              std::string(o.normals == op::Normals::jet ? "jet fitting" : "PCA") + ", " +
                std::to_string(o.normal_neighbors) + " neighbours");
  }
  else
    log.stage("normals", watch.seconds(), "the file's");
  for(Entry& e : work)
    if(usable_normal(std::get<1>(e)))
      std::get<1>(e) = unit(std::get<1>(e));

  // orient
  current_stage = "orienting normals";
  watch = Stopwatch();
  std::size_t oriented = 0; // work[0, oriented) are oriented
  std::string orient_text;
  if(o.method == op::Method::contraction_visibility)
  {
    bar.start("orient");
    std::vector<int> votes(n, 0);
    const auto np = CGAL::parameters::number_of_neighbors(o.neighbors)
                      .point_map(Point_map())
                      .normal_map(Normal_map())
                      .confidence_map(Vote_map{&votes})
                      .number_of_viewcube_viewpoints(o.viewpoint_count)
                      .attraction_weight(o.attraction_weight)
                      .hpr_radius_exponent(o.hpr_exponent)
                      .confidence_weight_scales(o.confidence_scales)
                      .maximum_number_of_solved_points(o.solved_points)
                      .callback(progress);
    with_optional_parameters(np, o, scanners, [&](const auto& full_np) {
      const auto first_unoriented = CGAL::orient_by_contraction_visibility<Concurrency>(work, full_np);
      oriented = std::size_t(first_unoriented - work.begin());
    });
    bar.finish();
    std::size_t voted = 0;
    for(Entry& e : work)
      std::get<3>(e) = votes[std::get<2>(e)];
    for(std::size_t i = 0; i < oriented; ++i)
      voted += std::get<3>(work[i]) != 0 ? 1 : 0;
    orient_text = "contraction-visibility, " + std::to_string(o.neighbors) + " neighbours, " +
                  (scanners.empty() ? std::to_string(o.viewpoint_count) + " viewpoints"
                                    : std::to_string(scanners.size()) +
                                        (scanners.size() == 1 ? " scanner position" : " scanner positions"));
    if(!o.quiet && oriented > 0)
      orient_text += " (" + std::to_string(voted) + " points got a non-zero vote)";
  }
  else
  {
    // Only points with a usable normal take part; the rest are unoriented.
    const auto usable_end = std::stable_partition(work.begin(), work.end(),
                                                  [](const Entry& e) { return usable_normal(std::get<1>(e)); });
    oriented = std::size_t(usable_end - work.begin());
    std::size_t pieces = 0;
    if(o.method == op::Method::mst && oriented > 0)
    {
      std::vector<Entry> usable(std::make_move_iterator(work.begin()), std::make_move_iterator(usable_end));
      oriented = mst_orient_each_piece(usable, (unsigned int)o.mst_neighbors, pieces);
      std::move(usable.begin(), usable.end(), work.begin());
    }
    orient_text = o.method == op::Method::mst
                    ? "mst, " + std::to_string(o.mst_neighbors) + " neighbours, " + std::to_string(pieces) +
                        (pieces == 1 ? " piece" : " pieces (each its own tree)")
                    : std::string("none (the normals are kept as they are)");
  }
  for(std::size_t i = 0; i < work.size(); ++i)
  {
    if(i < oriented)
      std::get<1>(work[i]) = unit(std::get<1>(work[i]));
    else
    {
      std::get<1>(work[i]) = CGAL::NULL_VECTOR;
      std::get<3>(work[i]) = 0;
    }
  }
  const std::size_t unoriented = n - oriented;
  log.stage("orient", watch.seconds(),
            orient_text + ": " + std::to_string(oriented) +
              (o.method == op::Method::none ? " kept, " : " oriented, ") + std::to_string(unoriented) +
              " unoriented");
  if(unoriented > 0)
    log.warning(std::to_string(unoriented) + " point" + (unoriented > 1 ? "s" : "") +
             " could not be oriented (non-finite coordinates, zero or non-finite normal): " +
             (o.drop_unoriented ? "left out of OUTPUT (--drop-unoriented)"
                                : "written in place with the normal 0 0 0 (--drop-unoriented leaves them out)"));

  // The oriented points, for the reconstruction and the picture.
  std::vector<std::pair<Point, Vector>> oriented_points;
  if(!o.reconstruct.empty() || !o.render.empty())
  {
    oriented_points.reserve(oriented);
    for(std::size_t i = 0; i < oriented; ++i)
      oriented_points.emplace_back(std::get<0>(work[i]), std::get<1>(work[i]));
  }

  // write, in INPUT's order
  current_stage = "writing OUTPUT";
  watch = Stopwatch();
  {
    std::vector<Entry> output(n);
    std::vector<char> keep(n, o.drop_unoriented ? 0 : 1);
    for(std::size_t i = 0; i < work.size(); ++i)
    {
      const std::size_t index = std::get<2>(work[i]);
      if(i < oriented)
        keep[index] = 1;
      output[index] = std::move(work[i]);
    }
    std::vector<Entry>().swap(work);
    for(Entry& e : non_finite)
      output[std::get<2>(e)] = std::move(e);
    if(o.drop_unoriented)
    {
      std::size_t j = 0;
      for(std::size_t i = 0; i < n; ++i)
        if(keep[i])
          output[j++] = std::move(output[i]);
      output.resize(j);
    }
    write_points(output_temp, output_ext, output, o.ascii, o.confidence);
    log.stage("write", watch.seconds(),
              o.output + ": " +
                (output_ext == "ply" ? std::string(o.ascii ? "ASCII" : "binary") + " PLY" : std::string("text")) +
                ", " + std::to_string(output.size()) + " points with normals" +
                (o.confidence ? " and confidence" : ""));
  }

  // reconstruct
  if(!o.reconstruct.empty())
  {
    current_stage = "reconstructing the surface";
    watch = Stopwatch();
    if(oriented_points.size() < 10)
      throw op::Error("too few oriented points (" + std::to_string(oriented_points.size()) + ") to reconstruct");
    {
      std::vector<Point> positions;
      positions.reserve(oriented_points.size());
      for(const auto& pn : oriented_points)
        positions.push_back(pn.first);
      if(affine_dimension(positions) < 3) // CGAL's Poisson solver crashes on a flat point set
        throw op::Error("the oriented points are coplanar: Poisson reconstruction needs points around a volume");
    }
    const double spacing = CGAL::compute_average_spacing<Concurrency>(
      oriented_points, 6, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<Point, Vector>>()));
    CGAL::Surface_mesh<Point> mesh;
    chatter.str("");
    typedef std::pair<Point, Vector> Pwn;
    if(!poisson_reconstruction(oriented_points, CGAL::First_of_pair_property_map<Pwn>(),
                               CGAL::Second_of_pair_property_map<Pwn>(), mesh, spacing) ||
       mesh.number_of_faces() == 0)
    {
      const std::string why = first_line(chatter.str());
      throw op::Error("Poisson reconstruction failed" + (why.empty() ? std::string() : ": " + why));
    }
    write_mesh(mesh_temp, op::internal::lower_extension(o.reconstruct), mesh, o.ascii);
    log.stage("reconstruct", watch.seconds(),
              o.reconstruct + ": Poisson, " + std::to_string(mesh.number_of_vertices()) + " vertices, " +
                std::to_string(mesh.number_of_faces()) + " faces (average spacing " +
                std::to_string(spacing) + ")");
  }

  // render
  if(!o.render.empty())
  {
    current_stage = "rendering";
    watch = Stopwatch();
    std::vector<op::Vec3> positions, normals;
    positions.reserve(oriented_points.size());
    normals.reserve(oriented_points.size());
    for(const auto& pn : oriented_points)
    {
      positions.push_back({{pn.first.x(), pn.first.y(), pn.first.z()}});
      normals.push_back({{pn.second.x(), pn.second.y(), pn.second.z()}});
    }
    op::Render_settings settings;
    settings.width = o.width;
    settings.height = o.height;
    settings.view = o.view;
    settings.up = o.up;
    const op::Render_result r =
      op::render_points(positions, normals, splat_radii(positions), settings, picture_temp);
    char text[256];
    const std::size_t covered = r.front_pixels + r.back_pixels;
    std::snprintf(text, sizeof(text), "%dx%d, view %.3g,%.3g,%.3g, %.1f %% of the covered pixels back-facing",
                  o.width, o.height, r.view[0], r.view[1], r.view[2],
                  covered ? 100. * double(r.back_pixels) / double(covered) : 0.);
    log.stage("render", watch.seconds(), o.render + ": " + text);
  }

  current_stage = "renaming the files";
  staged.commit();
  err << log.lines << std::flush;
  return 0;
}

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
  try
  {
    const op::Options options = op::parse_options(argc, argv);
    if(options.help)
    {
      std::cout << op::help_text();
      return 0;
    }
    return run(options, err, capture.buffer);
  }
  catch(const op::Error& e)
  {
    err << "orient_points: error: " << one_line(e.what()) << std::endl;
  }
  catch(const CGAL::Failure_exception& e)
  {
    err << "orient_points: error while " << current_stage << ": CGAL "
        << (e.expression().empty() ? std::string() : "check '" + e.expression() + "' failed")
        << (e.message().empty() ? std::string() : " (" + one_line(e.message()) + ")") << " in " << e.filename()
        << ":" << e.line_number() << std::endl;
  }
  catch(const std::bad_alloc&)
  {
    err << "orient_points: error while " << current_stage << ": out of memory" << std::endl;
  }
  catch(const std::exception& e)
  {
    err << "orient_points: error while " << current_stage << ": " << one_line(e.what()) << std::endl;
  }
  return 1;
}
