// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one linear system behind the contraction (eq. 1-2) and both smoothings
// (eq. 4 and 5). Each is a least-squares problem [a L; W] X = [0; W B] whose
// normal equations are
//     (L^T L + diag(d)) X = diag(d) B,   d = W^2 / a^2,
// so the three matrices share the pattern of L^T L + I (screened_matrix.h):
// it is analysed once and only the numeric factorisation is redone per
// diagonal.
//
// Only the signs of the smoothed normals are read afterwards, and the
// contracted points only feed the visibility test, so an iterative solver
// stopped on a loose tolerance serves as well as a factorisation. By default
// the factorisation is used where its factor stays sparse (clean, surface-like
// neighbour graphs) and conjugate gradients elsewhere: with noise the graph
// thickens and the factor fills in (doc/tuning.md, "Sparse solver"). Systems
// that pin most points converge fast, and take conjugate gradients even where
// the factor is kept.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SCREENED_LAPLACIAN_SOLVER_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SCREENED_LAPLACIAN_SOLVER_H

#include <CGAL/Orient_by_contraction_visibility/internal/conjugate_gradient_columns.h>
#include <CGAL/Orient_by_contraction_visibility/internal/incomplete_cholesky.h>
#include <CGAL/Orient_by_contraction_visibility/internal/laplacian.h>
#include <CGAL/Orient_by_contraction_visibility/internal/screened_matrix.h>

#include <CGAL/Eigen_solver_traits.h>

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <future>
#include <memory>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// Points or vectors as the rows of an n x 3 matrix, and back.
template <typename Point_or_vector>
Eigen::MatrixX3d to_rows(const std::vector<Point_or_vector>& items)
{
  Eigen::MatrixX3d rows(Eigen::Index(items.size()), 3);
  for (std::size_t i = 0; i < items.size(); ++i)
    rows.row(Eigen::Index(i)) << items[i].x(), items[i].y(), items[i].z();
  return rows;
}

template <typename Point_or_vector>
std::vector<Point_or_vector> from_rows(const Eigen::MatrixX3d& rows)
{
  std::vector<Point_or_vector> items;
  items.reserve(std::size_t(rows.rows()));
  for (Eigen::Index i = 0; i < rows.rows(); ++i)
    items.emplace_back(rows(i, 0), rows(i, 1), rows(i, 2));
  return items;
}

template <typename T>
struct Is_eigen_solver_traits : std::false_type
{};
template <typename EigenSolver>
struct Is_eigen_solver_traits<CGAL::Eigen_solver_traits<EigenSolver> > : std::true_type
{};

/// Eigen's iterative solvers (ConjugateGradient, ...) start from a guess.
template <typename EigenSolver>
struct Is_iterative_solver : std::is_base_of<Eigen::IterativeSolverBase<EigenSolver>, EigenSolver>
{};

/// Eigen's ConjugateGradient on the full symmetric matrix (Lower | Upper).
template <typename EigenSolver>
struct Is_full_conjugate_gradient : std::false_type
{};
template <typename Matrix, typename Preconditioner>
struct Is_full_conjugate_gradient<Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper, Preconditioner> >
  : std::true_type
{};

/// Eigen's SimplicialLDLT on the matrices of this package, stored whole with
/// a symmetric pattern and every diagonal entry (L^T L + D), which also tells,
/// once the pattern is analysed and before any numeric work, how many
/// non-zeros its factor will have. Eigen's analysis copies the matrix into a
/// symmetric one and forms the pattern of A^T + A for its AMD ordering, and
/// each factorisation permutes the matrix into a fresh copy: new memory each
/// time, a page fault per 4 KB (doc/tuning.md, "The analysis without copies").
/// Here the ordering reads the matrix's own pattern, which is that of A^T + A,
/// so the permutation is Eigen's, and the permuted matrix is kept from one
/// factorisation to the next, the same arithmetic on the same values.
class Sized_simplicial_ldlt : public Eigen::SimplicialLDLT<Sparse_matrix>
{
public:
  Eigen::Index factor_nonzeros() const { return m_matrix.nonZeros(); }

  /// Eigen's analyzePattern() for a compressed matrix stored whole.
  void analyzePattern(const Sparse_matrix& a)
  {
    eigen_assert(a.isCompressed());
    Eigen::SparseMatrix<char, Eigen::ColMajor, int> pattern(a.rows(), a.cols());
    pattern.resizeNonZeros(a.nonZeros());
    std::copy_n(a.outerIndexPtr(), a.outerSize() + 1, pattern.outerIndexPtr());
    std::copy_n(a.innerIndexPtr(), a.nonZeros(), pattern.innerIndexPtr());
    Eigen::internal::minimum_degree_ordering(pattern, m_Pinv);
    m_P = m_Pinv.inverse();
    permute(a);
    analyzePattern_preordered(m_permuted, true);
  }

