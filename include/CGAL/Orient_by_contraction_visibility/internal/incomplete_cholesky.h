// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The preconditioner of the default conjugate gradients: an incomplete
// Cholesky factor with the pattern of the matrix itself (zero fill). Eigen's
// IncompleteCholesky computes every fill entry of a column through linked
// lists before keeping the largest, and restarts from a zero diagonal shift
// for every matrix; on the screened systems, which differ only in their
// diagonal, it took 0.09-0.13 s per system at 30,000 points, more than the
// iterations of two of the three (doc/tuning.md, "The preconditioner").

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_INCOMPLETE_CHOLESKY_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_INCOMPLETE_CHOLESKY_H

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// A preconditioner for Eigen's ConjugateGradient (the interface of Eigen's
/// own): S L L^T S ~ A, where S scales A to a unit diagonal and L is the
/// Cholesky factor of S A S + shift I computed on the lower triangle of A's
/// own pattern. A pivot at or below zero restarts the factorisation with the
/// shift doubled from 0.001, as Eigen's IncompleteCholesky does; the next
/// matrix starts from the shift that worked, since the systems of one run
/// differ only in their diagonal. The matrix must store every diagonal entry
/// and keep each column's rows sorted (Eigen's compressed format).
class Zero_fill_incomplete_cholesky
{
public:
  template <typename MatrixType>
  Zero_fill_incomplete_cholesky& analyzePattern(const MatrixType&)
  {
    return *this;
  }

  template <typename MatrixType>
  Zero_fill_incomplete_cholesky& compute(const MatrixType& matrix)
  {
    return factorize(matrix);
  }

  template <typename MatrixType>
  Zero_fill_incomplete_cholesky& factorize(const MatrixType& matrix)
  {
    m_info = Eigen::NumericalIssue;
    if (!scaled_lower_triangle(matrix))
      return *this;
    Column_lookup lookup{std::vector<int>(std::size_t(m_factor.cols()), 0), std::vector<double>()};
    for (int attempt = 0; attempt < maximum_attempts; ++attempt)
    {
      Eigen::Index written = 0;
      if (factorize_with_shift(lookup, written))
      {
        copy_to_rows();
        m_info = Eigen::Success;
        return *this;
      }
      // A breakdown comes within the first few thousand columns of the
      // screened systems: only the columns it wrote are scaled again.
      scale_columns(matrix, written);
      m_shift = (std::max)(first_shift, 2. * m_shift);
    }
    m_shift = 0.;
    return *this;
  }

  /// S (L L^T)^-1 S b.
  template <typename Rhs>
  Eigen::VectorXd solve(const Rhs& b) const
  {
    const Eigen::VectorXd rhs = b;
    Eigen::VectorXd x(rhs.size());
    solve_columns<1>({rhs.data()}, {x.data()});
    return x;
  }

  /// x_c = S (L L^T)^-1 S b_c for `Columns` vectors of size rows() at once:
  /// one pass over the factor for all of them, each computed with the
  /// operations of Eigen's sparse triangular solves, in their order. (The
  /// loops over the columns are unrolled: left as loops, their sums stay in
  /// memory.)
  template <std::size_t Columns>
  void solve_columns(const std::array<const double*, Columns>& b, const std::array<double*, Columns>& x) const
  {
    const Eigen::Index n = m_factor.cols();
    const double* value = m_factor.valuePtr();
    const int* row = m_factor.innerIndexPtr();
    const int* start = m_factor.outerIndexPtr();
    for (Eigen::Index i = 0; i < n; ++i)
    {
#pragma GCC unroll 3
      for (std::size_t c = 0; c < Columns; ++c)
        x[c][i] = m_scale(i) * b[c][i];
    }
    // L y = S b by rows of L: y_i loses y_k L_ik for each k < i of its row,
    // in the order of k, then is divided by L_ii. These are the operations of
    // Eigen's solve by columns, in its order on each y_i, with the sums kept
    // in registers instead of scattered through memory: 0.08 -> 0.05 s for
    // the 80 iterations of the second confidence scale on armadillo 50K at 1 %
    // noise. Where Eigen skips a zero y_k, this subtracts 0 * L_ik, which
    // changes no value (at most the sign of a zero).
    const double* row_value = m_row_value.data();
    const int* row_column = m_row_column.data();
    const int* row_start = m_row_start.data();
    for (Eigen::Index i = 0; i < n; ++i)
    {
      std::array<double, Columns> y;
#pragma GCC unroll 3
      for (std::size_t c = 0; c < Columns; ++c)
        y[c] = x[c][i];
      for (int a = row_start[i]; a < row_start[i + 1]; ++a)
      {
#pragma GCC unroll 3
        for (std::size_t c = 0; c < Columns; ++c)
          y[c] -= x[c][row_column[a]] * row_value[a];
      }
#pragma GCC unroll 3
      for (std::size_t c = 0; c < Columns; ++c)
        x[c][i] = y[c] != 0. ? y[c] / value[start[i]] : y[c];
    }
    // L^T z = y by rows of L^T (the columns of L), from the last.
    for (Eigen::Index i = n; i-- > 0;)
    {
      std::array<double, Columns> z;
#pragma GCC unroll 3
      for (std::size_t c = 0; c < Columns; ++c)
        z[c] = x[c][i];
      for (int a = start[i] + 1; a < start[i + 1]; ++a)
      {
#pragma GCC unroll 3
        for (std::size_t c = 0; c < Columns; ++c)
          z[c] -= value[a] * x[c][row[a]];
      }
#pragma GCC unroll 3
      for (std::size_t c = 0; c < Columns; ++c)
        x[c][i] = z[c] / value[start[i]];
    }
    for (Eigen::Index i = 0; i < n; ++i)
    {
#pragma GCC unroll 3
      for (std::size_t c = 0; c < Columns; ++c)
        x[c][i] *= m_scale(i);
    }
  }

