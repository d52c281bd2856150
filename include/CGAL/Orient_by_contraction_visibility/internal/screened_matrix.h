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
#include <future>
#include <thread>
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
/// "One matrix for every system"). With `in_parallel` each pass splits the
/// columns among the hardware's threads, which also share the first touches.
inline Sparse_matrix gram_plus_identity(const Sparse_matrix& laplacian, bool in_parallel = false)
{
  typedef Eigen::SparseMatrix<double, Eigen::RowMajor> Row_major;
  const Eigen::Index n = laplacian.cols();
  const Row_major rows(laplacian);
  // Calls `entry(i, value)` for the products L_kj L_ki of column j, in Eigen's order.
  const auto for_each_product = [&](Eigen::Index j, const auto& entry) {
    for (Sparse_matrix::InnerIterator k(laplacian, j); k; ++k)
      for (Row_major::InnerIterator i(rows, k.index()); i; ++i)
        entry(int(i.index()), i.value() * k.value());
  };
  // At least `columns_per_part` columns to a part: a small matrix is not worth a thread.
  constexpr Eigen::Index columns_per_part = 1024;
  const std::size_t parts =
    in_parallel ? (std::max<std::size_t>)(1, (std::min)(std::size_t(std::thread::hardware_concurrency()),
                                                        std::size_t(n / columns_per_part)))
                : std::size_t(1);
  // Runs `pass(first, last, position, column)` on consecutive column ranges,
  // each with its own scratch: `position` of each row in the column being
  // assembled (all -1 between columns), `column` its entries in the order they appear.
  const auto in_parts = [&](const auto& pass) {
    std::vector<std::future<void> > others;
    for (std::size_t part = 0; part < parts; ++part)
    {
      const Eigen::Index first = n * Eigen::Index(part) / Eigen::Index(parts);
      const Eigen::Index last = n * Eigen::Index(part + 1) / Eigen::Index(parts);
      const auto run = [&pass, first, last, n] {
        std::vector<int> position(std::size_t(n), -1);
        std::vector<std::pair<int, double> > column;
        pass(first, last, position, column);
      };
      if (part + 1 < parts)
        others.push_back(std::async(std::launch::async, run));
      else
        run();
    }
    for (std::future<void>& other : others)
      other.get();
  };

  Sparse_matrix result(n, n);
  int* const column_begin = result.outerIndexPtr();
  column_begin[0] = 0;
  in_parts([&](Eigen::Index first, Eigen::Index last, std::vector<int>& position,
               std::vector<std::pair<int, double> >& column) {
    for (Eigen::Index j = first; j < last; ++j)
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
      column_begin[j + 1] = int(column.size()) + 1; // the size of column j, for now
    }
  });
  for (Eigen::Index j = 0; j < n; ++j)
    column_begin[j + 1] += column_begin[j];
  result.resizeNonZeros(column_begin[n]);
  in_parts([&](Eigen::Index first, Eigen::Index last, std::vector<int>& position,
               std::vector<std::pair<int, double> >& column) {
    for (Eigen::Index j = first; j < last; ++j)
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
      int entry = column_begin[j];
      for (const std::pair<int, double>& e : column)
      {
        result.innerIndexPtr()[entry] = e.first;
        result.valuePtr()[entry++] = e.second;
      }
    }
  });
  return result;
}

/// L^T L + diag(d), one d at a time, in the storage of `Matrix` (an Eigen
/// sparse matrix).
template <typename Matrix>
class Screened_matrix
{
public:
  /// With `in_parallel`, L^T L + I is assembled on the hardware's threads.
  explicit Screened_matrix(const Sparse_matrix& laplacian, bool in_parallel = false)
    : m_matrix(gram_plus_identity(laplacian, in_parallel)), m_gram_diagonal(std::size_t(laplacian.cols())),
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