  /// Eigen's factorize() after analyzePattern().
  Sized_simplicial_ldlt& factorize(const Sparse_matrix& a)
  {
    permute(a);
    factorize_preordered<true>(m_permuted);
    return *this;
  }

  /// Writes the factor's arrays, which the analysis allocates and the first
  /// factorisation would touch first: a page of fresh memory costs a fault
  /// (doc/tuning.md, "The factor's memory touched by the analysis").
  void touch_factor()
  {
    std::fill_n(m_matrix.valuePtr(), m_matrix.nonZeros(), 0.);
    std::fill_n(m_matrix.innerIndexPtr(), m_matrix.nonZeros(), 0);
  }

private:
  /// The upper triangle of P A P^-1, in the arrays of the last one.
  void permute(const Sparse_matrix& a)
  {
    m_permuted.template selfadjointView<Eigen::Upper>() = a.template selfadjointView<Eigen::Lower>().twistedBy(m_P);
  }

  Sparse_matrix m_permuted;
};

/// Solves (L^T L + diag(d)) X = diag(d) B for several d and B with the Eigen
/// sparse solver held by `SolverTraits`, a `CGAL::Eigen_solver_traits<S>`
/// where S solves symmetric positive definite systems.
template <typename SolverTraits>
class Screened_laplacian_solver
{
  static_assert(Is_eigen_solver_traits<SolverTraits>::value,
                "sparse_linear_solver must be a CGAL::Eigen_solver_traits<S> with S an Eigen sparse "
                "solver for symmetric positive definite matrices (e.g. Eigen::SimplicialLDLT)");
  typedef typename SolverTraits::Solver Eigen_solver;
  typedef typename Eigen_solver::MatrixType Matrix;

public:
  typedef Screened_matrix<Matrix> Shared_matrix;

  /// With `in_parallel`, L^T L + I is assembled on the hardware's threads,
  /// and Eigen's ConjugateGradient solves the second column of X on another
  /// thread than the other two.
  Screened_laplacian_solver(const Sparse_matrix& laplacian, SolverTraits solver_traits, bool in_parallel = false)
    : Screened_laplacian_solver(std::make_shared<Shared_matrix>(laplacian, in_parallel), solver_traits, in_parallel)
  {}

  /// On a matrix that other solvers may share; the analysis of its pattern
  /// only reads it.
  Screened_laplacian_solver(const std::shared_ptr<Shared_matrix>& matrix, SolverTraits solver_traits,
                            bool columns_in_parallel = false)
    : m_traits(solver_traits), m_columns_in_parallel(columns_in_parallel), m_matrix(matrix)
  {
    m_traits.solver().analyzePattern(m_matrix->matrix());
  }

  /// Nothing to start: the pattern is analysed on construction (see
  /// Default_screened_laplacian_solver::start_without_contraction()).
  void start_without_contraction() {}

  /// X = (L^T L + diag(d))^-1 diag(d) B; an iterative solver starts from
  /// `start` when given, else from B. Returns false if the solver fails
  /// (the matrix is singular when a component of the graph has d = 0 on
  /// every point: callers give every component a constraint).
  bool solve(const std::vector<double>& d, const Eigen::MatrixX3d& b, Eigen::MatrixX3d& x,
             const Eigen::MatrixX3d* start = nullptr)
  {
    m_matrix->set_screening(d);
    return solve_screened(d, b, x, start);
  }

  /// solve() on the matrix as it stands, already screened by d
  /// (Screened_matrix::set_screening()): it only reads it.
  bool solve_screened(const std::vector<double>& d, const Eigen::MatrixX3d& b, Eigen::MatrixX3d& x,
                      const Eigen::MatrixX3d* start = nullptr)
  {
    Eigen::MatrixX3d rhs(b.rows(), 3);
    for (std::size_t i = 0; i < d.size(); ++i)
      rhs.row(Eigen::Index(i)) = d[i] * b.row(Eigen::Index(i));
    Eigen_solver& solver = m_traits.solver();
    solver.factorize(m_matrix->matrix());
    if (solver.info() != Eigen::Success)
      return false;
    return solve_factorized(solver, m_matrix->matrix(), rhs, start ? *start : b, x, m_columns_in_parallel,
                            Is_iterative_solver<Eigen_solver>());
  }

