// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The zero-fill incomplete Cholesky factor (incomplete_cholesky.h), the
// preconditioner of the screened systems' conjugate gradients: against the
// exact factor, against Eigen's, on its breakdowns and on matrices it cannot
// factorise.

#include "flipped_sphere.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace internal = CGAL::Orient_by_contraction_visibility::internal;
using internal::Vector;
using test_support::capped_sphere;
using test_support::Flipped_sphere;

namespace {

typedef Eigen::SparseMatrix<double> Sparse;

Sparse symmetric_matrix(int n, const std::vector<Eigen::Triplet<double> >& lower)
{
  std::vector<Eigen::Triplet<double> > both(lower);
  for (const Eigen::Triplet<double>& t : lower)
    if (t.row() != t.col())
      both.emplace_back(t.col(), t.row(), t.value());
  Sparse matrix(n, n);
  matrix.setFromTriplets(both.begin(), both.end());
  return matrix;
}

/// L^T L + D of the capped sphere's graph, D = 1 off the cap and 0.01 on it.
Sparse screened_system(const Flipped_sphere& s)
{
  const Sparse laplacian = internal::combinatorial_laplacian(s.neighborhoods.graph);
  Sparse matrix = Sparse(laplacian.transpose() * laplacian);
  for (std::size_t i = 0; i < s.sphere.points.size(); ++i)
    matrix.coeffRef(Eigen::Index(i), Eigen::Index(i)) += s.sphere.points[i].z() > 0.6 ? 0.01 : 1.;
  matrix.makeCompressed();
  return matrix;
}

/// The screened system of a capped sphere of `points` points and its zero-fill factor.
struct Factored_system
{
  Flipped_sphere sphere;
  Sparse matrix;
  internal::Zero_fill_incomplete_cholesky factor;

  Factored_system(std::size_t points, unsigned seed)
    : sphere(capped_sphere(points, seed)), matrix(screened_system(sphere))
  {
    factor.compute(matrix);
  }
};

template <typename Preconditioner>
Eigen::Index iterations_to(const Sparse& matrix, const Eigen::VectorXd& b, double tolerance, Eigen::VectorXd& x)
{
  Eigen::ConjugateGradient<Sparse, Eigen::Lower | Eigen::Upper, Preconditioner> solver(matrix);
  solver.setTolerance(tolerance);
  x = solver.solve(b);
  EXPECT_EQ(solver.info(), Eigen::Success);
  return solver.iterations();
}

} // namespace

TEST(IncompleteCholesky, IsTheCholeskyFactorWhereTheFactorHasNoFill)
{
  // A band matrix, three entries below the diagonal, diagonally dominant: its
  // Cholesky factor has the pattern of its lower triangle, and each column
  // updates three later ones.
  std::mt19937 random(21);
  std::uniform_real_distribution<double> off(-1., 1.);
  std::vector<Eigen::Triplet<double> > lower;
  const int n = 300;
  for (int i = 0; i < n; ++i)
  {
    lower.emplace_back(i, i, 7. + off(random));
    for (int below = 1; below <= 3 && i + below < n; ++below)
      lower.emplace_back(i + below, i, off(random));
  }
  const Sparse matrix = symmetric_matrix(n, lower);
  internal::Zero_fill_incomplete_cholesky factor;
  factor.compute(matrix);
  ASSERT_EQ(factor.info(), Eigen::Success);
  EXPECT_EQ(factor.shift(), 0.);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i)
    b(i) = off(random);
  const Eigen::VectorXd exact = Eigen::SimplicialLLT<Sparse>(matrix).solve(b);
  EXPECT_LT((factor.solve(b) - exact).norm(), 1e-12 * exact.norm());
}

