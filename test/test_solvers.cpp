// SPDX-License-Identifier: GPL-3.0-or-later
// The sparse solvers of the screened systems (screened_laplacian_solver.h),
// the matrices they are assembled from (laplacian.h, screened_matrix.h) and
// their preconditioner (incomplete_cholesky.h), and the smoothing's skipped
// scales, each on its own on analytic shapes.

#include "shapes.h"

#include <CGAL/orient_by_contraction_visibility.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <type_traits>
#include <vector>

namespace internal = CGAL::Orient_by_contraction_visibility::internal;
using internal::Point;
using internal::Vector;

namespace {

typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > Direct_traits;
typedef CGAL::Eigen_solver_traits<Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                                                           Eigen::IncompleteCholesky<double> > >
  Iterative_traits;

Iterative_traits iterative(double tolerance, int maximum_iterations = -1)
{
  Iterative_traits traits;
  traits.solver().setTolerance(tolerance);
  if (maximum_iterations > 0)
    traits.solver().setMaxIterations(maximum_iterations);
  return traits;
}

/// A sphere with its neighbour graph and normals flipped on a cap (z > 0.6).
struct Capped_sphere
{
  shapes::Sample sphere;
  internal::Neighborhoods neighborhoods;
  std::vector<Vector> normals;
};

Capped_sphere capped_sphere(std::size_t n, unsigned seed)
{
  Capped_sphere s;
  s.sphere = shapes::sphere(n, Point(0, 0, 0), 0.8, seed);
  s.neighborhoods =
    internal::tangential_neighborhoods<CGAL::Sequential_tag>(s.sphere.points, s.sphere.true_normals, 10);
  for (std::size_t i = 0; i < s.sphere.points.size(); ++i)
    s.normals.push_back(s.sphere.points[i].z() > 0.6 ? -s.sphere.true_normals[i] : s.sphere.true_normals[i]);
  return s;
}

/// The majority step's system on the capped sphere: the cap unweighted, the
/// rest pinned with the largest weight the viewcube's votes give (14^2).
template <typename Solver>
std::vector<Vector> corrected_cap(Solver& solver, const Capped_sphere& s)
{
  std::vector<double> weights;
  for (const Point& p : s.sphere.points)
    weights.push_back(p.z() > 0.6 ? 0. : 196.);
  std::vector<Vector> smoothed;
  EXPECT_TRUE(internal::smooth_normals(solver, s.normals, weights, smoothed));
  return internal::flip(s.normals, smoothed);
}

std::size_t outward(const std::vector<Vector>& normals, const shapes::Sample& sample)
{
  std::size_t count = 0;
  for (std::size_t i = 0; i < normals.size(); ++i)
    count += normals[i] * sample.true_normals[i] > 0.;
  return count;
}

/// A solver that counts its solves.
template <typename Solver>
struct Counting_solver
{
  Solver& solver;
  std::size_t solves = 0;
  bool solve(const std::vector<double>& d, const Eigen::MatrixX3d& b, Eigen::MatrixX3d& x,
             const Eigen::MatrixX3d* start)
  {
    ++solves;
    return solver.solve(d, b, x, start);
  }
  bool solve_with_fixed(const std::vector<char>& fixed, const Eigen::MatrixX3d& b, Eigen::MatrixX3d& x)
  {
    ++solves;
    return solver.solve_with_fixed(fixed, b, x);
  }
};

/// The same compressed arrays, entry for entry.
void expect_bit_for_bit(const internal::Sparse_matrix& assembled, const internal::Sparse_matrix& expected)
{
  ASSERT_TRUE(assembled.isCompressed());
  ASSERT_EQ(assembled.nonZeros(), expected.nonZeros());
  const auto as_vector = [](const auto* begin, Eigen::Index size) {
    return std::vector<typename std::remove_const<typename std::remove_pointer<decltype(begin)>::type>::type>(
      begin, begin + size);
  };
  EXPECT_EQ(as_vector(assembled.outerIndexPtr(), assembled.cols() + 1),
            as_vector(expected.outerIndexPtr(), expected.cols() + 1));
  EXPECT_EQ(as_vector(assembled.innerIndexPtr(), assembled.nonZeros()),
            as_vector(expected.innerIndexPtr(), expected.nonZeros()));
  EXPECT_EQ(as_vector(assembled.valuePtr(), assembled.nonZeros()),
            as_vector(expected.valuePtr(), expected.nonZeros()));
}

} // namespace