  /// X = B on the points where `fixed` is non-zero; elsewhere X minimises
  /// ||L X||^2. This is solve() in the limit of d infinite on the fixed
  /// points and 0 on the others (the majority step, eq. 5, whose weights are
  /// the largest vote squared or 0), and only the free points' system
  /// (L^T L)_ff X_f = -(L^T L)_fF B_F is solved, by a solver of the same
  /// kind: the free points are the few whose region lost the majority.
  /// Every connected piece of the graph needs a fixed point.
  bool solve_with_fixed(const std::vector<char>& fixed, const Eigen::MatrixX3d& b, Eigen::MatrixX3d& x)
  {
    const std::size_t n = fixed.size();
    const std::size_t none = std::size_t(-1);
    std::vector<std::size_t> free_index(n, none);
    std::vector<std::size_t> free_points;
    for (std::size_t i = 0; i < n; ++i)
      if (!fixed[i])
      {
        free_index[i] = free_points.size();
        free_points.push_back(i);
      }
    x = b;
    if (free_points.empty())
      return true;
    std::vector<Eigen::Triplet<double> > entries;
    Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(Eigen::Index(free_points.size()), 3);
    const Matrix& matrix = m_matrix->matrix();
    for (Eigen::Index column = 0; column < matrix.outerSize(); ++column)
      for (typename Matrix::InnerIterator it(matrix, column); it; ++it)
      {
        const std::size_t row = free_index[std::size_t(it.row())];
        if (row == none)
          continue;
        const double gram = it.row() == column ? m_matrix->gram_diagonal(std::size_t(column)) : it.value();
        const std::size_t free_column = free_index[std::size_t(column)];
        if (free_column == none)
          rhs.row(Eigen::Index(row)) -= gram * b.row(column);
        else
          entries.emplace_back(Eigen::Index(row), Eigen::Index(free_column), gram);
      }
    Matrix reduced(Eigen::Index(free_points.size()), Eigen::Index(free_points.size()));
    reduced.setFromTriplets(entries.begin(), entries.end());
    Eigen_solver solver;
    copy_stopping_rule(m_traits.solver(), solver, Is_iterative_solver<Eigen_solver>());
    solver.compute(reduced);
    if (solver.info() != Eigen::Success)
      return false;
    Eigen::MatrixX3d free_b(Eigen::Index(free_points.size()), 3);
    for (std::size_t t = 0; t < free_points.size(); ++t)
      free_b.row(Eigen::Index(t)) = b.row(Eigen::Index(free_points[t]));
    Eigen::MatrixX3d free_x;
    if (!solve_factorized(solver, reduced, rhs, free_b, free_x, false, Is_iterative_solver<Eigen_solver>()))
      return false;
    for (std::size_t t = 0; t < free_points.size(); ++t)
      x.row(Eigen::Index(free_points[t])) = free_x.row(Eigen::Index(t));
    return true;
  }

  /// The analysed solver (its factor's size, for a direct one).
  Eigen_solver& analysed_solver() { return m_traits.solver(); }

private:
  static void copy_stopping_rule(const Eigen_solver&, Eigen_solver&, std::false_type) {}
  static void copy_stopping_rule(const Eigen_solver& from, Eigen_solver& to, std::true_type)
  {
    to.setTolerance(from.tolerance());
    to.setMaxIterations(from.maxIterations());
  }

  static bool solve_factorized(Eigen_solver& solver, const Matrix&, const Eigen::MatrixX3d& rhs,
                               const Eigen::MatrixX3d&, Eigen::MatrixX3d& x, bool, std::false_type)
  {
    x = solver.solve(rhs);
    return solver.info() == Eigen::Success && x.allFinite();
  }
  // An iterative solver starts from S (B by default, which is close to X where
  // d is large) and solves for the correction Y = X - S: (L^T L + D) Y = D B - (L^T L + D) S.
  // The relative tolerance then applies to what is left to smooth, whatever
  // the scale of D (the majority step's weights are up to 14^4). A result
  // stopped by the iteration limit is kept as it stands: only signs are read.
  // The columns are three independent systems. Eigen's conjugate gradients
  // only read the preconditioner, so with a ConjugateGradient solver on the
  // full matrix they are iterated together (conjugate_gradient_columns.h), with
  // the iterates of its solve(), which goes column by column; in parallel, the
  // first and last together on this thread and the second on another.
  static bool solve_factorized(Eigen_solver& solver, const Matrix& matrix, const Eigen::MatrixX3d& rhs,
                               const Eigen::MatrixX3d& start, Eigen::MatrixX3d& x, bool columns_in_parallel,
                               std::true_type)
  {
    const Eigen::MatrixX3d residual = rhs - matrix * start;
    Eigen::MatrixX3d correction(residual.rows(), 3);
    if constexpr (Is_full_conjugate_gradient<Eigen_solver>::value)
    {
      const auto solve_columns = [&](const Column_list& columns) {
        conjugate_gradient_columns(matrix, residual, solver.preconditioner(), solver.maxIterations(),
                                   solver.tolerance(), columns, correction);
      };
      if (columns_in_parallel)
      {
        std::future<void> second = std::async(std::launch::async, [&] { solve_columns({1}); });
        solve_columns({0, 2});
        second.get();
      }
      else
        solve_columns({0, 1, 2});
    }
    else
    {
      correction = solver.solve(residual);
      if (solver.info() != Eigen::Success && solver.info() != Eigen::NoConvergence)
        return false;
    }
    x = start + correction;
    return x.allFinite();
  }

