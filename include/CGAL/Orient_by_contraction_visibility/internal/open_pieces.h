// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// After step 5, with the default viewpoints: pieces seen from both sides.
//
// A closed surface is seen by each viewpoint from outside only: the views
// that see a point lie in front of its tangent plane. An open sheet (a
// one-sided scan, a terrain, a facade) is seen by the viewcube from both
// sides, and the paper's votes of each side say "my side is the outside";
// the smoothing then follows whichever side voted where, and the piece comes
// out in patches. Under noise each view sees few points, and only on the
// near face of the noise layer: a point seen by few views directly is
// counted by the views that see its neighbourhood. On such a piece the votes
// are replaced by facing votes
// (scanner_votes.h) of the viewpoints on one side of its mean plane, the
// upper side (+z first, as mst_orient_normals() turns its seed up), which
// orient it consistently; after the smoothing it is turned to its convex
// side where it has one, since the contraction, like the centroid of each
// point's neighbours, moves a surface toward its concave side and the
// outside of a scanned object is convex.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_OPEN_PIECES_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_OPEN_PIECES_H

#include <CGAL/Orient_by_contraction_visibility/internal/neighborhoods.h>
#include <CGAL/Orient_by_contraction_visibility/internal/visibility_voting.h>

#include <Eigen/Eigenvalues>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// A piece is open when more than this share of the views that see its
/// points (each point counting its smaller side) see them from behind
/// (figures in doc/tuning.md, "Pieces seen from both sides"). The views of
/// the normals' ends see less of a one-sided scan from behind than those of
/// the contracted points (`hippo1.ply`'s main piece: 0.219 against 0.243):
/// they take a lower share ("The two ends of each point's normal").
constexpr double open_piece_two_sided_share = 0.22;
constexpr double open_piece_two_sided_share_of_normal_ends = 0.2;

/// A piece seen from behind in more than this share of its sightings is
/// read both ways, as closed and as open, and keeps the reading whose
/// reliable edges disagree less (consistency_selection.h); as many
/// disagreements keep the reading of the threshold above. Where a spanning
/// tree disagrees on far fewer, its orientation replaces the reading kept
/// (undecided_pieces.h). Under noise a sheet is a layer that each view sees
/// on its near face only: at 30K points and 1 % noise sheets read 0.19-0.30,
/// closed shapes at most 0.14 (0.08 clean, 0.17 at 3 %; at 3,000 points and
/// 1 %, up to 0.24), and either reading can split a piece into the two faces
/// of its layer (doc/tuning.md, "Pieces read both ways").
constexpr double open_piece_candidate_share = 0.15;

/// The pieces whose share (Sides_seen::two_sided_shares()) is above `threshold`.
inline std::vector<char> pieces_above(const std::vector<double>& shares, double threshold)
{
  std::vector<char> above(shares.size());
  for (std::size_t c = 0; c < shares.size(); ++c)
    above[c] = shares[c] > threshold;
  return above;
}

/// Views closer than this cosine to a point's tangent plane see it at a
/// grazing angle and tell neither side.
constexpr double grazing_cosine = 0.2;

/// A point seen directly by fewer views than this (outside the grazing
/// band) is counted by the views that see it or a point at most
/// `open_piece_rings` graph edges away: under noise the two sides of a sheet
/// are the two faces of its noise layer, a few edges apart, and each view
/// sees only the near one. Points seen well keep their own views, so the
/// thin parts of closed shapes, whose faces are also a few edges apart, are
/// not mistaken for sheets.
constexpr int direct_sightings_enough = 2;
constexpr std::size_t open_piece_rings = 3;

/// The grazing band of the views of a neighbourhood (about 45 degrees): a
/// noisy normal tilts that much.
constexpr double neighbourhood_grazing_cosine = 0.7;

/// An open piece that its contraction (or its neighbours' centroids) moves
/// more than this share (of the moves along its normals) toward the side it
/// faces is turned around.
constexpr double concave_share = 0.1;

/// The least-squares plane of a piece: its centroid, its normal (turned to
/// +z, then +y, then +x on a tie), two directions spanning it, and how thin
/// the piece is across it: sqrt(smallest / middle eigenvalue of the
/// covariance of its points), 0 for a plane, 1 where no direction is thinner.
struct Piece_plane
{
  Point centroid = CGAL::ORIGIN;
  Vector normal = Vector(0., 0., 1.), first = Vector(1., 0., 0.), second = Vector(0., 1., 0.);
  double thinness = 1.;
};

