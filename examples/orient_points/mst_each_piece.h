// SPDX-License-Identifier: GPL-3.0-or-later
// CGAL::mst_orient_normals() on each connected piece of the neighbour graph,
// for the orient_points example's --method mst.

#ifndef ORIENT_POINTS_MST_EACH_PIECE_H
#define ORIENT_POINTS_MST_EACH_PIECE_H

#include "read_input.h" // Entry, Point_map, Normal_map, positions

#include <CGAL/mst_orient_normals.h>
#include <CGAL/orient_by_contraction_visibility.h> // Point_index_search

#include <boost/iterator/counting_iterator.hpp>

#include <iterator>
#include <numeric>
#include <utility>
#include <vector>

namespace orient_points {

/// The connected pieces of the graph linking each point to its k nearest
/// neighbours: the piece of each entry, named by one of its entries.
inline std::vector<std::size_t> neighbour_pieces(const std::vector<Entry>& entries, unsigned k)
{
  typedef CGAL::Orient_by_contraction_visibility::internal::Point_index_search Search;
  const std::vector<Point> points = positions(entries);
  const Search::Point_of_index point_of_index = CGAL::make_property_map(std::as_const(points));
  Search::Tree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(points.size()),
                    Search::Tree::Splitter(), Search::Traits(point_of_index));
  tree.build();
  // Union-find over the points, with path halving.
  std::vector<std::size_t> parent(points.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  const auto root = [&parent](std::size_t i) {
    while (parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    Search::Knn_search search(tree, points[i], k + 1, 0, true, Search::Distance(point_of_index));
    for (const auto& neighbour : search)
      parent[root(neighbour.first)] = root(i);
  }
  std::vector<std::size_t> piece(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    piece[i] = root(i);
  return piece;
}

/// CGAL::mst_orient_normals() alone orients only the part of its neighbour
/// graph that holds its seed, the highest point. Here each connected piece of
/// the k-nearest-neighbour graph gets its own calls, on what is left of it
/// until all of it is oriented (the tree's graph keeps fewer edges than the
/// pieces'), as users of mst_orient_normals do by hand. Returns the number of
/// points oriented, which `entries` then begin with, and the number of pieces.
inline std::size_t mst_orient_each_piece(std::vector<Entry>& entries, unsigned k, std::size_t& number_of_pieces)
{
  const std::vector<std::size_t> piece = neighbour_pieces(entries, k);
  std::vector<std::vector<Entry>> pieces;
  std::vector<std::size_t> index_of_piece(entries.size(), std::size_t(-1));
  for (std::size_t i = 0; i < entries.size(); ++i)
  {
    std::size_t& index = index_of_piece[piece[i]];
    if (index == std::size_t(-1))
    {
      index = pieces.size();
      pieces.emplace_back();
    }
    pieces[index].push_back(std::move(entries[i]));
  }
  number_of_pieces = pieces.size();
  std::vector<Entry> oriented, unoriented;
  oriented.reserve(entries.size());
  for (std::vector<Entry>& rest : pieces)
    while (!rest.empty())
    {
      const auto first_unoriented =
        CGAL::mst_orient_normals(rest, k, CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()));
      if (first_unoriented == rest.begin())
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

} // namespace orient_points

#endif // ORIENT_POINTS_MST_EACH_PIECE_H