  SolverTraits m_traits;
  bool m_columns_in_parallel;
  std::shared_ptr<Shared_matrix> m_matrix;
};

/// The `sparse_linear_solver` named parameter left unset.
struct Default_sparse_linear_solver
{};

/// The default: Eigen's SimplicialLDLT while its factor has at most
/// `maximum_factor_fill` non-zeros per row, else conjugate gradients with a
/// zero-fill incomplete Cholesky preconditioner (incomplete_cholesky.h) to a
/// relative tolerance of `tolerance` on the correction (see
/// Screened_laplacian_solver). The preconditioner keeps the points' order, a
/// Hilbert order (spatial_order.h), instead of a minimum degree ordering: no
/// ordering to compute per system, a factor whose rows follow the points in
/// memory, and about as many iterations. A graph whose edges
/// leave the tangent planes by a mean slope above `thick_edge_slope` (see
/// mean_edge_slope()) gets conjugate gradients without the factor's analysis:
/// on the samples measured its factor had over 110 non-zeros per row.
///
/// Where the factor is analysed, the first system (the contraction) does not
/// wait for it: conjugate gradients solve it to `first_system_tolerance`, the
/// factorisation's answer to within a few 1e-6 of the normalized frame, while
/// the analysis runs on a second thread if `in_parallel`, or after it
/// otherwise, so both give the same result (doc/tuning.md, "The contraction
/// while the factor is analysed"). Every solver shares one matrix: the first
/// system screens it before the analysis starts, then both only read it.
///
/// Where the factor is kept, a strongly screened system (is_strongly_screened(),
/// the first confidence scale's) is still solved by conjugate gradients: its
/// pinned points make it well conditioned, and the iterations from the votes
/// cost less than a numeric factorisation. The factor serves the weakly
/// screened systems (the second scale's), on which conjugate gradients at
/// `tolerance` lose accuracy (doc/tuning.md, "Sparse solver").
class Default_screened_laplacian_solver
{
  typedef CGAL::Eigen_solver_traits<Sized_simplicial_ldlt> Direct;
  typedef CGAL::Eigen_solver_traits<
    Eigen::ConjugateGradient<Sparse_matrix, Eigen::Lower | Eigen::Upper, Zero_fill_incomplete_cholesky> >
    Iterative;

public:
  static constexpr double maximum_factor_fill = 80.;
  static constexpr double thick_edge_slope = 0.2;
  static constexpr double tolerance = 1e-4;
  static constexpr double first_system_tolerance = 1e-6;
  static constexpr double strongly_screened_share = 0.1;

  explicit Default_screened_laplacian_solver(const Sparse_matrix& laplacian, double edge_slope = 0.,
                                             bool in_parallel = false)
    : m_in_parallel(in_parallel), m_matrix(std::make_shared<Screened_matrix<Sparse_matrix> >(laplacian, in_parallel))
  {
    if (edge_slope > thick_edge_slope)
    {
      m_iterative = iterative_solver(tolerance, in_parallel);
      m_analysis_started = true; // nothing to analyse
    }
    else
      m_first_system = iterative_solver(first_system_tolerance, false);
  }
  // The analysis holds `this`.
  Default_screened_laplacian_solver(const Default_screened_laplacian_solver&) = delete;
  Default_screened_laplacian_solver& operator=(const Default_screened_laplacian_solver&) = delete;

  /// Without a contraction the first system is a smoothing's: the factor's
  /// analysis starts now, on a second thread if `in_parallel` (beside the
  /// views, which come first), and every system is solved as the later ones.
  void start_without_contraction()
  {
    if (!m_first_system)
      return;
    m_first_system.reset();
    start_analysis();
  }