/// The least-squares plane of each piece of `component`.
inline std::vector<Piece_plane> piece_planes(const std::vector<Point>& points,
                                             const std::vector<std::size_t>& component,
                                             std::size_t number_of_components)
{
  std::vector<Eigen::Vector3d> sum(number_of_components, Eigen::Vector3d::Zero());
  std::vector<double> count(number_of_components, 0.);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    sum[component[i]] += Eigen::Vector3d(points[i].x(), points[i].y(), points[i].z());
    count[component[i]] += 1.;
  }
  std::vector<Eigen::Matrix3d> covariance(number_of_components, Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const std::size_t c = component[i];
    const Eigen::Vector3d d = Eigen::Vector3d(points[i].x(), points[i].y(), points[i].z()) - sum[c] / count[c];
    covariance[c] += d * d.transpose();
  }
  const auto vector = [](const Eigen::Vector3d& v) { return Vector(v.x(), v.y(), v.z()); };
  std::vector<Piece_plane> planes(number_of_components);
  for (std::size_t c = 0; c < number_of_components; ++c)
  {
    Piece_plane& plane = planes[c];
    const Eigen::Vector3d centroid = count[c] > 0. ? Eigen::Vector3d(sum[c] / count[c]) : Eigen::Vector3d::Zero();
    plane.centroid = Point(centroid.x(), centroid.y(), centroid.z());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance[c]);
    Eigen::Vector3d normal = eigen.eigenvectors().col(0);
    for (int axis = 2; axis >= 0; --axis)
      if (normal[axis] != 0.)
      {
        if (normal[axis] < 0.)
          normal = -normal;
        break;
      }
    plane.normal = vector(normal);
    plane.first = vector(eigen.eigenvectors().col(1));
    plane.second = vector(eigen.eigenvectors().col(2));
    const double smallest = (std::max)(0., eigen.eigenvalues()[0]), middle = eigen.eigenvalues()[1];
    if (middle > 0.)
      plane.thinness = std::sqrt(smallest / middle);
  }
  return planes;
}

/// A piece thinner than this across its mean plane (Piece_plane::thinness)
/// and lying in a single layer over it (single_layer_pieces()) is open, and
/// a spanning tree may replace its reading (undecided_pieces.h). Read as
/// closed too, such a sheet under noise (3 %) kept the closed reading, which
/// splits its noise layer into a top and a bottom (half its points wrong),
/// because that reading leaves fewer reliable edges disagreeing. The
/// flattest closed meshes of CGAL's data are 0.25-0.34 (`knot2`, `turbine`,
/// `cactus`, `man`), CGAL's airborne `b9_training.ply` 0.23, flat sheets
/// under noise 0.01-0.3 (doc/tuning.md, "Flat pieces in one layer").
constexpr double flat_piece_thinness = 0.3;

/// Over the mean plane of a flat piece, the cells (squares of this many mean
/// neighbour distances) of at least `layer_cell_points` points are split at
/// the largest gap between their heights that leaves two on either side; a
/// cell holds two layers when that gap is `layer_gap_ratio` times the mean of
/// the others. A closed shape crosses every column over its plane twice, so
/// most of its cells hold two layers (0.33-0.97 on CGAL's flattest closed
/// meshes, clean to 3 % noise, 30K and 3K points); a sheet seen from one side,
/// one: its cells hold two where roofs meet the ground or trees stand over it
/// (0.28 on `b9_training.ply`), and under noise (0.10-0.29).
constexpr double layer_cell_size = 2.;
constexpr std::size_t layer_cell_points = 6;
constexpr double layer_gap_ratio = 5.;
constexpr double single_layer_share = 0.3;
/// Fewer cells than this tell nothing about a piece's layers.
constexpr std::size_t layer_cells_enough = 10;