TEST(ScreenedMatrix, IsEigensProductPlusIdentityBitForBit)
{
  Capped_sphere s = capped_sphere(5000, 21);
  internal::Neighbor_graph graph = s.neighborhoods.graph;
  graph.row_begin.push_back(graph.row_begin.back()); // an isolated point: an empty column of L
  const internal::Sparse_matrix laplacian = internal::combinatorial_laplacian(graph);
  internal::Sparse_matrix identity(laplacian.rows(), laplacian.cols());
  identity.setIdentity();
  internal::Sparse_matrix expected = laplacian.transpose() * laplacian + identity;
  expected.makeCompressed();
  // On one thread, and with the columns split among the hardware's threads.
  for (bool in_parallel : {false, true})
  {
    SCOPED_TRACE(in_parallel ? "in parallel" : "on one thread");
    expect_bit_for_bit(internal::gram_plus_identity(laplacian, in_parallel), expected);
  }
  EXPECT_EQ(internal::gram_plus_identity(laplacian).coeff(laplacian.rows() - 1, laplacian.cols() - 1), 1.);
}

TEST(Laplacian, RowsSumToZeroAndSkipIsolatedPoints)
{
  internal::Neighbor_graph graph;
  graph.row_begin = {0, 2, 3, 4, 4};
  graph.neighbors = {1, 2, 0, 0};
  const internal::Sparse_matrix L = internal::combinatorial_laplacian(graph);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(4);
  EXPECT_LT((L * ones).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(L.coeff(0, 0), 1.);
  EXPECT_DOUBLE_EQ(L.coeff(0, 1), -0.5);
  EXPECT_EQ(L.row(3).norm(), 0.);
}

TEST(Laplacian, IsIMinusTheMeanOfTheNeighboursEntryForEntry)
{
  const shapes::Sample sphere = shapes::sphere(3000, Point(0, 0, 0), 0.8, 5);
  internal::Neighbor_graph graph =
    internal::tangential_neighborhoods<CGAL::Sequential_tag>(sphere.points, sphere.true_normals, 10).graph;
  graph.row_begin.push_back(graph.row_begin.back()); // an isolated point
  const internal::Sparse_matrix L = internal::combinatorial_laplacian(graph);
  std::vector<Eigen::Triplet<double> > entries;
  for (std::size_t i = 0; i < graph.number_of_points(); ++i)
  {
    if (graph.degree(i) == 0)
      continue;
    entries.emplace_back(int(i), int(i), 1.);
    for (const std::size_t* j = graph.begin(i); j != graph.end(i); ++j)
      entries.emplace_back(int(i), int(*j), -(1. / double(graph.degree(i))));
  }
  internal::Sparse_matrix expected(L.rows(), L.cols());
  expected.setFromTriplets(entries.begin(), entries.end());
  expect_bit_for_bit(L, expected);
}

TEST(ScreenedSolver, ConjugateGradientsCorrectAFlippedCapUnderTheLargestWeights)
{
  // Started from the target, a residual relative to the weighted right-hand
  // side would be below any tolerance at once and leave the cap flipped: the
  // solver iterates on the correction instead.
  const Capped_sphere s = capped_sphere(4000, 8);
  const internal::Sparse_matrix laplacian = internal::combinatorial_laplacian(s.neighborhoods.graph);
  internal::Screened_laplacian_solver<Direct_traits> direct(laplacian, Direct_traits());
  internal::Screened_laplacian_solver<Iterative_traits> conjugate_gradients(laplacian, iterative(1e-4));
  const std::vector<Vector> by_factorisation = corrected_cap(direct, s);
  const std::vector<Vector> by_iterations = corrected_cap(conjugate_gradients, s);
  EXPECT_EQ(outward(by_factorisation, s.sphere), s.sphere.points.size());
  EXPECT_EQ(outward(by_iterations, s.sphere), s.sphere.points.size());
}

TEST(ScreenedSolver, AFixedMajorityCorrectsTheCapAlikeWithBothSolvers)
{
  const Capped_sphere s = capped_sphere(4000, 11);
  const internal::Sparse_matrix laplacian = internal::combinatorial_laplacian(s.neighborhoods.graph);
  internal::Screened_laplacian_solver<Direct_traits> direct(laplacian, Direct_traits());
  internal::Screened_laplacian_solver<Iterative_traits> conjugate_gradients(laplacian, iterative(1e-8));
  std::vector<char> fixed;
  for (const Point& p : s.sphere.points)
    fixed.push_back(p.z() <= 0.6);
  const Eigen::MatrixX3d b = internal::to_rows(s.normals);
  Eigen::MatrixX3d by_factorisation, by_iterations;
  ASSERT_TRUE(direct.solve_with_fixed(fixed, b, by_factorisation));
  ASSERT_TRUE(conjugate_gradients.solve_with_fixed(fixed, b, by_iterations));
  double largest_difference = 0.;
  for (Eigen::Index i = 0; i < b.rows(); ++i)
  {
    if (fixed[std::size_t(i)])
    {
      EXPECT_EQ(by_factorisation.row(i), b.row(i)) << i;
      EXPECT_EQ(by_iterations.row(i), b.row(i)) << i;
    }
    largest_difference = (std::max)(largest_difference, (by_factorisation.row(i) - by_iterations.row(i)).norm());
  }
  EXPECT_LT(largest_difference, 1e-4);
  const std::vector<Vector> corrected = internal::flip(s.normals, internal::from_rows<Vector>(by_factorisation));
  EXPECT_EQ(outward(corrected, s.sphere), s.sphere.points.size());
  // Nothing free: nothing to solve.
  Eigen::MatrixX3d unchanged;
  ASSERT_TRUE(direct.solve_with_fixed(std::vector<char>(fixed.size(), 1), b, unchanged));
  EXPECT_EQ(unchanged, b);
}

TEST(ScreenedSolver, ColumnsInParallelGiveTheSerialSolveExactly)
{
  const Capped_sphere s = capped_sphere(4000, 12);
  const internal::Sparse_matrix laplacian = internal::combinatorial_laplacian(s.neighborhoods.graph);
  internal::Screened_laplacian_solver<Iterative_traits> serial(laplacian, iterative(1e-4));
  internal::Screened_laplacian_solver<Iterative_traits> parallel(laplacian, iterative(1e-4), true);
  std::vector<double> weights;
  for (const Point& p : s.sphere.points)
    weights.push_back(p.x() > 0. ? 1. : 0.01);
  std::vector<Vector> by_serial, by_parallel;
  ASSERT_TRUE(internal::smooth_normals(serial, s.normals, weights, by_serial));
  ASSERT_TRUE(internal::smooth_normals(parallel, s.normals, weights, by_parallel));
  ASSERT_EQ(by_serial.size(), by_parallel.size());
  std::size_t moved = 0;
  for (std::size_t i = 0; i < by_serial.size(); ++i)
  {
    EXPECT_EQ(by_serial[i], by_parallel[i]) << i;
    moved += by_serial[i] != s.normals[i];
  }
  EXPECT_GT(moved, 0u) << "the smoothing did something";
}

/// The columns of X iterated together (conjugate_gradient_columns.h), all
/// three or split as the parallel solve splits them, against Eigen's
/// ConjugateGradient::solve(), which goes column by column.
template <typename Preconditioner>
void expect_columns_together_as_eigen(const internal::Sparse_matrix& matrix, const Eigen::MatrixX3d& b)
{
  Eigen::ConjugateGradient<internal::Sparse_matrix, Eigen::Lower | Eigen::Upper, Preconditioner> eigen;
  eigen.setTolerance(1e-6);
  eigen.compute(matrix);
  ASSERT_EQ(eigen.info(), Eigen::Success);
  const Eigen::MatrixX3d by_eigen = eigen.solve(b);
  Eigen::MatrixX3d together(b.rows(), 3), split(b.rows(), 3);
  internal::conjugate_gradient_columns(matrix, b, eigen.preconditioner(), eigen.maxIterations(), eigen.tolerance(),
                                       {0, 1, 2}, together);
  internal::conjugate_gradient_columns(matrix, b, eigen.preconditioner(), eigen.maxIterations(), eigen.tolerance(),
                                       {1}, split);
  internal::conjugate_gradient_columns(matrix, b, eigen.preconditioner(), eigen.maxIterations(), eigen.tolerance(),
                                       {0, 2}, split);
  for (Eigen::Index i = 0; i < b.rows(); ++i)
    for (Eigen::Index c = 0; c < 3; ++c)
    {
      EXPECT_EQ(together(i, c), by_eigen(i, c)) << i << ", " << c;
      EXPECT_EQ(split(i, c), by_eigen(i, c)) << i << ", " << c;
    }
  EXPECT_GT(eigen.iterations(), 2) << "the columns needed iterations";
}

TEST(ScreenedSolver, ColumnsIteratedTogetherGiveEigensConjugateGradientsExactly)
{
  // The screened system of a flipped cap: its three columns converge after
  // different numbers of iterations; a zero column needs none.
  const Capped_sphere s = capped_sphere(4000, 13);
  const internal::Sparse_matrix laplacian = internal::combinatorial_laplacian(s.neighborhoods.graph);
  internal::Sparse_matrix matrix = laplacian.transpose() * laplacian;
  Eigen::MatrixX3d b = internal::to_rows(s.normals);
  for (Eigen::Index i = 0; i < b.rows(); ++i)
  {
    const double d = s.sphere.points[std::size_t(i)].z() > 0.6 ? 0.01 : 1.;
    matrix.coeffRef(i, i) += d;
    b.row(i) *= d;
  }
  matrix.makeCompressed();
  expect_columns_together_as_eigen<internal::Zero_fill_incomplete_cholesky>(matrix, b);
  expect_columns_together_as_eigen<Eigen::DiagonalPreconditioner<double> >(matrix, b);
  b.col(1).setZero();
  expect_columns_together_as_eigen<internal::Zero_fill_incomplete_cholesky>(matrix, b);
}

TEST(ScreenedSolver, ConjugateGradientsContractLikeTheFactorisation)
{
  const Capped_sphere s = capped_sphere(4000, 9);
  const internal::Sparse_matrix laplacian = internal::combinatorial_laplacian(s.neighborhoods.graph);
  internal::Screened_laplacian_solver<Direct_traits> direct(laplacian, Direct_traits());
  internal::Screened_laplacian_solver<Iterative_traits> conjugate_gradients(laplacian, iterative(1e-4));
  const double w_l = 1. / (5. * s.neighborhoods.mean_extent);
  std::vector<Point> exact, approximate;
  ASSERT_TRUE(internal::contract_points(direct, s.sphere.points, w_l, 2., exact));
  ASSERT_TRUE(internal::contract_points(conjugate_gradients, s.sphere.points, w_l, 2., approximate));
  double largest_difference = 0., mean_move = 0.;
  for (std::size_t i = 0; i < exact.size(); ++i)
  {
    largest_difference = (std::max)(largest_difference, std::sqrt(CGAL::squared_distance(exact[i], approximate[i])));
    mean_move += std::sqrt(CGAL::squared_distance(exact[i], s.sphere.points[i])) / double(exact.size());
  }
  EXPECT_GT(mean_move, 0.);
  EXPECT_LT(largest_difference, 0.01 * mean_move);
}

TEST(ScreenedSolver, AnIterativeResultStoppedByItsLimitIsKept)
{
  const Capped_sphere s = capped_sphere(2000, 10);
  internal::Screened_laplacian_solver<Iterative_traits> one_iteration(
    internal::combinatorial_laplacian(s.neighborhoods.graph), iterative(1e-12, 1));
  std::vector<Vector> smoothed;
  EXPECT_TRUE(
    internal::smooth_normals(one_iteration, s.normals, std::vector<double>(s.normals.size(), 1e-3), smoothed));
  ASSERT_EQ(smoothed.size(), s.normals.size());
  for (const Vector& v : smoothed)
    EXPECT_TRUE(std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()));
}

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
Sparse screened_system(const Capped_sphere& s)
{
  const Sparse laplacian = internal::combinatorial_laplacian(s.neighborhoods.graph);
  Sparse matrix = Sparse(laplacian.transpose() * laplacian);
  for (std::size_t i = 0; i < s.sphere.points.size(); ++i)
    matrix.coeffRef(Eigen::Index(i), Eigen::Index(i)) += s.sphere.points[i].z() > 0.6 ? 0.01 : 1.;
  matrix.makeCompressed();
  return matrix;
}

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

