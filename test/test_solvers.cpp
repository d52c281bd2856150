// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The sparse solvers of the screened systems (screened_laplacian_solver.h)
// and the matrices they are assembled from (laplacian.h, screened_matrix.h),
// each on its own on analytic shapes (test_incomplete_cholesky.cpp has their
// preconditioner).

#include "flipped_sphere.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <type_traits>
#include <vector>

namespace internal = CGAL::Orient_by_contraction_visibility::internal;
using internal::Point;
using internal::Vector;
using test_support::capped_sphere;
using test_support::Direct_traits;
using test_support::Flipped_sphere;
using test_support::outward;
using test_support::sides_differing;

namespace {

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

/// The majority step's system on the capped sphere: the cap unweighted, the
/// rest pinned with the largest weight the viewcube's votes give (14^2).
template <typename Solver>
std::vector<Vector> corrected_cap(Solver& solver, const Flipped_sphere& s)
{
  std::vector<double> weights;
  for (const Point& p : s.sphere.points)
    weights.push_back(p.z() > 0.6 ? 0. : 196.);
  std::vector<Vector> smoothed;
  EXPECT_TRUE(internal::smooth_normals(solver, s.normals, weights, smoothed));
  return internal::flip(s.normals, smoothed);
}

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
  Flipped_sphere s = capped_sphere(5000, 21);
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

TEST(SizedLdlt, AnalysesFactorsAndSolvesAsEigensSimplicialLdltBitForBit)
{
  // L^T L + I of a sphere with an isolated point, then three screenings of
  // it factorised one after the other by the same solver, as in a run.
  Flipped_sphere s = capped_sphere(3000, 17);
  internal::Neighbor_graph graph = s.neighborhoods.graph;
  graph.row_begin.push_back(graph.row_begin.back());
  const internal::Sparse_matrix base = internal::gram_plus_identity(internal::combinatorial_laplacian(graph));
  internal::Sized_simplicial_ldlt sized;
  Eigen::SimplicialLDLT<internal::Sparse_matrix> eigen;
  sized.analyzePattern(base);
  eigen.analyzePattern(base);
  ASSERT_EQ(sized.info(), Eigen::Success);
  const auto indices = [](const auto& permutation) {
    return std::vector<int>(permutation.indices().data(), permutation.indices().data() + permutation.size());
  };
  EXPECT_EQ(indices(sized.permutationP()), indices(eigen.permutationP()));
  EXPECT_EQ(sized.factor_nonzeros(), eigen.matrixL().nestedExpression().nonZeros());
  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(-1., 1.);
  const Eigen::MatrixX3d b = Eigen::MatrixX3d::NullaryExpr(base.rows(), 3, [&] { return uniform(random); });
  for (double screening : {1., 0.01, 196.})
  {
    SCOPED_TRACE(screening);
    internal::Sparse_matrix matrix = base;
    for (Eigen::Index i = 0; i < matrix.rows(); i += 3)
      matrix.coeffRef(i, i) += screening;
    sized.factorize(matrix);
    eigen.factorize(matrix);
    ASSERT_EQ(sized.info(), Eigen::Success);
    const Eigen::VectorXd sized_d = sized.vectorD(), eigen_d = eigen.vectorD();
    EXPECT_EQ(std::vector<double>(sized_d.data(), sized_d.data() + sized_d.size()),
              std::vector<double>(eigen_d.data(), eigen_d.data() + eigen_d.size()));
    const Eigen::MatrixX3d sized_x = sized.solve(b), eigen_x = eigen.solve(b);
    EXPECT_EQ(std::vector<double>(sized_x.data(), sized_x.data() + sized_x.size()),
              std::vector<double>(eigen_x.data(), eigen_x.data() + eigen_x.size()));
  }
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
  const Flipped_sphere s = capped_sphere(4000, 8);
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
  const Flipped_sphere s = capped_sphere(4000, 11);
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
  const Flipped_sphere s = capped_sphere(4000, 12);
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
  const Flipped_sphere s = capped_sphere(4000, 13);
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
  const Flipped_sphere s = capped_sphere(4000, 9);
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
  const Flipped_sphere s = capped_sphere(2000, 10);
  internal::Screened_laplacian_solver<Iterative_traits> one_iteration(
    internal::combinatorial_laplacian(s.neighborhoods.graph), iterative(1e-12, 1));
  std::vector<Vector> smoothed;
  EXPECT_TRUE(
    internal::smooth_normals(one_iteration, s.normals, std::vector<double>(s.normals.size(), 1e-3), smoothed));
  ASSERT_EQ(smoothed.size(), s.normals.size());
  for (const Vector& v : smoothed)
    EXPECT_TRUE(std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()));
}

TEST(DefaultSolver, FactorisesASurfaceAndIteratesOnAThickCloud)
{
  const Flipped_sphere surface = capped_sphere(20000, 11);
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
  EXPECT_LT(double(sides_differing(by_default, by_factorisation, half.target)), 0.001 * double(half.target.size()));
}

TEST(DefaultSolver, ScreeningStrongerThanTheGramDiagonalOnATenthOfThePointsIsStrong)
{
  const Flipped_sphere s = capped_sphere(2000, 15);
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
  const Flipped_sphere s = capped_sphere(20000, 14);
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
    EXPECT_LT(double(sides_differing(smoothed, smoothed_exactly, half.target)), 0.001 * double(smoothed.size()));
  }
  EXPECT_EQ(contracted[0], contracted[1]) << "the analysis on a second thread changes nothing";
}

TEST(DefaultSolver, WithoutAContractionTheFirstSmoothingIsSolvedAsTheLaterOnes)
{
  const Flipped_sphere s = capped_sphere(20000, 16);
  const internal::Sparse_matrix laplacian = internal::combinatorial_laplacian(s.neighborhoods.graph);
  internal::Screened_laplacian_solver<Direct_traits> direct(laplacian, Direct_traits());
  const shapes::Half_confident half = shapes::half_confident(s.sphere);
  std::vector<double> weak_weights(half.weights);
  for (double& w : weak_weights)
    w *= 0.01;
  std::vector<Vector> weakly_smoothed_exactly;
  ASSERT_TRUE(internal::smooth_normals(direct, half.target, weak_weights, weakly_smoothed_exactly));
  for (bool in_parallel : {false, true})
  {
    internal::Default_screened_laplacian_solver solver(laplacian, 0., in_parallel);
    solver.start_without_contraction();
    // The first system is weakly screened: factorised at once, not left to conjugate gradients at 1e-6.
    std::vector<Vector> weakly_smoothed;
    ASSERT_TRUE(internal::smooth_normals(solver, half.target, weak_weights, weakly_smoothed));
    EXPECT_EQ(weakly_smoothed, weakly_smoothed_exactly);
    EXPECT_FALSE(solver.is_iterative());
    solver.start_without_contraction(); // a second call changes nothing
    ASSERT_TRUE(internal::smooth_normals(solver, half.target, weak_weights, weakly_smoothed));
    EXPECT_EQ(weakly_smoothed, weakly_smoothed_exactly);
  }
}