/// The flat pieces (thinner than flat_piece_thinness) of which fewer than
/// `single_layer_share` of the cells hold two layers over the mean plane;
/// `extent` is the mean distance to the neighbours. A gap below a millionth
/// of a cell is the rounding of a plane's heights, no layer.
inline std::vector<char> single_layer_pieces(const std::vector<Point>& points,
                                             const std::vector<std::size_t>& component,
                                             const std::vector<Piece_plane>& planes, double extent)
{
  const std::size_t number_of_components = planes.size();
  std::vector<char> single(number_of_components, 0);
  const double cell = layer_cell_size * extent;
  if (!(cell > 0.) || !std::isfinite(cell))
    return single;
  // Each point of a flat piece in its cell: (piece, cell row, cell column, height); the index of a
  // cell beyond 1e15 cells (an extent tiny against the piece) is clamped to stay a long.
  typedef std::tuple<std::size_t, long, long, double> Cell_height;
  const auto cell_index = [cell](double coordinate) {
    return long((std::max)(-1e15, (std::min)(1e15, std::floor(coordinate / cell))));
  };
  std::vector<Cell_height> heights;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const Piece_plane& plane = planes[component[i]];
    if (!(plane.thinness < flat_piece_thinness))
      continue;
    const Vector d = points[i] - plane.centroid;
    heights.emplace_back(component[i], cell_index(d * plane.first), cell_index(d * plane.second), d * plane.normal);
  }
  std::sort(heights.begin(), heights.end());
  std::vector<std::size_t> cells(number_of_components, 0), two_layers(number_of_components, 0);
  for (std::size_t first = 0; first < heights.size();)
  {
    std::size_t last = first + 1;
    while (last < heights.size() && std::get<0>(heights[last]) == std::get<0>(heights[first]) &&
           std::get<1>(heights[last]) == std::get<1>(heights[first]) &&
           std::get<2>(heights[last]) == std::get<2>(heights[first]))
      ++last;
    const std::size_t m = last - first;
    if (m >= layer_cell_points)
    {
      const auto height = [&](std::size_t k) { return std::get<3>(heights[first + k]); };
      double largest = 0.;
      for (std::size_t k = 2; k + 1 < m; ++k)
        largest = (std::max)(largest, height(k) - height(k - 1));
      const double mean_of_others = (height(m - 1) - height(0) - largest) / double(m - 2);
      const std::size_t c = std::get<0>(heights[first]);
      ++cells[c];
      if (largest > layer_gap_ratio * mean_of_others && largest > 1e-6 * cell)
        ++two_layers[c];
    }
    first = last;
  }
  for (std::size_t c = 0; c < number_of_components; ++c)
    single[c] = cells[c] >= layer_cells_enough && double(two_layers[c]) < single_layer_share * double(cells[c]);
  return single;
}

/// On an open piece each upper view's facing vote counts as this many of the
/// paper's views, where a scanner's counts as all the viewpoints agreeing:
/// pinned that hard, a point seen at a grazing angle or with a tilted noisy
/// normal holds its patch against the smoothing (`b9_training.ply` 91.04 %
/// up with 14, 96.9-98.9 % with 2 to 7; doc/tuning.md, "Flat pieces in one
/// layer").
constexpr double open_piece_facing_views = 3.;

/// Records, while the views are voted, which views see each point, then
/// counts from which side they see it, and the facing votes of the views on
/// the upper side of each piece.
class Sides_seen
{
  /// One bit per view: the viewcube has at most 26.
  typedef std::uint32_t View_set;

public:
  static constexpr std::size_t maximum_number_of_views = 32;

  Sides_seen(const std::vector<Point>& points, const std::vector<Vector>& normals, const Neighbor_graph& graph,
             const std::vector<std::size_t>& component, std::size_t number_of_components,
             const std::vector<Point>& viewpoints)
    : m_points(points), m_normals(normals), m_graph(graph), m_component(component), m_viewpoints(viewpoints),
      m_seen_by(points.size(), 0), m_directly(points.size()), m_around(points.size()),
      m_upper_facing(points.size(), 0), m_planes(piece_planes(points, component, number_of_components))
  {
    CGAL_precondition(viewpoints.size() <= maximum_number_of_views);
  }

  /// One view's visibility of the two images of the points (as
  /// visibility_votes() marks them): a point is seen when either image is.
  void add_view(std::size_t view, const std::vector<char>& visible)
  {
    const std::size_t n = m_points.size();
    const View_set bit = View_set(1) << view;
    for (std::size_t i = 0; i < n; ++i)
      if (visible[i] || visible[n + i])
        m_seen_by[i] |= bit;
  }

  /// The share of each piece's sightings that see it from behind (each
  /// point counting its smaller side), once every view is added; call once.
  std::vector<double> two_sided_shares()
  {
    count_sides();
    const std::size_t number_of_components = m_planes.size();
    std::vector<double> behind(number_of_components, 0.), seen(number_of_components, 0.);
    for (std::size_t i = 0; i < m_points.size(); ++i)
    {
      const Sides& sides = m_directly.sightings(i) >= direct_sightings_enough ? m_directly : m_around;
      behind[m_component[i]] += double((std::min)(sides.front[i], sides.back[i]));
      seen[m_component[i]] += double(sides.sightings(i));
    }
    std::vector<double> share(number_of_components, 0.);
    for (std::size_t c = 0; c < number_of_components; ++c)
      if (seen[c] > 0.)
        share[c] = behind[c] / seen[c];
    return share;
  }