TEST(IncompleteCholesky, PreconditionsTheScreenedSystemsOfASurface)
{
  const Capped_sphere s = capped_sphere(4000, 22);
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
  const Capped_sphere s = capped_sphere(4000, 22);
  const Sparse matrix = screened_system(s);
  const Eigen::VectorXd b = internal::to_rows(s.normals).col(2);
  internal::Zero_fill_incomplete_cholesky factor;
  factor.compute(matrix);
  ASSERT_EQ(factor.info(), Eigen::Success);
  ASSERT_GT(factor.shift(), 0.) << "no breakdown: the test needs one";
  const Eigen::VectorXd after_breakdowns = factor.solve(b);
  const double shift = factor.shift();
  factor.compute(matrix);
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
  const Capped_sphere s = capped_sphere(500, 23);
  internal::Default_screened_laplacian_solver solver(internal::combinatorial_laplacian(s.neighborhoods.graph), 1.);
  ASSERT_TRUE(solver.is_iterative());
  std::vector<double> weights(s.normals.size(), 1.);
  weights[7] = std::nan("");
  std::vector<Vector> smoothed;
  EXPECT_FALSE(internal::smooth_normals(solver, s.normals, weights, smoothed));
}

TEST(DefaultSolver, FactorisesASurfaceAndIteratesOnAThickCloud)
{
  const Capped_sphere surface = capped_sphere(20000, 11);
  EXPECT_FALSE(
    internal::Default_screened_laplacian_solver(internal::combinatorial_laplacian(surface.neighborhoods.graph))
      .is_iterative());
  // A sphere whose points are moved 3 % of its diagonal in random directions:
  // its neighbour graph is a shell of some thickness, and the factor fills in.
  shapes::Sample thick = shapes::sphere(20000, Point(0, 0, 0), 0.8, 12);
  std::mt19937 random(13);
  for (Point& p : thick.points)
    p = p + 0.03 * 1.6 * shapes::random_direction(random);
  const internal::Neighborhoods cloud =
    internal::tangential_neighborhoods<CGAL::Sequential_tag>(thick.points, thick.true_normals, 10);
  internal::Default_screened_laplacian_solver solver(internal::combinatorial_laplacian(cloud.graph));
  EXPECT_TRUE(solver.is_iterative());
  // The cloud's edges leave its tangent planes steeply enough to skip the factor's analysis, the surface's not.
  const double cloud_slope = internal::mean_edge_slope(cloud.graph, thick.points, thick.true_normals);
  EXPECT_GT(cloud_slope, internal::Default_screened_laplacian_solver::thick_edge_slope);
  EXPECT_LT(
    internal::mean_edge_slope(surface.neighborhoods.graph, surface.sphere.points, surface.sphere.true_normals),
    internal::Default_screened_laplacian_solver::thick_edge_slope);
  EXPECT_TRUE(
    internal::Default_screened_laplacian_solver(internal::combinatorial_laplacian(cloud.graph), cloud_slope)
      .is_iterative());
  // Either way the result is the factorisation's up to signs that barely matter.
  internal::Screened_laplacian_solver<Direct_traits> direct(internal::combinatorial_laplacian(cloud.graph),
                                                            Direct_traits());
  const shapes::Half_confident half = shapes::half_confident(thick);
  std::vector<Vector> by_default, by_factorisation;
  ASSERT_TRUE(internal::smooth_normals(solver, half.target, half.weights, by_default));
  ASSERT_TRUE(internal::smooth_normals(direct, half.target, half.weights, by_factorisation));
  std::size_t differ = 0;
  for (std::size_t i = 0; i < half.target.size(); ++i)
    differ += (by_default[i] * half.target[i] > 0.) != (by_factorisation[i] * half.target[i] > 0.);
  EXPECT_LT(double(differ), 0.001 * double(half.target.size()));
}

