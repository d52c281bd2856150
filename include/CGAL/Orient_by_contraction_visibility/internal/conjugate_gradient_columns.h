// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Eigen's conjugate gradients on the three columns of a screened system at
// once. The columns are three systems with the same matrix and
// preconditioner; solved one after the other, every iteration of every column
// goes through the whole matrix and the preconditioner's factor, indices and
// values, which is what an iteration's time goes to. Here one pass over them
// serves every column still iterating, and each column's arithmetic is that
// of Eigen's conjugate_gradient(), in its order, so the iterates are the same
// (doc/tuning.md, "Conjugate gradients: the three columns iterated together").

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_CONJUGATE_GRADIENT_COLUMNS_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_CONJUGATE_GRADIENT_COLUMNS_H

#include <CGAL/Orient_by_contraction_visibility/internal/incomplete_cholesky.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// Some of the three columns of a system (those still iterating, those to solve).
typedef std::vector<std::size_t> Column_list;

/// to_k = A from_k for `Columns` vectors, A symmetric and column-major:
/// entry i sums column i of A times from_k in the order of its storage, as
/// Eigen's product of A's transpose with a vector does.
template <std::size_t Columns, typename Matrix>
void multiply_columns(const Matrix& a, const std::array<const double*, Columns>& from,
                      const std::array<double*, Columns>& to)
{
  const double* value = a.valuePtr();
  const typename Matrix::StorageIndex* row = a.innerIndexPtr();
  const typename Matrix::StorageIndex* start = a.outerIndexPtr();
  for (Eigen::Index i = 0; i < a.outerSize(); ++i)
  {
    std::array<double, Columns> sum{};
    for (auto e = start[i]; e < start[i + 1]; ++e)
    {
#pragma GCC unroll 3
      for (std::size_t k = 0; k < Columns; ++k)
        sum[k] += value[e] * from[k][row[e]];
    }
#pragma GCC unroll 3
    for (std::size_t k = 0; k < Columns; ++k)
      to[k][i] = sum[k];
  }
}

/// kernel(from, to) on the vectors of the running columns, `from` and `to`
/// arrays of as many pointers as there are running columns (1 to 3).
template <typename Kernel>
void on_running_columns(const Column_list& running, const std::array<Eigen::VectorXd, 3>& in,
                        std::array<Eigen::VectorXd, 3>& out, const Kernel& kernel)
{
  const auto from = [&](std::size_t k) { return in[running[k]].data(); };
  const auto to = [&](std::size_t k) { return out[running[k]].data(); };
  typedef const double* From;
  typedef double* To;
  if (running.size() == 3)
    kernel(std::array<From, 3>{from(0), from(1), from(2)}, std::array<To, 3>{to(0), to(1), to(2)});
  else if (running.size() == 2)
    kernel(std::array<From, 2>{from(0), from(1)}, std::array<To, 2>{to(0), to(1)});
  else if (running.size() == 1)
    kernel(std::array<From, 1>{from(0)}, std::array<To, 1>{to(0)});
}

/// out_c = A in_c for the running columns c.
template <typename Matrix>
void multiply_columns(const Matrix& a, const Column_list& running, const std::array<Eigen::VectorXd, 3>& in,
                      std::array<Eigen::VectorXd, 3>& out)
{
  on_running_columns(running, in, out, [&](const auto& from, const auto& to) { multiply_columns(a, from, to); });
}

/// out_c = P^-1 in_c for the running columns: any preconditioner column by
/// column, the zero-fill incomplete Cholesky factor in one pass.
template <typename Preconditioner>
void precondition_columns(const Preconditioner& preconditioner, const Column_list& running,
                          const std::array<Eigen::VectorXd, 3>& in, std::array<Eigen::VectorXd, 3>& out)
{
  for (std::size_t c : running)
    out[c] = preconditioner.solve(in[c]);
}

inline void precondition_columns(const Zero_fill_incomplete_cholesky& preconditioner, const Column_list& running,
                                 const std::array<Eigen::VectorXd, 3>& in, std::array<Eigen::VectorXd, 3>& out)
{
  for (std::size_t c : running)
    out[c].resize(in[c].size());
  on_running_columns(running, in, out,
                     [&](const auto& from, const auto& to) { preconditioner.solve_columns(from, to); });
}

/// The `columns` of X solving A X = B from X = 0, each as Eigen's
/// conjugate_gradient() with `maximum_iterations` and `tolerance` computes
/// it, A symmetric, column-major and stored whole. X has B's size on entry;
/// its columns receive the iterates, as Eigen's solve() writes them.
template <typename Matrix, typename Preconditioner>
void conjugate_gradient_columns(const Matrix& a, const Eigen::MatrixX3d& b, const Preconditioner& preconditioner,
                                Eigen::Index maximum_iterations, double tolerance, const Column_list& columns,
                                Eigen::MatrixX3d& x)
{
  const Eigen::Index n = a.cols();
  std::array<Eigen::VectorXd, 3> residual, direction, product, preconditioned;
  std::array<double, 3> threshold{}, residual_dot{};
  Column_list running;
  for (std::size_t c : columns)
  {
    x.col(Eigen::Index(c)).setZero();
    const double b_norm2 = b.col(Eigen::Index(c)).squaredNorm();
    residual[c] = b.col(Eigen::Index(c));
    threshold[c] = (std::max)(tolerance * tolerance * b_norm2, (std::numeric_limits<double>::min)());
    if (b_norm2 != 0. && !(residual[c].squaredNorm() < threshold[c]))
      running.push_back(c);
  }
  precondition_columns(preconditioner, running, residual, direction);
  for (std::size_t c : running)
  {
    residual_dot[c] = residual[c].dot(direction[c]);
    product[c].resize(n);
  }
  for (Eigen::Index iteration = 0; iteration < maximum_iterations && !running.empty(); ++iteration)
  {
    multiply_columns(a, running, direction, product);
    Column_list still_running;
    for (std::size_t c : running)
    {
      const double step = residual_dot[c] / direction[c].dot(product[c]);
      x.col(Eigen::Index(c)) += step * direction[c];
      residual[c] -= step * product[c];
      if (!(residual[c].squaredNorm() < threshold[c]))
        still_running.push_back(c);
    }
    running.swap(still_running);
    precondition_columns(preconditioner, running, residual, preconditioned);
    for (std::size_t c : running)
    {
      const double previous_dot = residual_dot[c];
      residual_dot[c] = residual[c].dot(preconditioned[c]);
      direction[c] = preconditioned[c] + (residual_dot[c] / previous_dot) * direction[c];
    }
  }
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif // CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_CONJUGATE_GRADIENT_COLUMNS_H