TEST(IncompleteCholesky, IsTheTextbookZeroFillFactorBitForBit)
{
  // The factor against IC(0) written the textbook way, left-looking on a
  // dense copy: column j loses L_ik L_jk from each earlier column k, in the
  // order of k, at the entries (i, j) of the matrix's pattern, then is scaled
  // by its pivot. Each entry of the factor receives the same operations in
  // the same order, so the values are the same bit for bit.
  const Factored_system system(1200, 24);
  const Sparse& matrix = system.matrix;
  const internal::Zero_fill_incomplete_cholesky& factor = system.factor;
  ASSERT_EQ(factor.info(), Eigen::Success);
  const int n = int(matrix.rows());
  std::vector<double> scale(static_cast<std::size_t>(n));
  std::vector<double> l(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0.);
  std::vector<char> in_pattern(l.size(), 0);
  const auto at = [n](int i, int j) { return std::size_t(i) * std::size_t(n) + std::size_t(j); };
  for (int j = 0; j < n; ++j)
    scale[std::size_t(j)] = 1. / std::sqrt(matrix.coeff(j, j));
  for (int j = 0; j < n; ++j)
    for (Sparse::InnerIterator it(matrix, j); it; ++it)
      if (it.row() >= j)
      {
        l[at(int(it.row()), j)] = scale[std::size_t(it.row())] * it.value() * scale[std::size_t(j)];
        in_pattern[at(int(it.row()), j)] = 1;
      }
  for (int j = 0; j < n; ++j)
  {
    for (int k = 0; k < j; ++k)
      if (in_pattern[at(j, k)])
        for (int i = j; i < n; ++i)
          if (in_pattern[at(i, j)] && in_pattern[at(i, k)])
            l[at(i, j)] -= l[at(i, k)] * l[at(j, k)];
    const double root = std::sqrt(l[at(j, j)] + factor.shift());
    l[at(j, j)] = root;
    for (int i = j + 1; i < n; ++i)
      if (in_pattern[at(i, j)])
        l[at(i, j)] /= root;
  }
  const Sparse& ours = factor.factor();
  std::size_t entries = 0;
  for (int j = 0; j < n; ++j)
    for (Sparse::InnerIterator it(ours, j); it; ++it, ++entries)
      ASSERT_EQ(it.value(), l[at(int(it.row()), j)]) << "entry (" << it.row() << ", " << j << ")";
  EXPECT_EQ(entries, std::size_t(std::count(in_pattern.begin(), in_pattern.end(), 1)));
}

TEST(IncompleteCholesky, SolvesAsEigensTriangularSolvesBitForBit)
{
  // S (L L^T)^-1 S b against Eigen's sparse triangular solves with the same
  // factor: the forward solve goes by the rows of L, Eigen's by its columns,
  // with the same operations on each entry in the same order.
  const Factored_system system(3000, 25);
  const Sparse& matrix = system.matrix;
  const internal::Zero_fill_incomplete_cholesky& factor = system.factor;
  ASSERT_EQ(factor.info(), Eigen::Success);
  const Eigen::VectorXd b = internal::to_rows(system.sphere.normals).col(0);
  Eigen::VectorXd scale(b.size()), by_eigen(b.size());
  for (Eigen::Index i = 0; i < b.size(); ++i)
  {
    scale(i) = 1. / std::sqrt(matrix.coeff(i, i));
    by_eigen(i) = scale(i) * b(i);
  }
  factor.factor().triangularView<Eigen::Lower>().solveInPlace(by_eigen);
  factor.factor().transpose().triangularView<Eigen::Upper>().solveInPlace(by_eigen);
  const Eigen::VectorXd ours = factor.solve(b);
  for (Eigen::Index i = 0; i < b.size(); ++i)
    ASSERT_EQ(ours(i), by_eigen(i) * scale(i)) << i;
}

TEST(IncompleteCholesky, PreconditionsTheScreenedSystemsOfASurface)
{
  const Flipped_sphere s = capped_sphere(4000, 22);
  const Sparse matrix = screened_system(s);
  const Eigen::VectorXd b = internal::to_rows(s.normals).col(2);
  const Eigen::VectorXd exact = Eigen::SimplicialLDLT<Sparse>(matrix).solve(b);
  Eigen::VectorXd by_ours, by_eigen;
  const Eigen::Index ours = iterations_to<internal::Zero_fill_incomplete_cholesky>(matrix, b, 1e-10, by_ours);
  const Eigen::Index eigen = iterations_to<Eigen::IncompleteCholesky<double> >(matrix, b, 1e-10, by_eigen);
  EXPECT_LT((by_ours - exact).norm(), 1e-8 * exact.norm());
  // About as many iterations as with Eigen's factor, which keeps as many entries.
  EXPECT_LT(ours, eigen + eigen / 5) << ours << " iterations against Eigen's " << eigen;
}

