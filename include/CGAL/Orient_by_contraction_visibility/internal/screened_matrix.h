// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The matrix of every screened system, L^T L + diag(d) (screened_laplacian_solver.h):
// L^T L + I assembled once, its diagonal rewritten for each d. The solvers of
// one run share it: the factor's analysis reads only its pattern.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SCREENED_MATRIX_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SCREENED_MATRIX_H

#include <CGAL/Orient_by_contraction_visibility/internal/laplacian.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <utility>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// L^T L + I as Eigen computes `L.transpose() * L + I` into a column-major
/// matrix, entry for entry and bit for bit: column j sums, over the entries
/// L_kj of column j in order, L_kj times row k of L, then adds 1 to its
/// diagonal (stored even where L^T L has none). Two passes, the pattern's size
/// then the values, write arrays of their final size once; Eigen's product and
/// sum go through three intermediate matrices grown by reallocation, whose
/// first touches of fresh memory cost more than the arithmetic (doc/tuning.md,
/// "One matrix for every system").
inline Sparse_matrix gram_plus_identity(const Sparse_matrix& laplacian)
{
  const Eigen::Index n = laplacian.cols();
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows(laplacian);
  std::vector<int> position(std::size_t(n), -1); // of each row in the column being assembled
  std::vector<std::pair<int, double> > column;   // its entries, in the order they appear
  // Calls `entry(i, value)` for the products L_kj L_ki of column j, in Eigen's order.
  const auto for_each_product = [&](Eigen::Index j, const auto& entry) {
    for (Sparse_matrix::InnerIterator k(laplacian, j); k; ++k)
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator i(rows, k.index()); i; ++i)
        entry(int(i.index()), i.value() * k.value());
  };
  Eigen::Index entries = 0;
  for (Eigen::Index j = 0; j < n; ++j)
  {
    column.clear();
    position[std::size_t(j)] = 0; // the diagonal is stored in any case
    for_each_product(j, [&](int i, double) {
      if (position[std::size_t(i)] < 0)
      {
        position[std::size_t(i)] = 0;
        column.emplace_back(i, 0.);
      }
    });
    for (const std::pair<int, double>& e : column)
      position[std::size_t(e.first)] = -1;
    position[std::size_t(j)] = -1;
    entries += Eigen::Index(column.size()) + 1;
  }
  Sparse_matrix result(n, n);
  result.reserve(entries);
  for (Eigen::Index j = 0; j < n; ++j)
  {
    column.clear();
    for_each_product(j, [&](int i, double product) {
      int& at = position[std::size_t(i)];
      if (at < 0)
      {
        at = int(column.size());
        column.emplace_back(i, product);
      }
      else
        column[std::size_t(at)].second += product;
    });
    if (position[std::size_t(j)] < 0)
      column.emplace_back(int(j), 1.);
    else
      column[std::size_t(position[std::size_t(j)])].second += 1.;
    for (const std::pair<int, double>& e : column)
      position[std::size_t(e.first)] = -1;
    std::sort(column.begin(), column.end(),
              [](const std::pair<int, double>& a, const std::pair<int, double>& b) { return a.first < b.first; });
    result.startVec(j);
    for (const std::pair<int, double>& e : column)
      result.insertBack(e.first, j) = e.second;
  }
  result.finalize();
  return result;
}

/// L^T L + diag(d), one d at a time, in the storage of `Matrix` (an Eigen
/// sparse matrix).
template <typename Matrix>
class Screened_matrix
{
public:
  explicit Screened_matrix(const Sparse_matrix& laplacian)
    : m_matrix(gram_plus_identity(laplacian)), m_gram_diagonal(std::size_t(laplacian.cols())),
      m_diagonal_position(std::size_t(laplacian.cols()))
  {
    m_matrix.makeCompressed();
    for (Eigen::Index outer = 0; outer < m_matrix.outerSize(); ++outer)
      for (typename Matrix::InnerIterator it(m_matrix, outer); it; ++it)
        if (it.index() == outer)
        {
          m_diagonal_position[std::size_t(outer)] = std::size_t(&it.valueRef() - m_matrix.valuePtr());
          m_gram_diagonal[std::size_t(outer)] = it.value() - 1.;
        }
  }

  /// The matrix becomes L^T L + diag(d).
  void set_screening(const std::vector<double>& d)
  {
    for (std::size_t i = 0; i < d.size(); ++i)
      m_matrix.valuePtr()[m_diagonal_position[i]] = m_gram_diagonal[i] + d[i];
  }

  const Matrix& matrix() const { return m_matrix; }
  /// (L^T L)_ii.
  double gram_diagonal(std::size_t i) const { return m_gram_diagonal[i]; }

private:
  Matrix m_matrix;
  std::vector<double> m_gram_diagonal; // only the diagonal differs between the systems
  std::vector<std::size_t> m_diagonal_position;
};

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif // CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SCREENED_MATRIX_H