  /// Whether every system after the first is solved by conjugate gradients (no factor is kept).
  bool is_iterative()
  {
    wait_for_analysis();
    return m_direct == nullptr;
  }

  /// Whether the screening d pins at least `strongly_screened_share` of the
  /// points as strongly as their own row of L^T L (d_i >= (L^T L)_ii). On 16
  /// of CGAL's meshes (3,000-50,000 points) the first confidence scale pins
  /// 19-100 % of them, the second none, or 98-99 % on an open mask.
  bool is_strongly_screened(const std::vector<double>& d) const
  {
    std::size_t pinned = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
      if (d[i] >= m_matrix->gram_diagonal(i))
        ++pinned;
    return double(pinned) >= strongly_screened_share * double(d.size());
  }

  bool solve(const std::vector<double>& d, const Eigen::MatrixX3d& b, Eigen::MatrixX3d& x,
             const Eigen::MatrixX3d* start = nullptr)
  {
    if (m_first_system)
    {
      if (m_analysis_started)
        wait_for_analysis(); // is_iterative() asked first
      m_matrix->set_screening(d);
      if (!m_analysis_started)
        start_analysis();
      const bool solved = m_first_system->solve_screened(d, b, x, start);
      m_first_system.reset();
      return solved;
    }
    wait_for_analysis();
    if (m_direct && !is_strongly_screened(d))
      return m_direct->solve(d, b, x, start);
    if (!m_iterative)
      m_iterative = iterative_solver(tolerance, m_in_parallel);
    return m_iterative->solve(d, b, x, start);
  }

  bool solve_with_fixed(const std::vector<char>& fixed, const Eigen::MatrixX3d& b, Eigen::MatrixX3d& x)
  {
    wait_for_analysis();
    return m_direct ? m_direct->solve_with_fixed(fixed, b, x) : m_iterative->solve_with_fixed(fixed, b, x);
  }

private:
  std::unique_ptr<Screened_laplacian_solver<Iterative> > iterative_solver(double stop_at, bool in_parallel) const
  {
    Iterative traits;
    traits.solver().setTolerance(stop_at);
    return std::make_unique<Screened_laplacian_solver<Iterative> >(m_matrix, traits, in_parallel);
  }

  void analyse()
  {
    m_direct.reset(new Screened_laplacian_solver<Direct>(m_matrix, Direct()));
    const double fill = double(m_direct->analysed_solver().factor_nonzeros()) /
                        double((std::max)(Eigen::Index(1), m_matrix->matrix().rows()));
    if (fill > maximum_factor_fill)
    {
      m_direct.reset();
      m_iterative = iterative_solver(tolerance, m_in_parallel);
    }
    else
      m_direct->analysed_solver().touch_factor(); // here, beside the contraction, not in the first smoothing
  }

  /// Starts the analysis, on a second thread if `in_parallel`.
  void start_analysis()
  {
    m_analysis_started = true;
    m_analysis = std::async(m_in_parallel ? std::launch::async : std::launch::deferred, [this] { analyse(); });
  }

  /// Runs the analysis here if the first system has not started it.
  void wait_for_analysis()
  {
    if (!m_analysis_started)
    {
      m_analysis_started = true;
      analyse();
    }
    else if (m_analysis.valid())
      m_analysis.get();
  }

  bool m_in_parallel;
  std::shared_ptr<Screened_matrix<Sparse_matrix> > m_matrix;
  std::unique_ptr<Screened_laplacian_solver<Direct> > m_direct;
  std::unique_ptr<Screened_laplacian_solver<Iterative> > m_iterative;
  std::unique_ptr<Screened_laplacian_solver<Iterative> > m_first_system;
  bool m_analysis_started = false;
  std::future<void> m_analysis; // last: destroyed first, it waits for the analysis
};

/// The solver of the screened systems for a `sparse_linear_solver` value;
/// the default one also reads the graph's mean edge slope.
template <typename SolverTraits>
Screened_laplacian_solver<SolverTraits>
screened_laplacian_solver(const Sparse_matrix& laplacian, const SolverTraits& traits, double, bool in_parallel)
{
  return Screened_laplacian_solver<SolverTraits>(laplacian, traits, in_parallel);
}
inline Default_screened_laplacian_solver screened_laplacian_solver(const Sparse_matrix& laplacian,
                                                                   Default_sparse_linear_solver, double edge_slope,
                                                                   bool in_parallel)
{
  return Default_screened_laplacian_solver(laplacian, edge_slope, in_parallel);
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