TEST(IncompleteCholesky, AFactorAfterBreakdownsIsTheFactorOfItsShift)
{
  // A screened system breaks down at shifts 0, 0.001, ... before one works;
  // only the columns a breakdown wrote are scaled again before the next
  // attempt. The same matrix factorised again starts from the shift that
  // worked, without a breakdown: the same factor, bit for bit.
  Factored_system system(4000, 22);
  const Eigen::VectorXd b = internal::to_rows(system.sphere.normals).col(2);
  internal::Zero_fill_incomplete_cholesky& factor = system.factor;
  ASSERT_EQ(factor.info(), Eigen::Success);
  ASSERT_GT(factor.shift(), 0.) << "no breakdown: the test needs one";
  const Eigen::VectorXd after_breakdowns = factor.solve(b);
  const double shift = factor.shift();
  factor.compute(system.matrix);
  ASSERT_EQ(factor.shift(), shift);
  const Eigen::VectorXd at_once = factor.solve(b);
  for (Eigen::Index i = 0; i < b.size(); ++i)
    ASSERT_EQ(after_breakdowns(i), at_once(i)) << i;
}

TEST(IncompleteCholesky, ABreakdownRaisesTheShiftWhichTheNextMatrixStartsFrom)
{
  // Kershaw's matrix (with 1.6 for his 2 in the corners, still positive
  // definite: pivots 3, 1.67, 0.6, 0.6): its zero-fill factor meets a
  // negative pivot; scaled to a unit diagonal it needs a shift of 0.128, the
  // first of 0.001, 0.002, ... that works (0.064 does not).
  const Sparse kershaw = symmetric_matrix(
    4, {{0, 0, 3.}, {1, 0, -2.}, {3, 0, 1.6}, {1, 1, 3.}, {2, 1, -2.}, {2, 2, 3.}, {3, 2, -2.}, {3, 3, 3.}});
  internal::Zero_fill_incomplete_cholesky factor;
  factor.compute(kershaw);
  ASSERT_EQ(factor.info(), Eigen::Success);
  EXPECT_DOUBLE_EQ(factor.shift(), 0.128);
  // The tridiagonal part alone needs no shift, but starts from the one that worked.
  factor.compute(
    symmetric_matrix(4, {{0, 0, 3.}, {1, 0, -1.}, {1, 1, 3.}, {2, 1, -1.}, {2, 2, 3.}, {3, 2, -1.}, {3, 3, 3.}}));
  ASSERT_EQ(factor.info(), Eigen::Success);
  EXPECT_DOUBLE_EQ(factor.shift(), 0.128);
  // Still a preconditioner: conjugate gradients solve Kershaw's system.
  Eigen::VectorXd x;
  iterations_to<internal::Zero_fill_incomplete_cholesky>(kershaw, Eigen::VectorXd::Ones(4), 1e-12, x);
  EXPECT_LT((kershaw * x - Eigen::VectorXd::Ones(4)).norm(), 1e-10);
}

TEST(IncompleteCholesky, ReportsAMatrixItCannotFactorise)
{
  internal::Zero_fill_incomplete_cholesky factor;
  // A diagonal entry not positive, one not stored, a value not finite.
  factor.compute(symmetric_matrix(2, {{0, 0, 1.}, {1, 0, 0.5}, {1, 1, -1.}}));
  EXPECT_EQ(factor.info(), Eigen::NumericalIssue);
  factor.compute(symmetric_matrix(2, {{0, 0, 1.}, {1, 0, 0.5}}));
  EXPECT_EQ(factor.info(), Eigen::NumericalIssue);
  factor.compute(symmetric_matrix(2, {{0, 0, 1.}, {1, 0, std::nan("")}, {1, 1, 1.}}));
  EXPECT_EQ(factor.info(), Eigen::NumericalIssue);
  EXPECT_EQ(factor.shift(), 0.) << "a failure does not leave its shift to the next matrix";
  // The screened solver then reports the failure instead of a result.
  const Flipped_sphere s = capped_sphere(500, 23);
  internal::Default_screened_laplacian_solver solver(internal::combinatorial_laplacian(s.neighborhoods.graph), 1.);
  ASSERT_TRUE(solver.is_iterative());
  std::vector<double> weights(s.normals.size(), 1.);
  weights[7] = std::nan("");
  std::vector<Vector> smoothed;
  EXPECT_FALSE(internal::smooth_normals(solver, s.normals, weights, smoothed));
}
