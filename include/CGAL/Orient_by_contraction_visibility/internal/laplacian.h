// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 2 (end): the combinatorial Laplacian on the neighbour graph (paper,
// Section 3.1: "combinational weights", no local Delaunay triangulation).
// Row i is x_i minus the mean of its neighbours: L = I - D^-1 A. A point
// without neighbours gets an empty row and column (it is its own component).

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_LAPLACIAN_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_LAPLACIAN_H

#include <CGAL/Orient_by_contraction_visibility/internal/neighborhoods.h>

#include <Eigen/Sparse>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

typedef Eigen::SparseMatrix<double> Sparse_matrix;

/// L = I - D^-1 A of `graph`, which must be symmetric (j a neighbour of i
/// whenever i is one of j) with each row sorted and without i itself, as
/// tangential_neighborhoods() builds it: column j of L then holds row j's
/// neighbours and j, and is written in place, in the matrix's own storage
/// order, without triplets to sort. Another graph gives a wrong matrix.
inline Sparse_matrix combinatorial_laplacian(const Neighbor_graph& graph)
{
  const std::size_t n = graph.number_of_points();
  Sparse_matrix laplacian{Eigen::Index(n), Eigen::Index(n)};
  laplacian.reserve(Eigen::Index(graph.neighbors.size() + n));
  for (std::size_t j = 0; j < n; ++j)
  {
    laplacian.startVec(Eigen::Index(j));
    if (graph.degree(j) == 0)
      continue;
    bool diagonal_written = false;
    for (const std::size_t* i = graph.begin(j); i != graph.end(j); ++i)
    {
      if (!diagonal_written && *i > j)
      {
        laplacian.insertBack(Eigen::Index(j), Eigen::Index(j)) = 1.;
        diagonal_written = true;
      }
      laplacian.insertBack(Eigen::Index(*i), Eigen::Index(j)) = -(1. / double(graph.degree(*i)));
    }
    if (!diagonal_written)
      laplacian.insertBack(Eigen::Index(j), Eigen::Index(j)) = 1.;
  }
  laplacian.finalize();
  return laplacian;
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