  Eigen::ComputationInfo info() const { return m_info; }
  Eigen::Index rows() const { return m_factor.rows(); }
  Eigen::Index cols() const { return m_factor.cols(); }
  /// The diagonal shift of the last factorisation.
  double shift() const { return m_shift; }
  /// L, of S A S + shift() I.
  const Eigen::SparseMatrix<double>& factor() const { return m_factor; }

private:
  typedef Eigen::SparseMatrix<double> Sparse_matrix;
  static constexpr double first_shift = 1e-3;
  // The last shift, 0.001 * 2^29, makes a unit-diagonal positive definite matrix (|a_ij| <= 1)
  // with up to 500,000 entries per column diagonally dominant, where no pivot fails.
  static constexpr int maximum_attempts = 31;

  /// m_factor = the lower triangle of S A S; false without a positive diagonal.
  template <typename MatrixType>
  bool scaled_lower_triangle(const MatrixType& matrix)
  {
    const Eigen::Index n = matrix.cols();
    m_scale.resize(n);
    Eigen::Index lower_entries = 0;
    for (Eigen::Index j = 0; j < n; ++j)
    {
      m_scale(j) = 0.;
      for (typename MatrixType::InnerIterator it(matrix, j); it; ++it)
        if (it.row() >= j)
        {
          ++lower_entries;
          if (it.row() == j && it.value() > 0. && std::isfinite(it.value()))
            m_scale(j) = 1. / std::sqrt(it.value());
        }
      if (!(m_scale(j) > 0.))
        return false;
    }
    m_factor.resize(n, n);
    m_factor.reserve(lower_entries);
    for (Eigen::Index j = 0; j < n; ++j)
    {
      m_factor.startVec(j);
      for (typename MatrixType::InnerIterator it(matrix, j); it; ++it)
        if (it.row() >= j)
          m_factor.insertBack(it.row(), j);
    }
    m_factor.finalize();
    scale_columns(matrix, n);
    rows_of_the_pattern();
    return true;
  }

  /// The columns of the strictly lower entries of m_factor's pattern by
  /// rows, each row's in increasing order, and where each row starts.
  void rows_of_the_pattern()
  {
    const Eigen::Index n = m_factor.cols();
    const int* row = m_factor.innerIndexPtr();
    const int* start = m_factor.outerIndexPtr();
    m_row_start.assign(std::size_t(n) + 1, 0);
    for (Eigen::Index j = 0; j < n; ++j)
      for (int a = start[j] + 1; a < start[j + 1]; ++a)
        ++m_row_start[std::size_t(row[a]) + 1];
    for (Eigen::Index i = 0; i < n; ++i)
      m_row_start[std::size_t(i) + 1] += m_row_start[std::size_t(i)];
    m_row_column.resize(std::size_t(m_row_start.back()));
    m_row_value.resize(m_row_column.size());
    walk_by_rows([&](int t, int, int j) { m_row_column[std::size_t(t)] = j; });
  }

