// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// After step 7, optional (named parameter viewpoint_agreement_threshold):
// pieces whose sides the visibility votes do not decide.
//
// The viewpoints are split into two groups that each surround the shape (the
// viewcube's 6 face centres and its 8 corners), and the votes of each group
// go through the smoothings on their own. Where the two orientations disagree
// on too large a share of a connected piece, the votes do not tell its sides
// apart: an open sheet has no inside and its votes follow the side each part
// of it bends to, or the noise layer a point lies in. Such a piece is
// oriented by propagation along a minimum spanning tree, as CGAL's
// mst_orient_normals does, which needs no inside. The tree's own sign (its
// highest point's normal turned up) is kept unless the visibility result
// clearly says the opposite.
//
// The same tree serves, always on, the pieces read both ways and the flat
// pieces in one layer (open_pieces.h) that their readings leave in patches:
// it replaces the reading kept where it disagrees on far fewer reliable edges
// (consistency_selection.h).

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_UNDECIDED_PIECES_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_UNDECIDED_PIECES_H

#include <CGAL/Orient_by_contraction_visibility/internal/consistency_selection.h>
#include <CGAL/Orient_by_contraction_visibility/internal/neighborhoods.h>
#include <CGAL/Orient_by_contraction_visibility/internal/normalization.h>
#include <CGAL/Orient_by_contraction_visibility/internal/spatial_order.h>

#include <CGAL/for_each.h>
#include <CGAL/property_map.h>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/prim_minimum_spanning_tree.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// The propagated orientation replaces the tree's sign by the visibility
/// result's only where the two agree on less than this share of the piece.
constexpr double clearly_opposite_share = 1. / 3.;

/// Group (0 or 1) of each viewpoint: for the viewcube (faces first, then
/// corners, as viewcube_viewpoints() lists them) its face centres and its
/// corners; for a range given by the user, its even and odd positions.
inline std::vector<std::size_t> viewpoint_groups(std::size_t number_of_viewpoints, bool viewcube)
{
  std::vector<std::size_t> group(number_of_viewpoints);
  for (std::size_t v = 0; v < number_of_viewpoints; ++v)
    group[v] = viewcube ? std::size_t(v >= 6) : v % 2;
  return group;
}

/// Share of each piece's points on which `a` and `b` point to the same side.
inline std::vector<double> agreement_per_piece(const std::vector<Vector>& a, const std::vector<Vector>& b,
                                               const std::vector<std::size_t>& component,
                                               std::size_t number_of_components)
{
  std::vector<double> agree(number_of_components, 0.), size(number_of_components, 0.);
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    size[component[i]] += 1.;
    agree[component[i]] += double(a[i] * b[i] > 0.);
  }
  for (std::size_t c = 0; c < number_of_components; ++c)
    agree[c] = size[c] > 0. ? agree[c] / size[c] : 1.;
  return agree;
}

/// Neighbours of each point in the spanning tree's graph (the k of CGAL's
/// own mst_orient_normals examples).
constexpr std::size_t spanning_tree_neighbors = 18;

/// The graph a spanning tree runs on, as CGAL's mst_orient_normals builds it
/// (its Riemannian graph) when called on each piece (`component`, of
/// `number_of_pieces`) of the points `on_tree`, numbered by their rank
/// there: a point is joined to those of its spanning_tree_neighbors nearest
/// in its piece that come after it. It is not the run's neighbour graph:
/// the tree is judged by the reliable edges of that graph, which a tree over
/// it would follow where it goes wrong too (doc/tuning.md, "The spanning
/// tree built here").
template <typename ConcurrencyTag>
Neighbor_graph spanning_tree_graph(const std::vector<Point>& points, const std::vector<std::size_t>& component,
                                   std::size_t number_of_pieces, const std::vector<std::size_t>& on_tree)
{
  typedef Point_index_search::Tree Tree;
  if (on_tree.empty())
    return Neighbor_graph();
  const std::size_t k = spanning_tree_neighbors;
  const std::vector<Point> tree_points = in_order(points, on_tree);
  const Point_index_search::Point_of_index point_of_rank = CGAL::make_property_map(tree_points);
  const Point_index_search::Distance distance(point_of_rank);
  std::vector<std::vector<std::size_t> > ranks_of_piece(number_of_pieces);
  for (std::size_t r = 0; r < on_tree.size(); ++r)
    ranks_of_piece[component[on_tree[r]]].push_back(r);
  std::vector<std::size_t> listed(on_tree.size() * k, no_neighbor);
  for (const std::vector<std::size_t>& ranks : ranks_of_piece)
  {
    if (ranks.empty())
      continue;
    Tree tree(ranks.begin(), ranks.end(), typename Tree::Splitter(), Point_index_search::Traits(point_of_rank));
    tree.template build<ConcurrencyTag>();
    CGAL::for_each<ConcurrencyTag>(ranks, [&](std::size_t r) {
      // k + 1: the query point itself is among the results.
      Point_index_search::Knn_search search(tree, tree_points[r], static_cast<unsigned int>(k + 1), 0, true,
                                            distance);
      std::size_t t = 0;
      for (const auto& hit : search)
        if (hit.first > r && t < k)
          listed[r * k + t++] = hit.first;
      return true;
    });
  }
  return symmetric_graph(listed, k);
}

