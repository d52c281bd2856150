// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 2 (end): the combinatorial Laplacian on the neighbour graph (paper,
// Section 3.1: "combinational weights", no local Delaunay triangulation).
// Row i is x_i minus the mean of its neighbours: L = I - D^-1 A. A point
// without neighbours gets an empty row (it is its own component).

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_LAPLACIAN_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_LAPLACIAN_H

#include <CGAL/Orient_by_contraction_visibility/internal/neighborhoods.h>

#include <Eigen/Sparse>

#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

typedef Eigen::SparseMatrix<double> Sparse_matrix;

inline Sparse_matrix combinatorial_laplacian(const Neighbor_graph& graph)
{
  const std::size_t n = graph.number_of_points();
  std::vector<Eigen::Triplet<double> > entries;
  entries.reserve(n + graph.neighbors.size());
  for (std::size_t i = 0; i < n; ++i)
  {
    if (graph.degree(i) == 0)
      continue;
    const double weight = 1. / double(graph.degree(i));
    entries.emplace_back(int(i), int(i), 1.);
    for (const std::size_t* j = graph.begin(i); j != graph.end(i); ++j)
      entries.emplace_back(int(i), int(*j), -weight);
  }
  Sparse_matrix laplacian{Eigen::Index(n), Eigen::Index(n)};
  laplacian.setFromTriplets(entries.begin(), entries.end());
  return laplacian;
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