  /// The strictly lower values of m_factor into their rows.
  void copy_to_rows()
  {
    const double* value = m_factor.valuePtr();
    walk_by_rows([&](int t, int a, int) { m_row_value[std::size_t(t)] = value[a]; });
  }

  /// visit(t, a, j) for each strictly lower entry a of m_factor, in column j,
  /// and t, its place in the rows: the columns in order, so each row's in order.
  template <typename Visit>
  void walk_by_rows(const Visit& visit) const
  {
    const int* row = m_factor.innerIndexPtr();
    const int* start = m_factor.outerIndexPtr();
    std::vector<int> next(m_row_start.begin(), m_row_start.end() - 1);
    for (Eigen::Index j = 0; j < m_factor.cols(); ++j)
      for (int a = start[j] + 1; a < start[j + 1]; ++a)
        visit(next[std::size_t(row[a])]++, a, int(j));
  }

  /// The values of the first `count` columns of m_factor: those of S A S.
  template <typename MatrixType>
  void scale_columns(const MatrixType& matrix, Eigen::Index count)
  {
    double* value = m_factor.valuePtr();
    for (Eigen::Index j = 0; j < count; ++j)
    {
      int entry = m_factor.outerIndexPtr()[j];
      for (typename MatrixType::InnerIterator it(matrix, j); it; ++it)
        if (it.row() >= j)
          value[entry++] = m_scale(it.row()) * it.value() * m_scale(j);
    }
  }

  /// Column k of the factor by row: `slot[i]` is 0 where column k has no
  /// row i, else the index in `value` of L_ik; value[0] is 0.
  struct Column_lookup
  {
    std::vector<int> slot;
    std::vector<double> value;
  };

  /// Right-looking: column k, once scaled by its pivot, updates each later
  /// column j of its pattern: entry (i, j) loses L_ik L_jk. Each column j is
  /// walked, and L_ik is looked up through `lookup`, set once per column k;
  /// a row i that column k lacks reads L_ik = 0 and loses 0, which leaves
  /// the entry's value as it was. Without a branch on the lookup the
  /// factorisation takes half the time (armadillo 50K at 1 % noise: 0.04 ->
  /// 0.02 s), and every entry receives the same updates in the same order:
  /// the factor is the same bit for bit. `lookup.slot` is all 0 on entry and on return.
  /// `written` receives the number of leading columns whose values it
  /// changed: all of them, or up to the last column updated before a pivot
  /// at or below zero, where it stops and returns false.
  bool factorize_with_shift(Column_lookup& lookup, Eigen::Index& written)
  {
    double* value = m_factor.valuePtr();
    const int* row = m_factor.innerIndexPtr();
    const int* start = m_factor.outerIndexPtr();
    for (Eigen::Index k = 0; k < m_factor.cols(); ++k)
    {
      // Each column's first lower entry is its diagonal (checked by scaled_lower_triangle).
      const double pivot = value[start[k]] + m_shift;
      if (!(pivot > 0.))
        return false;
      // Column k and the columns it updates, the rows of its pattern (sorted: the last is the largest).
      written = (std::max)(written, Eigen::Index(row[start[k + 1] - 1]) + 1);
      const double root = std::sqrt(pivot);
      value[start[k]] = root;
      lookup.value.assign(std::size_t(start[k + 1] - start[k]), 0.);
      for (int a = start[k] + 1; a < start[k + 1]; ++a)
      {
        value[a] /= root;
        lookup.slot[std::size_t(row[a])] = a - start[k];
        lookup.value[std::size_t(a - start[k])] = value[a];
      }
      for (int a = start[k] + 1; a < start[k + 1]; ++a)
      {
        // Rows of column j at or below j, hence at or below a in column k.
        const int j = row[a];
        const double l_jk = value[a];
        for (int b = start[j]; b < start[j + 1]; ++b)
          value[b] -= lookup.value[std::size_t(lookup.slot[std::size_t(row[b])])] * l_jk;
      }
      for (int a = start[k] + 1; a < start[k + 1]; ++a)
        lookup.slot[std::size_t(row[a])] = 0;
    }
    return true;
  }

  Sparse_matrix m_factor;
  // The strictly lower part of m_factor by rows, for the solve by rows.
  std::vector<int> m_row_start, m_row_column;
  std::vector<double> m_row_value;
  Eigen::VectorXd m_scale;
  double m_shift = 0.;
  Eigen::ComputationInfo m_info = Eigen::Success;
};

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
