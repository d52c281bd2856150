// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 2 of the method: neighbourhoods (paper, Section 3.1).
// The k nearest neighbours of each point, of which the k/2 with the smallest
// tangential-direction-favoured distance of Huang et al. 2009 (paper, eq. 3)
// are kept, so that neighbours on a nearby sheet are dropped. The kept pairs
// are made symmetric: every later stage (Laplacian, smoothing, majority
// regions) then works on one undirected graph whose connected components are
// exactly the null space of its Laplacian, which is what keeps eq. 4 and 5
// non-singular once every component has a constraint.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_NEIGHBORHOODS_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_NEIGHBORHOODS_H

#include <CGAL/Orient_by_contraction_visibility/internal/normalization.h>

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/for_each.h>
#include <CGAL/property_map.h>

#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// An undirected graph on point indices, stored as compressed rows.
struct Neighbor_graph
{
  std::vector<std::size_t> row_begin{0}; // size n + 1
  std::vector<std::size_t> neighbors;

  std::size_t number_of_points() const { return row_begin.size() - 1; }
  std::size_t degree(std::size_t i) const { return row_begin[i + 1] - row_begin[i]; }
  const std::size_t* begin(std::size_t i) const { return neighbors.data() + row_begin[i]; }
  const std::size_t* end(std::size_t i) const { return neighbors.data() + row_begin[i + 1]; }
};

/// The neighbour graph and the mean neighbourhood extent E that sets the
/// contraction weight W_L = 1 / (5 E).
struct Neighborhoods
{
  Neighbor_graph graph;
  double mean_extent = 0.;
};

/// Mean over the graph's edges of |n_i . (x_j - x_i)| / |x_j - x_i|: how far
/// the edges leave the tangent planes: it grows with noise (figures in
/// doc/tuning.md, "Sparse solver").
inline double mean_edge_slope(const Neighbor_graph& graph, const std::vector<Point>& points,
                              const std::vector<Vector>& normals)
{
  double sum = 0.;
  std::size_t edges = 0;
  for (std::size_t i = 0; i < graph.number_of_points(); ++i)
    for (const std::size_t* j = graph.begin(i); j != graph.end(i); ++j)
    {
      const Vector d = points[*j] - points[i];
      const double length = std::sqrt(d.squared_length());
      if (length > 0.)
      {
        sum += std::abs(normals[i] * d) / length;
        ++edges;
      }
    }
  return edges > 0 ? sum / double(edges) : 0.;
}

/// Tangential-direction-favoured distance D_ij of the paper's eq. 3, for unit
/// normals. The points p_i^r, p_j^s lie a unit away along +-n_i, +-n_j; the
/// midpoint m_rs of p_i^r p_j^s is (p_i + p_j) / 2 + (+-n_i +-n_j) / 2, so its
/// distance to the line p_i p_j is the part of (+-n_i +-n_j) / 2 orthogonal to
/// that line. For coincident points the line is undefined and the whole
/// vector is taken, which ranks a duplicate as a tangential neighbour.
inline double tangential_distance(const Point& pi, const Vector& ni, const Point& pj, const Vector& nj)
{
  const Vector d = pj - pi;
  const double squared_length = d.squared_length();
  auto distance_to_line = [&](Vector w) {
    if (squared_length > 0.)
      w = w - ((w * d) / squared_length) * d;
    return std::sqrt(w.squared_length()) / 2.;
  };
  const double farthest = (std::max)(distance_to_line(ni + nj), distance_to_line(ni - nj));
  return 1. - std::abs(ni * nj) * farthest / (1. + std::sqrt(squared_length));
}

/// Number of neighbours eq. 3 keeps out of k: k/2, and at least one.
inline std::size_t kept_neighbors(std::size_t k) { return (std::max<std::size_t>)(1, k / 2); }

/// CGAL's kd-tree and k-nearest-neighbour search over indices into a vector
/// of points (the index is the search's answer, the point its position).
struct Point_index_search
{
  typedef CGAL::Search_traits_3<Kernel> Base_traits;
  typedef CGAL::Pointer_property_map<Point>::const_type Point_of_index;
  typedef CGAL::Search_traits_adapter<std::size_t, Point_of_index, Base_traits> Traits;
  typedef CGAL::Distance_adapter<std::size_t, Point_of_index, CGAL::Euclidean_distance<Base_traits> > Distance;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits, Distance> Knn_search;
  typedef Knn_search::Tree Tree;
};

/// The end of a point's list of neighbours (symmetric_graph()).
constexpr std::size_t no_neighbor = (std::numeric_limits<std::size_t>::max)();

/// The undirected graph in which i and j are neighbours when either lists
/// the other: `listed[i * per_point + t]` is the t-th point i lists, or
/// `no_neighbor` past the end of its list. Rows are sorted, without repeats.
inline Neighbor_graph symmetric_graph(const std::vector<std::size_t>& listed, std::size_t per_point)
{
  const std::size_t n = per_point == 0 ? 0 : listed.size() / per_point;
  std::vector<std::size_t> degree(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t t = 0; t < per_point; ++t)
      if (listed[i * per_point + t] != no_neighbor)
      {
        ++degree[i];
        ++degree[listed[i * per_point + t]];
      }
  Neighbor_graph graph;
  graph.row_begin.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    graph.row_begin[i + 1] = graph.row_begin[i] + degree[i];
  graph.neighbors.resize(graph.row_begin[n]);
  std::vector<std::size_t> fill(graph.row_begin.begin(), graph.row_begin.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t t = 0; t < per_point; ++t)
    {
      const std::size_t j = listed[i * per_point + t];
      if (j == no_neighbor)
        continue;
      graph.neighbors[fill[i]++] = j;
      graph.neighbors[fill[j]++] = i;
    }
  // Remove the pairs both ends listed, and compact the rows.
  std::size_t write = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    std::size_t* first = graph.neighbors.data() + graph.row_begin[i];
    std::size_t* last = graph.neighbors.data() + graph.row_begin[i + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    graph.row_begin[i] = write;
    for (std::size_t* j = first; j != last; ++j)
      graph.neighbors[write++] = *j;
  }
  graph.row_begin[n] = write;
  graph.neighbors.resize(write);
  graph.neighbors.shrink_to_fit();
  return graph;
}