TEST(DefaultSolver, ScreeningStrongerThanTheGramDiagonalOnATenthOfThePointsIsStrong)
{
  const Capped_sphere s = capped_sphere(2000, 15);
  internal::Default_screened_laplacian_solver solver(internal::combinatorial_laplacian(s.neighborhoods.graph));
  const std::size_t n = s.normals.size();
  const internal::Screened_matrix<internal::Sparse_matrix> matrix(
    internal::combinatorial_laplacian(s.neighborhoods.graph), false);
  std::vector<double> d(n, 0.);
  const std::size_t tenth = (n + 9) / 10;
  for (std::size_t i = 0; i < tenth; ++i)
    d[i] = matrix.gram_diagonal(i);
  EXPECT_TRUE(solver.is_strongly_screened(d));
  d[0] *= 0.999;
  EXPECT_FALSE(solver.is_strongly_screened(d));
  EXPECT_FALSE(solver.is_strongly_screened(std::vector<double>(n, 1e-4)));
  EXPECT_FALSE(solver.is_strongly_screened(std::vector<double>(n, std::nan(""))));
}

TEST(DefaultSolver, ContractsLikeTheFactorisationWhileItsPatternIsAnalysed)
{
  const Capped_sphere s = capped_sphere(20000, 14);
  const internal::Sparse_matrix laplacian = internal::combinatorial_laplacian(s.neighborhoods.graph);
  const double w_l = 1. / (5. * s.neighborhoods.mean_extent);
  internal::Screened_laplacian_solver<Direct_traits> direct(laplacian, Direct_traits());
  std::vector<Point> exact;
  ASSERT_TRUE(internal::contract_points(direct, s.sphere.points, w_l, 2., exact));
  const shapes::Half_confident half = shapes::half_confident(s.sphere);
  std::vector<Vector> smoothed_exactly;
  ASSERT_TRUE(internal::smooth_normals(direct, half.target, half.weights, smoothed_exactly));
  // The same votes at the second confidence scale pin no point as strongly as its row of L^T L.
  std::vector<double> weak_weights(half.weights);
  for (double& w : weak_weights)
    w *= 0.01;
  std::vector<Vector> weakly_smoothed_exactly;
  ASSERT_TRUE(internal::smooth_normals(direct, half.target, weak_weights, weakly_smoothed_exactly));
  std::vector<std::vector<Point> > contracted;
  for (bool in_parallel : {false, true})
  {
    internal::Default_screened_laplacian_solver solver(laplacian, 0., in_parallel);
    contracted.emplace_back();
    ASSERT_TRUE(internal::contract_points(solver, s.sphere.points, w_l, 2., contracted.back()));
    double largest_difference = 0., largest_move = 0.;
    for (std::size_t i = 0; i < exact.size(); ++i)
    {
      largest_difference =
        (std::max)(largest_difference, std::sqrt(CGAL::squared_distance(exact[i], contracted.back()[i])));
      largest_move = (std::max)(largest_move, std::sqrt(CGAL::squared_distance(exact[i], s.sphere.points[i])));
    }
    EXPECT_GT(largest_difference, 0.) << "the first system is solved by conjugate gradients";
    EXPECT_LT(largest_difference, 1e-4 * largest_move) << largest_move;
    // The weakly screened systems after it are factorised, as the direct solver does.
    EXPECT_FALSE(solver.is_iterative());
    std::vector<Vector> weakly_smoothed;
    ASSERT_TRUE(internal::smooth_normals(solver, half.target, weak_weights, weakly_smoothed));
    EXPECT_EQ(weakly_smoothed, weakly_smoothed_exactly);
    // Half the points pinned by their votes: conjugate gradients, the factorisation's signs.
    std::vector<Vector> smoothed;
    ASSERT_TRUE(internal::smooth_normals(solver, half.target, half.weights, smoothed));
    EXPECT_NE(smoothed, smoothed_exactly) << "a strongly screened system is solved by conjugate gradients";
    std::size_t differ = 0;
    for (std::size_t i = 0; i < smoothed.size(); ++i)
      differ += (smoothed[i] * half.target[i] > 0.) != (smoothed_exactly[i] * half.target[i] > 0.);
    EXPECT_LT(double(differ), 0.001 * double(smoothed.size()));
  }
  EXPECT_EQ(contracted[0], contracted[1]) << "the analysis on a second thread changes nothing";
}