  /// The least-squares plane of each piece.
  const std::vector<Piece_plane>& planes() const { return m_planes; }

  /// On the points of the pieces flagged in `open`, `weight` times the
  /// facing votes of the views on the piece's upper side replace the side
  /// votes.
  void vote_from_upper_side(const std::vector<char>& open, double weight, std::vector<double>& side) const
  {
    for (std::size_t i = 0; i < side.size(); ++i)
      if (open[m_component[i]])
        side[i] = weight * double(m_upper_facing[i]);
  }

private:
  /// The views from in front of and behind each point's tangent plane.
  struct Sides
  {
    explicit Sides(std::size_t n) : front(n, 0), back(n, 0) {}
    void add(std::size_t i, double cosine, double grazing)
    {
      if (cosine > grazing)
        ++front[i];
      else if (cosine < -grazing)
        ++back[i];
    }
    int sightings(std::size_t i) const { return front[i] + back[i]; }
    std::vector<int> front, back;
  };

  /// Each point's sides as its own views see it (`m_directly`) and as the
  /// views that see it or a point at most `open_piece_rings` graph edges away
  /// see it (`m_around`, and the upper views' facing votes).
  void count_sides()
  {
    const std::size_t n = m_points.size();
    std::vector<View_set> around = m_seen_by, grown(n);
    for (std::size_t ring = 0; ring < open_piece_rings; ++ring)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        grown[i] = around[i];
        for (const std::size_t* j = m_graph.begin(i); j != m_graph.end(i); ++j)
          grown[i] |= around[*j];
      }
      around.swap(grown);
    }
    std::vector<View_set> upper_views(m_planes.size(), 0);
    for (std::size_t c = 0; c < m_planes.size(); ++c)
      for (std::size_t view = 0; view < m_viewpoints.size(); ++view)
        if (m_planes[c].normal * (m_viewpoints[view] - m_planes[c].centroid) > 0.)
          upper_views[c] |= View_set(1) << view;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t view = 0; view < m_viewpoints.size(); ++view)
      {
        const View_set bit = View_set(1) << view;
        if (!(around[i] & bit))
          continue;
        const Vector to_view = m_viewpoints[view] - m_points[i];
        const double length = std::sqrt(to_view.squared_length());
        const double cosine = length > 0. ? m_normals[i] * to_view / length : 0.;
        if (m_seen_by[i] & bit)
          m_directly.add(i, cosine, grazing_cosine);
        m_around.add(i, cosine, neighbourhood_grazing_cosine);
        if (upper_views[m_component[i]] & bit)
          m_upper_facing[i] += cosine > 0. ? 1 : (cosine < 0. ? -1 : 0);
      }
  }

  const std::vector<Point>& m_points;
  const std::vector<Vector>& m_normals;
  const Neighbor_graph& m_graph;
  const std::vector<std::size_t>& m_component;
  const std::vector<Point>& m_viewpoints;
  std::vector<View_set> m_seen_by; // the views that see each point directly
  Sides m_directly, m_around;
  std::vector<int> m_upper_facing;
  std::vector<Piece_plane> m_planes;
};

/// The centroid of each point's neighbours in `graph` (the point itself
/// where it has none): like the contraction, it lies on the concave side.
inline std::vector<Point> neighbour_centroids(const Neighbor_graph& graph, const std::vector<Point>& points)
{
  std::vector<Point> centroids(points);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    Vector sum(0., 0., 0.);
    for (const std::size_t* j = graph.begin(i); j != graph.end(i); ++j)
      sum = sum + (points[*j] - CGAL::ORIGIN);
    const std::size_t count = std::size_t(graph.end(i) - graph.begin(i));
    if (count > 0)
      centroids[i] = CGAL::ORIGIN + sum / double(count);
  }
  return centroids;
}

/// Turns each open piece of `oriented` that `toward_concave` (its contracted
/// points or neighbour_centroids()) moves, by more than `concave_share` of
/// its moves along the normals, toward the side its normals face (its
/// concave side) around.
inline void turn_to_convex_side(const std::vector<Point>& points, const std::vector<Point>& toward_concave,
                                const std::vector<std::size_t>& component, const std::vector<char>& open,
                                std::vector<Vector>& oriented)
{
  std::vector<double> outward(open.size(), 0.), moved(open.size(), 0.);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const double along = (points[i] - toward_concave[i]) * oriented[i];
    outward[component[i]] += along;
    moved[component[i]] += std::abs(along);
  }
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const std::size_t c = component[i];
    if (open[c] && outward[c] < -concave_share * moved[c])
      oriented[i] = -oriented[i];
  }
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
