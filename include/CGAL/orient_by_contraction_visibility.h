// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Orienting raw point sets by global contraction and visibility voting.
//
// A drop-in alternative to CGAL::mst_orient_normals(): the same range, the
// same property maps, the normal map written in place, the same return
// contract. The method is the paper's (Section 3), step by step; each step
// lives in its own header under Orient_by_contraction_visibility/internal/,
// composed in internal/method.h.

#ifndef CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_H
#define CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_H

#include <CGAL/Orient_by_contraction_visibility/named_parameters.h>
#include <CGAL/Orient_by_contraction_visibility/internal/settings.h>
#include <CGAL/Orient_by_contraction_visibility/internal/orientable_input.h>
#include <CGAL/Orient_by_contraction_visibility/internal/method.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <type_traits>
#include <vector>

namespace CGAL {

/**
   \ingroup PkgOrientByContractionVisibility

   Orients the normals of the range `points` by global Laplacian contraction
   and visibility voting (Wu et al., "Orienting Raw Point Sets by Global
   Contraction and Visibility Voting"). Only the signs of the normals change;
   the normals written are of unit length.

   The points are normalized (bounding box centred at the origin, diagonal
   1.6); the k nearest neighbours of each point are filtered to the k/2 with
   the smallest tangential-favoured distance; the points are contracted once
   by a constrained Laplacian smoothing (or, with a positive `normal_offset`,
   each point gets the two ends x_i +- delta n_i of its normal instead); the
   input and contracted points (or the ends) are seen together from each
   viewpoint by the hidden point removal operator,
   which votes a confidence c_i per point; the normals are flipped by the
   votes and the contraction vectors (or the votes alone), then smoothed
   twice with the Laplacian,
   weighted by c_i^2 and by the majority orientation of each connected piece
   (where no orientation holds most of a piece, as on a thin part whose two
   sheets the neighbour graph links, the first smoothing's result may stay).
   Given `viewpoints` (scanner positions) or a `viewpoint_map`, the points also
   vote for the side of their normal that faces their scanners. Without them,
   a piece that the viewcube sees from both sides (an open sheet: a one-sided
   scan) or that is flat and in a single layer over its mean plane (a terrain)
   is voted by the viewpoints on the upper side of its mean plane only, then
   turned to its convex side if it has one; a piece that may be either (seen
   from behind less often) is smoothed both ways and keeps the reading on
   which fewer neighbours that must agree disagree.
   A set of more than `maximum_number_of_solved_points` distinct points is
   solved on a subset of that size, chosen by the points' coordinates (not
   their order), and every other point takes the sign its nearest solved
   points agree on.

   Points with non-finite coordinates, or a zero or non-finite normal, cannot
   be oriented: they are moved to the end of the range, keeping their order
   and their normal untouched, as `mst_orient_normals()` does with the points
   it cannot orient. Every other point is oriented; when all are, the range
   keeps its order. Each connected piece of the neighbour graph gets its own
   majority, so disconnected pieces are oriented independently.

   \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`
   (neighbour search and viewpoints run in parallel); both give identical results.
   \tparam PointRange a model of `Range` with bidirectional iterators whose value
   type is the key type of the point and normal maps.
   \tparam NamedParameters a sequence of named parameters.

   \param points the input points, reordered as described above.
   \param np an optional sequence of named parameters among the ones listed below.
   A chain that uses this package's own parameters begins with one of them or
   with `CGAL::parameters::orientation_parameters()`, which also continues a
   chain of CGAL's: `orientation_parameters(point_set.parameters())`.

   \cgalNamedParamsBegin
     \cgalParamNBegin{point_map}
       \cgalParamDescription{a property map associating points to the elements of `points`}
       \cgalParamType{a model of `ReadablePropertyMap` with value type `geom_traits::Point_3`}
       \cgalParamDefault{`CGAL::Identity_property_map<geom_traits::Point_3>`}
     \cgalParamNEnd
     \cgalParamNBegin{normal_map}
       \cgalParamDescription{a property map associating normals to the elements of `points`;
                             read as the unoriented normals, written with the oriented ones}
       \cgalParamType{a model of `ReadWritePropertyMap` with value type `geom_traits::Vector_3`}
       \cgalParamDefault{none: this parameter is required}
     \cgalParamNEnd
     \cgalParamNBegin{number_of_neighbors}
       \cgalParamDescription{k, the number of nearest neighbours searched; the k/2 with the
                             smallest tangential-favoured distance (paper, eq. 3) are kept}
       \cgalParamType{`std::size_t`, at least 1; larger than the number of points, it is clamped}
       \cgalParamDefault{10}
     \cgalParamNEnd
     \cgalParamNBegin{normal_offset}
       \cgalParamDescription{0: the views compare each input point with its contracted point, as in
                             the paper. Positive: delta / E, E the mean distance of a point to its k
                             nearest neighbours; no contraction is solved, the views compare the two
                             ends x_i + delta n_i and x_i - delta n_i of each point's normal, and a
                             point votes for the side whose end they see. With 0.25, on 84 closed
                             meshes of CGAL's data the outward share is 0.1-0.3 points higher on
                             average (clean to 3 % noise) and a call of 30K points 8-16 % less time; on 49
                             meshes with a border (open sheets) the consistency is 0.5-0.9 points
                             lower (doc/tuning.md, "The two ends of each point's normal")}
       \cgalParamType{`double`, zero or positive, at most 10^50}
       \cgalParamDefault{0}
     \cgalParamNEnd
     \cgalParamNBegin{attraction_weight}
       \cgalParamDescription{W_H, the weight keeping contracted points near the input ones
                             (with `normal_offset` 0 only, the default)}
       \cgalParamType{`double`, positive}
       \cgalParamDefault{2}
     \cgalParamNEnd
     \cgalParamNBegin{contraction_weight}
       \cgalParamDescription{W_L, the weight of the Laplacian in the contraction, in the
                             normalized frame (inverse length; with `normal_offset` 0 only, the default)}
       \cgalParamType{`double`, positive}
       \cgalParamDefault{1/(5E), E the mean distance of a point to its k nearest neighbours}
     \cgalParamNEnd
     \cgalParamNBegin{viewpoints}
       \cgalParamDescription{the scanner positions, in the points' own coordinates (the frame of
                             `point_map`): they replace the viewcube in the visibility voting, and
                             each point that one of them sees (hidden point removal of the points
                             alone) also votes for the side of its normal that faces it, as much
                             as all the viewpoints agreeing. The facing votes decide open sheets,
                             which have no inside (doc/tuning.md, "Scanner positions"). Give only
                             positions the points were seen from: a viewpoint behind a one-sided
                             scan votes for its back}
       \cgalParamType{a range of points with `x()`, `y()`, `z()`, not empty, finite}
       \cgalParamDefault{the viewcube of `number_of_viewcube_viewpoints`, which does not vote by facing}
     \cgalParamNEnd
     \cgalParamNBegin{number_of_viewcube_viewpoints}
       \cgalParamDescription{when no `viewpoints` are given, the viewpoints on the cube [-1,1]^3 around
                             the bounding box centred at the origin with a diagonal of 1.6: 6 (the
                             face centres), 14 (and the corners, the paper's) or 26 (and the edge
                             midpoints)}
       \cgalParamType{`std::size_t`: 6, 14 or 26}
       \cgalParamDefault{14}
     \cgalParamNEnd
     \cgalParamNBegin{assume_closed_surfaces}
       \cgalParamDescription{with the viewcube (no `viewpoints`, no `viewpoint_map`), whether every
                             connected piece samples a closed surface, as the paper assumes. By default
                             a piece that the viewcube sees from both sides, or that lies flat in one
                             layer, is taken for an open sheet and comes out on one side. A closed shape
                             thinner than its noise looks the same, so it loses its bottom face: the
                             closed 1 x 1 x 0.02 plate at 1 % noise (50K points) comes out 52.65 %
                             outward by default and 78.06 % with `true`. Give `true` for closed objects
                             (before a Poisson reconstruction, for instance), never for terrains, facades
                             or one-sided scans (doc/tuning.md, "What a cell's heights can tell")}
       \cgalParamType{`bool`}
       \cgalParamDefault{`false`}
     \cgalParamNEnd
     \cgalParamNBegin{viewpoint_map}
       \cgalParamDescription{a property map associating with each point the position of the sensor
                             that acquired it, in the points' own coordinates (E57 and many PLY
                             exports carry it): the point votes for the side of its normal facing
                             its sensor, as much as all the viewpoints agreeing, instead of the
                             facing votes of the given `viewpoints` (another scanner may see a thin
                             sheet from behind). A non-finite position gives no vote of its own}
       \cgalParamType{a model of `ReadablePropertyMap` with a value type with `x()`, `y()`, `z()`}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{hpr_radius_exponent}
       \cgalParamDescription{gamma of the hidden point removal of the paper's votes: the
                             flipping sphere's radius is the largest distance to the viewpoint
                             times 10^gamma; larger values see more points, including some that
                             are hidden. The facing votes of given `viewpoints` use gamma = 2}
       \cgalParamType{`double`, positive (the sphere must enclose the points), at most 100 (beyond, the
                      views' squared distances could overflow)}
       \cgalParamDefault{1}
     \cgalParamNEnd
     \cgalParamNBegin{view_sample_share}
       \cgalParamDescription{the share of the points (but at least 10,000) that the hidden point
                             removal of each viewpoint sees: each view takes its own sample, drawn
                             by a hash of the coordinates (so independent of the range's order),
                             and the votes are scaled by the inverse share in the smoothing
                             weights. The convex hulls shrink in proportion, but the whole call
                             gains little and noisy input loses accuracy (doc/tuning.md, "Samples
                             of the views"): keep 1 unless the input is clean and time matters. Above 10,000
                             points the result then depends on the exact coordinates (a
                             translation may change a few signs)}
       \cgalParamType{`double` in (0, 1]}
       \cgalParamDefault{1: every view sees every point, as in the paper}
     \cgalParamNEnd
     \cgalParamNBegin{confidence_weight_scales}
       \cgalParamDescription{the scales alpha of the weights W(c) = alpha c^2 of the first smoothing
                             (paper, eq. 4) to try; each connected piece keeps the result with the
                             fewest disagreements between neighbours whose normals must agree.
                             A piece left with at most one such pair in a thousand disagreeing
                             keeps its result without trying the later scales.
                             `{1.}` is the paper's formulation}
       \cgalParamType{a range of positive `double`, not empty}
       \cgalParamDefault{`{1., 0.01}`}
     \cgalParamNEnd
     \cgalParamNBegin{maximum_number_of_solved_points}
       \cgalParamDescription{the method is solved on at most this many points; the signs of the
                             others are carried from their nearest solved points (those kept by the
                             tangential-favoured distance), which costs one neighbour query per point.
                             `std::numeric_limits<std::size_t>::max()` solves every point (the
                             paper's formulation); small values lose accuracy on thin parts}
       \cgalParamType{`std::size_t`, at least 1}
       \cgalParamDefault{100000}
     \cgalParamNEnd
     \cgalParamNBegin{viewpoint_agreement_threshold}
       \cgalParamDescription{the viewpoints are split in two groups (for the default ones, the 6
                             face centres and the 8 corners; for a given range, its even and odd
                             positions) whose votes are smoothed separately; a connected piece on
                             which the two results agree on less than this share of its points is
                             oriented by the spanning tree of `mst_orient_normals()` over 18
                             neighbours instead, keeping that function's sign unless the visibility
                             result disagrees with it on more than two thirds of the points the tree
                             reaches (points it does not reach keep the visibility result). Meant for
                             open sheets, which have no inside (doc/tuning.md, "Pieces the viewpoints
                             do not decide"). Each group goes through both
                             smoothings for every confidence weight scale (four more sparse solves
                             per scale): up to twice the time on noisy input. Order a given range so
                             that its even and its odd positions each surround the shape (the
                             default viewcube written out in its usual order splits into a lower and
                             an upper half instead); with a single viewpoint there is no second group
                             and the parameter has no effect}
       \cgalParamType{`double` in [0, 1]}
       \cgalParamDefault{0: every piece keeps its visibility orientation}
     \cgalParamNEnd
     \cgalParamNBegin{confidence_map}
       \cgalParamDescription{receives the visibility vote c_i of each point (0 for points that
                             cannot be oriented)}
       \cgalParamType{a model of `WritablePropertyMap` with value type `int`}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{sparse_linear_solver}
       \cgalParamDescription{the solver of the symmetric positive definite systems of the
                             contraction and the smoothings. An iterative solver (`S` derived
                             from `Eigen::IterativeSolverBase`) starts from the target of each
                             system and stops on its own tolerance and iteration limit, relative
                             to the correction of the target; a result stopped by the limit is
                             used as it stands. The majority step's smaller system (the points
                             outside the majority) gets a solver of the same type. Under
                             `Parallel_tag`, `Eigen::ConjugateGradient` on `Eigen::Lower |
                             Eigen::Upper` solves the three coordinates on two threads}
       \cgalParamType{`CGAL::Eigen_solver_traits<S>` with `S` an Eigen sparse solver for
                      symmetric positive definite matrices}
       \cgalParamDefault{`Eigen::SimplicialLDLT` while its factor keeps at most 80 non-zeros per
                         row (clean, surface-like neighbourhoods), else
                         `Eigen::ConjugateGradient` with a zero-fill incomplete Cholesky
                         preconditioner on the points' Hilbert order, tolerance
                         10^-4: with noise the factor fills in; a neighbourhood graph whose
                         edges leave the tangent planes by a mean slope above 0.2 goes to
                         conjugate gradients at once (doc/tuning.md, "Sparse solver"); where the
                         factor is analysed, the contraction is solved by conjugate gradients to
                         10^-6 meanwhile (with a positive `normal_offset`, the views run
                         meanwhile) (doc/tuning.md, "The contraction while the factor is
                         analysed"); where it is kept, a system that pins a tenth of the points or
                         more beyond the diagonal of L^T L (the first confidence scale's) is
                         solved by conjugate gradients too (doc/tuning.md, "The first confidence
                         scale by conjugate gradients where the factor is kept")}
     \cgalParamNEnd
     \cgalParamNBegin{callback}
       \cgalParamDescription{called with the progress in [0,1] on the calling thread; when it
                             returns `false` the algorithm stops, every normal is left as it was,
                             and `points.begin()` is returned}
       \cgalParamType{`std::function<bool(double)>`}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{stage_observer}
       \cgalParamDescription{called with each stage's intermediate result, for figures and
                             debugging: the stage name ("input", "contracted", "voted",
                             "first smoothing", "solved", "output"), the points in the normalized
                             frame (the contracted points for "contracted", or the inner ends
                             x_i - delta n_i with a positive `normal_offset`) and the normals then.
                             The stages up to "solved" see the solved points; "output" sees every
                             distinct point}
       \cgalParamType{`std::function<void(const char*, const std::vector<Epick::Point_3>&,
                      const std::vector<Epick::Vector_3>&)>`}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{geom_traits}
       \cgalParamDescription{an instance of a geometric traits class}
       \cgalParamType{a model of `Kernel`}
       \cgalParamDefault{the kernel deduced from the point type of `point_map`}
     \cgalParamNEnd
   \cgalNamedParamsEnd

   \return an iterator to the first point whose normal could not be oriented
   (`points.end()` when all were), or `points.begin()` when the callback stopped
   the algorithm. `points.erase(result, points.end())` removes what is left unoriented.

   \throws std::invalid_argument, before anything is read or written, when a
   parameter has an impossible value (k = 0, a negative or non-finite normal
   offset, a non-positive or non-finite weight, a non-positive or non-finite gamma, an empty or non-finite viewpoint range, a
   viewpoint too far from the points to be mapped to the normalized frame
   (only then after reading the points, still before writing), a viewcube
   size other than 6, 14 or 26, no
   point to solve, an agreement threshold outside [0, 1], a view sample share
   outside (0, 1]).
   Bad data (empty range, non-finite coordinates, zero normals, duplicates,
   degenerate configurations) never throws.
*/
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
typename PointRange::iterator
orient_by_contraction_visibility(PointRange& points, const NamedParameters& np = parameters::default_values())
{
  namespace oriented = CGAL::Orient_by_contraction_visibility::internal;
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef oriented::Default_sparse_linear_solver Default_solver;
  typedef typename internal_np::Lookup_named_param_def<internal_np::sparse_linear_solver_t, NamedParameters,
                                                       Default_solver>::reference Solver_traits;
  static_assert(NP_helper::has_normal_map(),
                "orient_by_contraction_visibility needs a normal_map named parameter: the normals to orient");

  // Parameters, read and checked before anything is touched (settings.h).
  const oriented::Settings settings = oriented::read_settings(np);
  const typename NP_helper::Point_map point_map = NP_helper::get_point_map(points, np);
  const typename NP_helper::Normal_map normal_map = NP_helper::get_normal_map(points, np);
  const Default_solver default_solver;
  const typename std::decay<Solver_traits>::type solver_traits = parameters::choose_parameter(
    parameters::get_parameter_reference(np, internal_np::sparse_linear_solver), default_solver);

  // The points that can be oriented (finite coordinates, a finite non-zero normal), in range order.
  const oriented::Orientable_input input = oriented::read_orientable_input(
    points, point_map, normal_map, parameters::get_parameter(np, internal_np::viewpoint_map));

  // Steps 1-7 of the paper on them (method.h).
  std::vector<oriented::Vector> oriented_normals;
  std::vector<int> votes;
  if (!oriented::orient_orientable_points<ConcurrencyTag>(input, settings, solver_traits, oriented_normals, votes))
    return points.begin();

  // N_out written in place, the points that could not be oriented moved to the end.
  const auto first_unoriented = oriented::write_oriented<typename NP_helper::Geom_traits>(
    points, point_map, normal_map, parameters::get_parameter(np, internal_np::confidence_map), input,
    oriented_normals, votes);
  settings.progress.report(1.);
  return first_unoriented;
}

/**
   \ingroup PkgOrientByContractionVisibility

   Same as `orient_by_contraction_visibility(points, np)` with the point and
   normal maps given as arguments, as in CGAL's older interfaces:
   `np.point_map(point_map).normal_map(normal_map)`.

   \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`.
   \tparam PointRange a model of `Range` with bidirectional iterators.
   \tparam PointMap a model of `ReadablePropertyMap` with value type `geom_traits::Point_3`.
   \tparam NormalMap a model of `ReadWritePropertyMap` with value type `geom_traits::Vector_3`.
   \tparam NamedParameters a sequence of named parameters.

   \param points the input points, reordered as by the overload above.
   \param point_map the positions of the points.
   \param normal_map the unoriented normals, written with the oriented ones.
   \param np the other named parameters of the overload above.

   \return as the overload above.
*/
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename PointRange, typename PointMap,
          typename NormalMap, typename NamedParameters = parameters::Default_named_parameters>
typename PointRange::iterator
orient_by_contraction_visibility(PointRange& points, PointMap point_map, NormalMap normal_map,
                                 const NamedParameters& np = parameters::default_values())
{
  return orient_by_contraction_visibility<ConcurrencyTag>(points, np.point_map(point_map).normal_map(normal_map));
}

} // namespace CGAL

#endif // CGAL_ORIENT_BY_CONTRACTION_VISIBILITY_H