/// Orients the pieces flagged in `pieces` (`component` labels each point's)
/// by propagation along a minimum spanning tree, as CGAL's
/// mst_orient_normals does: over spanning_tree_graph(), edge weight
/// 1 - |n_i . n_j|, Boost's Prim from a source joined at weight 0 to each
/// piece's highest point, whose normal is turned up. `oriented` holds the
/// visibility result on entry and receives the propagated orientation on the
/// flagged pieces, or its opposite on a piece where the two agree on less
/// than clearly_opposite_share of it. Points the tree does not reach (a
/// piece in several parts at that many neighbours) keep the visibility
/// result.
template <typename ConcurrencyTag>
void orient_pieces_by_spanning_tree(const std::vector<Point>& points, const std::vector<Vector>& input_normals,
                                    const std::vector<std::size_t>& component, const std::vector<char>& pieces,
                                    std::vector<Vector>& oriented)
{
  std::vector<std::size_t> on_tree;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (pieces[component[i]])
      on_tree.push_back(i);
  if (on_tree.empty())
    return;
  const Neighbor_graph graph = spanning_tree_graph<ConcurrencyTag>(points, component, pieces.size(), on_tree);
  const std::size_t n = on_tree.size(), source = n, none = std::size_t(-1);
  std::vector<std::size_t> highest(pieces.size(), none);
  for (std::size_t r = 0; r < n; ++r)
  {
    std::size_t& top = highest[component[on_tree[r]]];
    if (top == none || points[on_tree[r]].z() > points[on_tree[top]].z())
      top = r;
  }
  // The edges by source vertex, as Boost's compressed rows take them.
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  std::vector<double> weights;
  for (std::size_t r = 0; r < n; ++r)
    for (const std::size_t* s = graph.begin(r); s != graph.end(r); ++s)
    {
      edges.emplace_back(r, *s);
      weights.push_back((std::max)(0., 1. - std::abs(input_normals[on_tree[r]] * input_normals[on_tree[*s]])));
    }
  for (std::size_t top : highest)
    if (top != none)
    {
      edges.emplace_back(source, top);
      weights.push_back(0.);
    }
  typedef boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, double> Tree_graph;
  const Tree_graph tree_graph(boost::edges_are_sorted, edges.begin(), edges.end(), weights.begin(), n + 1);
  std::vector<std::size_t> parent(n + 1);
  std::vector<double> distance(n + 1);
  std::vector<Vector> propagated = in_order(input_normals, on_tree);
  // Prim examines a point once its parent in the tree is examined and oriented.
  struct Propagation : boost::default_dijkstra_visitor
  {
    const std::vector<std::size_t>* parent;
    std::vector<Vector>* normals;
    std::size_t source;
    void examine_vertex(std::size_t r, const Tree_graph&) const
    {
      if (r == source)
        return;
      Vector& normal = (*normals)[r];
      const std::size_t from = (*parent)[r];
      if (from == source ? normal.z() < 0. : (*normals)[from] * normal < 0.)
        normal = -normal;
    }
  } propagation;
  propagation.parent = &parent;
  propagation.normals = &propagated;
  propagation.source = source;
  const auto index = boost::get(boost::vertex_index, tree_graph);
  boost::prim_minimum_spanning_tree(tree_graph, source, boost::make_iterator_property_map(parent.begin(), index),
                                    boost::make_iterator_property_map(distance.begin(), index),
                                    boost::get(boost::edge_bundle, tree_graph), index, propagation);
  // Prim leaves a point it does not reach its own parent.
  const auto reached = [&](std::size_t r) { return parent[r] != r; };
  // The tree's sign, unless the visibility result is clearly opposite.
  std::vector<std::size_t> agree(pieces.size(), 0), size(pieces.size(), 0);
  for (std::size_t r = 0; r < n; ++r)
    if (reached(r))
    {
      ++size[component[on_tree[r]]];
      agree[component[on_tree[r]]] += propagated[r] * oriented[on_tree[r]] > 0.;
    }
  for (std::size_t r = 0; r < n; ++r)
  {
    const std::size_t c = component[on_tree[r]];
    if (reached(r))
      oriented[on_tree[r]] =
        double(agree[c]) < clearly_opposite_share * double(size[c]) ? -propagated[r] : propagated[r];
  }
}

/// A spanning tree's orientation of a piece read both ways or flat in one
/// layer (open_pieces.h) replaces the reading kept where it disagrees on
/// this many times fewer reliable edges. Under noise both readings can leave
/// a sheet in patches, one per face of its noise layer, which the tree does
/// not follow. On a closed shape the tree goes wrong across thin parts and
/// sharp edges, where few edges are reliable: on CGAL's closed meshes read
/// both ways it disagreed on 3.5 to 31 times fewer edges than the reading
/// kept (none on one of them), on the sheets it got right by more, 84 to 609
/// times fewer or none (doc/tuning.md, "Sheets in patches").
constexpr double spanning_tree_disagreement_factor = 80.;

/// On the pieces flagged in `pieces` on which `oriented` leaves some of the
/// reliable `edges` disagreeing, the orientation of
/// orient_pieces_by_spanning_tree() replaces `oriented` where it disagrees on
/// spanning_tree_disagreement_factor times fewer of them.
template <typename ConcurrencyTag>
void keep_spanning_tree_where_far_fewer_disagree(const std::vector<Point>& points,
                                                 const std::vector<Vector>& input_normals,
                                                 const std::vector<std::pair<std::size_t, std::size_t> >& edges,
                                                 const std::vector<std::size_t>& component,
                                                 const std::vector<char>& pieces, std::vector<Vector>& oriented)
{
  const std::vector<std::size_t> left = disagreements(edges, oriented, component, pieces.size());
  std::vector<char> in_patches(pieces.size(), 0);
  for (std::size_t c = 0; c < pieces.size(); ++c)
    in_patches[c] = pieces[c] && left[c] > 0;
  std::vector<Vector> propagated(oriented);
  orient_pieces_by_spanning_tree<ConcurrencyTag>(points, input_normals, component, in_patches, propagated);
  keep_fewer_disagreements(edges, component, pieces, propagated, spanning_tree_disagreement_factor, oriented);
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
