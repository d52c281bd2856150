// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Steps 6 and 7 (solve): confidence-weighted Laplacian smoothing of normals
// (paper, eq. 4 and 5) and the Flip operator.
//     [L; W] N = [0; W N_target]   <=>   (L^T L + W^2) N = W^2 N_target.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_CONFIDENCE_SMOOTHING_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_INTERNAL_CONFIDENCE_SMOOTHING_H

#include <CGAL/Orient_by_contraction_visibility/internal/screened_laplacian_solver.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace CGAL {
namespace Orient_by_contraction_visibility {
namespace internal {

/// Flip(A, B) = { sign(a_i . b_i) a_i }, with sign(0) = +1 so that a zero dot
/// product keeps a_i rather than producing a zero normal.
inline std::vector<Vector> flip(const std::vector<Vector>& a, const std::vector<Vector>& b)
{
  std::vector<Vector> flipped(a);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] * b[i] < 0.)
      flipped[i] = -a[i];
  return flipped;
}

/// Weights W(c_i) = c_i^2 of eq. 4, c_i a side vote (visibility_voting.h).
/// Every point of a component of the neighbour graph whose votes are all zero
/// gets weight 1 instead, which pins that component to its input orientation
/// (N_vv = N_in there) and keeps the system non-singular; the majority step
/// then makes it consistent.
inline std::vector<double> visibility_weights(const std::vector<double>& votes,
                                              const std::vector<std::size_t>& component,
                                              std::size_t number_of_components)
{
  std::vector<char> has_vote(number_of_components, 0);
  for (std::size_t i = 0; i < votes.size(); ++i)
    if (votes[i] != 0.)
      has_vote[component[i]] = 1;
  std::vector<double> weights(votes.size());
  for (std::size_t i = 0; i < votes.size(); ++i)
    weights[i] = has_vote[component[i]] ? votes[i] * votes[i] : 1.;
  return weights;
}

/// N solving (L^T L + W^2) N = W^2 N_target; false if the solve failed. An
/// iterative solver starts from `start` when given (a nearby solution), else
/// from N_target.
template <typename Solver>
bool smooth_normals(Solver& solver, const std::vector<Vector>& target, const std::vector<double>& weights,
                    std::vector<Vector>& smoothed, const std::vector<Vector>* start = nullptr)
{
  std::vector<double> squared(weights.size());
  std::transform(weights.begin(), weights.end(), squared.begin(), [](double w) { return w * w; });
  Eigen::MatrixX3d x;
  const Eigen::MatrixX3d start_rows = start ? to_rows(*start) : Eigen::MatrixX3d();
  if (!solver.solve(squared, to_rows(target), x, start ? &start_rows : nullptr))
    return false;
  smoothed = from_rows<Vector>(x);
  return true;
}

/// Eq. 5 with the majority's confidence taken as infinite: the `majority`
/// points keep `normals`, the others take the smoothest continuation of them
/// (minimising ||L N||^2). The paper's confidence, the largest vote, squared
/// is 10^2 times the diagonal of L^T L or more on sampled meshes (14 views
/// agreeing: 14^4 against 30-110), so the signs are those of eq. 5, and only
/// the few other points are solved.
template <typename Solver>
bool smooth_from_majority(Solver& solver, const std::vector<Vector>& normals, const std::vector<char>& majority,
                          std::vector<Vector>& smoothed)
{
  Eigen::MatrixX3d x;
  if (!solver.solve_with_fixed(majority, to_rows(normals), x))
    return false;
  smoothed = from_rows<Vector>(x);
  return true;
}

} // namespace internal
} // namespace Orient_by_contraction_visibility
} // namespace CGAL

#endif