TEST(SmoothVotes, LaterScalesAreNotSolvedOnceEveryPieceIsConsistent)
{
  // Votes that orient a sphere outward everywhere: the first scale leaves no
  // disagreement on reliable edges, so the second is not solved.
  const Capped_sphere s = capped_sphere(3000, 16);
  const std::vector<Point>& points = s.sphere.points;
  std::vector<Point> contracted;
  for (const Point& p : points)
    contracted.push_back(CGAL::ORIGIN + 0.98 * (p - CGAL::ORIGIN));
  std::size_t number_of_components = 0;
  const std::vector<std::size_t> component = internal::label_components(
    s.neighborhoods.graph, [](std::size_t, std::size_t) { return true; }, number_of_components);
  const auto must_agree = internal::reliable_edges(s.neighborhoods.graph, points, s.normals);
  internal::Screened_laplacian_solver<Direct_traits> direct(internal::combinatorial_laplacian(s.neighborhoods.graph),
                                                            Direct_traits());
  const auto smooth = [&](const std::vector<int>& votes, const std::vector<double>& scales, std::size_t& solves) {
    Counting_solver<internal::Screened_laplacian_solver<Direct_traits> > counting{direct};
    std::vector<Vector> oriented;
    std::size_t scales_done = 0;
    const std::vector<double> no_facing_votes;
    const internal::Smoothing_domain domain{
      s.neighborhoods.graph, component, number_of_components, must_agree, s.normals, no_facing_votes};
    EXPECT_TRUE(internal::smooth_votes(
      counting, domain, internal::side_votes(s.normals, points, contracted, votes), 1., scales,
      [&](std::size_t) { return ++scales_done > 0; }, nullptr, oriented));
    EXPECT_EQ(scales_done, scales.size()) << "progress counts every scale, solved or not";
    solves = counting.solves;
    return oriented;
  };
  std::size_t solves = 0;
  const std::vector<Vector> consistent = smooth(std::vector<int>(points.size(), 3), {1., 0.01}, solves);
  EXPECT_EQ(outward(consistent, s.sphere), points.size());
  EXPECT_EQ(solves, 2u) << "each scale solves twice: the second was solved";
}