/// Neighbourhoods of `points` (normalized frame) with unit `normals`: k
/// nearest neighbours by CGAL's kd-tree, filtered by eq. 3, symmetrized. E is
/// the mean over the points of the mean distance to their k nearest
/// neighbours. k is clamped to the number of other points.
template <typename ConcurrencyTag>
Neighborhoods tangential_neighborhoods(const std::vector<Point>& points, const std::vector<Vector>& normals,
                                       std::size_t k)
{
  typedef Point_index_search::Point_of_index Point_of_index;
  typedef Point_index_search::Traits Traits;
  typedef Point_index_search::Distance Distance;
  typedef Point_index_search::Knn_search Knn_search;
  typedef Point_index_search::Tree Tree;

  Neighborhoods result;
  const std::size_t n = points.size();
  k = (std::min)(k, n == 0 ? std::size_t(0) : n - 1);
  if (k == 0)
  {
    result.graph.row_begin.assign(n + 1, 0);
    return result;
  }
  const std::size_t keep = kept_neighbors(k);

  const Point_of_index point_of_index = CGAL::make_property_map(points);
  Tree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(n),
            typename Tree::Splitter(), Traits(point_of_index));
  tree.template build<ConcurrencyTag>();
  const Distance distance(point_of_index);

  // kept[i * keep + t]: the t-th kept neighbour of i (directed, before symmetrizing).
  std::vector<std::size_t> kept(n * keep, no_neighbor);
  std::vector<double> mean_distance(n, 0.);
  CGAL::for_each<ConcurrencyTag>(
    CGAL::make_range(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(n)),
    [&](std::size_t i) {
      // k + 1: the query point itself is among the results (possibly behind duplicates).
      Knn_search search(tree, points[i], static_cast<unsigned int>(k + 1), 0, true, distance);
      thread_local std::vector<std::pair<double, std::size_t> > ranked; // reused: no allocation per point
      ranked.clear();
      double distance_sum = 0.;
      for (const auto& hit : search)
      {
        if (hit.first == i || ranked.size() == k)
          continue;
        distance_sum += std::sqrt(hit.second);
        ranked.emplace_back(tangential_distance(points[i], normals[i], points[hit.first], normals[hit.first]),
                            hit.first);
      }
      mean_distance[i] = ranked.empty() ? 0. : distance_sum / double(ranked.size());
      const std::size_t count = (std::min)(keep, ranked.size());
      std::partial_sort(ranked.begin(), ranked.begin() + count, ranked.end());
      for (std::size_t t = 0; t < count; ++t)
        kept[i * keep + t] = ranked[t].second;
      return true;
    });
  result.mean_extent = std::accumulate(mean_distance.begin(), mean_distance.end(), 0.) / double(n);

  result.graph = symmetric_graph(kept, keep);
  return result;
}

/// Labels the connected components of `graph` restricted to the edges (i, j)
/// for which `keep_edge(i, j)` holds; returns the label of each point, labels
/// numbered 0, 1, ... in order of their smallest point index.
template <typename EdgePredicate>
std::vector<std::size_t> label_components(const Neighbor_graph& graph, const EdgePredicate& keep_edge,
                                          std::size_t& number_of_labels)
{
  const std::size_t n = graph.number_of_points();
  const std::size_t unlabeled = (std::numeric_limits<std::size_t>::max)();
  std::vector<std::size_t> label(n, unlabeled);
  std::vector<std::size_t> stack;
  number_of_labels = 0;
  for (std::size_t seed = 0; seed < n; ++seed)
  {
    if (label[seed] != unlabeled)
      continue;
    label[seed] = number_of_labels;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const std::size_t i = stack.back();
      stack.pop_back();
      for (const std::size_t* j = graph.begin(i); j != graph.end(i); ++j)
        if (label[*j] == unlabeled && keep_edge(i, *j))
        {
          label[*j] = number_of_labels;
          stack.push_back(*j);
        }
    }
    ++number_of_labels;
  }
  return label;
}

/// The points of the components flagged in `pieces` (`component` labels each
/// point's), in index order, and `graph` among them, each point numbered by
/// its rank there. A component's edges stay inside it, so each piece keeps
/// its whole neighbourhood.
struct Graph_of_pieces
{
  std::vector<std::size_t> points;
  Neighbor_graph graph;
};

inline Graph_of_pieces graph_of_pieces(const Neighbor_graph& graph, const std::vector<std::size_t>& component,
                                       const std::vector<char>& pieces)
{
  Graph_of_pieces sub;
  const std::size_t none = (std::numeric_limits<std::size_t>::max)();
  std::vector<std::size_t> rank(graph.number_of_points(), none);
  for (std::size_t i = 0; i < graph.number_of_points(); ++i)
    if (pieces[component[i]])
    {
      rank[i] = sub.points.size();
      sub.points.push_back(i);
    }
  sub.graph.row_begin.reserve(sub.points.size() + 1);
  for (const std::size_t i : sub.points)
  {
    for (const std::size_t* j = graph.begin(i); j != graph.end(i); ++j)
      sub.graph.neighbors.push_back(rank[*j]);
    sub.graph.row_begin.push_back(sub.graph.neighbors.size());
  }
  return sub;
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
