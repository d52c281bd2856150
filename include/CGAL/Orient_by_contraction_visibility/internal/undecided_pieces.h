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
// oriented by CGAL's minimum spanning tree propagation (mst_orient_normals),
// which needs no inside. The tree's own sign (its highest point's normal
// turned up) is kept unless the visibility result clearly says the opposite.
//
// The same tree serves, always on, the pieces read both ways and the flat
// pieces in one layer (open_pieces.h) that their readings leave in patches:
// it replaces the reading kept where it disagrees on far fewer reliable edges
// (consistency_selection.h).

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_UNDECIDED_PIECES_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_UNDECIDED_PIECES_H

#include <CGAL/Orient_by_contraction_visibility/internal/consistency_selection.h>
#include <CGAL/Orient_by_contraction_visibility/internal/normalization.h>

#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>

#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// Neighbours of CGAL's Riemannian graph in the propagation (the value of
/// CGAL's own mst_orient_normals examples). A piece with no more points than
/// this keeps its visibility orientation.
constexpr unsigned int spanning_tree_neighbors = 18;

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

/// Orients the points of `piece` (indices into `points`) by CGAL's minimum
/// spanning tree over `spanning_tree_neighbors` neighbours, writing them in
/// `oriented`, which holds the visibility result on entry. Points the tree
/// does not reach keep the visibility result.
inline void orient_piece_by_spanning_tree(const std::vector<Point>& points, const std::vector<Vector>& input_normals,
                                          const std::vector<std::size_t>& piece, std::vector<Vector>& oriented)
{
  if (piece.size() <= spanning_tree_neighbors)
    return;
  typedef std::tuple<Point, Vector, std::size_t> Indexed_point;
  std::vector<Indexed_point> tree_points;
  tree_points.reserve(piece.size());
  for (std::size_t i : piece)
    tree_points.emplace_back(points[i], input_normals[i], i);
  const auto first_unreached =
    CGAL::mst_orient_normals(tree_points, spanning_tree_neighbors,
                             CGAL::parameters::point_map(CGAL::Nth_of_tuple_property_map<0, Indexed_point>())
                               .normal_map(CGAL::Nth_of_tuple_property_map<1, Indexed_point>()));
  std::size_t agree = 0;
  for (auto p = tree_points.begin(); p != first_unreached; ++p)
    agree += std::get<1>(*p) * oriented[std::get<2>(*p)] > 0.;
  const std::size_t reached = std::size_t(first_unreached - tree_points.begin());
  const double sign = double(agree) < clearly_opposite_share * double(reached) ? -1. : 1.;
  for (auto p = tree_points.begin(); p != first_unreached; ++p)
    oriented[std::get<2>(*p)] = sign * std::get<1>(*p);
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
/// orient_piece_by_spanning_tree() replaces `oriented` where it disagrees on
/// spanning_tree_disagreement_factor times fewer of them.
inline void keep_spanning_tree_where_far_fewer_disagree(
  const std::vector<Point>& points, const std::vector<Vector>& input_normals,
  const std::vector<std::pair<std::size_t, std::size_t> >& edges, const std::vector<std::size_t>& component,
  const std::vector<char>& pieces, std::vector<Vector>& oriented)
{
  const std::vector<std::size_t> left = disagreements(edges, oriented, component, pieces.size());
  std::vector<std::vector<std::size_t> > in_patches(pieces.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    if (pieces[component[i]] && left[component[i]] > 0)
      in_patches[component[i]].push_back(i);
  std::vector<Vector> propagated(oriented);
  for (const std::vector<std::size_t>& piece : in_patches)
    orient_piece_by_spanning_tree(points, input_normals, piece, propagated);
  keep_fewer_disagreements(edges, component, pieces, propagated, spanning_tree_disagreement_factor, oriented);
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
