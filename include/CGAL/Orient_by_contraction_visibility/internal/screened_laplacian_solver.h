// The one linear system behind the contraction (eq. 1-2) and both smoothings
// (eq. 4 and 5). Each is a least-squares problem [a L; W] X = [0; W B] whose
// normal equations are
//     (L^T L + diag(d)) X = diag(d) B,   d = W^2 / a^2,
// so the three matrices share the pattern of L^T L + I: it is analysed once
// and only the numeric factorisation is redone per diagonal.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SCREENED_LAPLACIAN_SOLVER_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_SCREENED_LAPLACIAN_SOLVER_H

#include <CGAL/Orient_by_contraction_visibility/internal/laplacian.h>

#include <CGAL/Eigen_solver_traits.h>

#include <Eigen/Dense>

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
struct Is_eigen_solver_traits : std::false_type {};
template <typename EigenSolver>
struct Is_eigen_solver_traits<CGAL::Eigen_solver_traits<EigenSolver> > : std::true_type {};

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
  Screened_laplacian_solver(const Sparse_matrix& laplacian, SolverTraits solver_traits)
    : m_traits(solver_traits)
  {
    const Eigen::Index n = laplacian.rows();
    Sparse_matrix identity(n, n);
    identity.setIdentity();
    m_normal_matrix = Matrix(laplacian.transpose() * laplacian + identity);
    m_normal_matrix.makeCompressed();
    // L^T L alone, on the pattern of L^T L + I, and where each diagonal entry is stored.
    m_gram_values.resize(m_normal_matrix.nonZeros());
    m_diagonal_position.resize(std::size_t(n));
    for (Eigen::Index column = 0; column < n; ++column)
      for (typename Matrix::InnerIterator it(m_normal_matrix, column); it; ++it)
      {
        const Eigen::Index position = &it.valueRef() - m_normal_matrix.valuePtr();
        m_gram_values[std::size_t(position)] = it.value() - (it.row() == column ? 1. : 0.);
        if (it.row() == column)
          m_diagonal_position[std::size_t(column)] = std::size_t(position);
      }
    m_traits.solver().analyzePattern(m_normal_matrix);
  }

  /// X = (L^T L + diag(d))^-1 diag(d) B. Returns false if the solver fails
  /// (the matrix is singular when a component of the graph has d = 0 on
  /// every point: callers give every component a constraint).
  bool solve(const std::vector<double>& d, const Eigen::MatrixX3d& b, Eigen::MatrixX3d& x)
  {
    std::copy(m_gram_values.begin(), m_gram_values.end(), m_normal_matrix.valuePtr());
    Eigen::MatrixX3d rhs(b.rows(), 3);
    for (std::size_t i = 0; i < d.size(); ++i)
    {
      m_normal_matrix.valuePtr()[m_diagonal_position[i]] += d[i];
      rhs.row(Eigen::Index(i)) = d[i] * b.row(Eigen::Index(i));
    }
    Eigen_solver& solver = m_traits.solver();
    solver.factorize(m_normal_matrix);
    if (solver.info() != Eigen::Success)
      return false;
    x = solver.solve(rhs);
    return solver.info() == Eigen::Success && x.allFinite();
  }

private:
  SolverTraits m_traits;
  Matrix m_normal_matrix;
  std::vector<double> m_gram_values;
  std::vector<std::size_t> m_diagonal_position;
};

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
