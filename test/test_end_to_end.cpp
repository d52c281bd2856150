// SPDX-License-Identifier: GPL-3.0-or-later
// The whole method with PCA normals: analytic shapes, CGAL's meshes sampled
// with their face normals as truth beside mst_orient_normals, determinism,
// Sequential and Parallel agreement, and cancellation.

#include "orienters.h"
#include "shapes.h"

#include <gtest/gtest.h>

#include <iostream>
#include <utility>

#ifndef CGAL_DATA_DIR
#error "CGAL_DATA_DIR must name the unpacked data of libcgal-demo"
#endif

using ground_truth::Point_3;
using ground_truth::Vector_3;

namespace {

double outward_after_orientation(const shapes::Sample& s, unsigned int pca_neighbors = 18)
{
  std::size_t unoriented = 1;
  const std::vector<Vector_3> oriented =
    orienters::contraction_visibility(s.points, ground_truth::pca_normals(s.points, pca_neighbors), &unoriented);
  EXPECT_EQ(unoriented, 0u);
  return ground_truth::outward_share(oriented, s.true_normals);
}

} // namespace

TEST(EndToEnd, Sphere)
{
  EXPECT_GE(outward_after_orientation(shapes::sphere(20000, Point_3(1, 2, 3), 2., 1)), 0.999);
}

TEST(EndToEnd, Torus)
{
  EXPECT_GE(outward_after_orientation(shapes::torus(20000, Point_3(0, 0, 0), 1., 0.3, 2)), 0.995);
}

TEST(EndToEnd, TwoDisjointSpheresAreEachOrientedOutward)
{
  const shapes::Sample two =
    shapes::join(shapes::sphere(8000, Point_3(0, 0, 0), 1., 3), shapes::sphere(3000, Point_3(4, 0, 0), 0.5, 4));
  EXPECT_GE(outward_after_orientation(two), 0.999);
}

TEST(EndToEnd, OpenHemisphereIsConsistent)
{
  const shapes::Sample half = shapes::sphere(10000, Point_3(0, 0, 0), 1., 5, true);
  const std::vector<Vector_3> oriented =
    orienters::contraction_visibility(half.points, ground_truth::pca_normals(half.points, 18));
  EXPECT_GE(ground_truth::consistent_share(oriented, half.true_normals), 0.995);
}

TEST(EndToEnd, TheEndsOfTheNormalsOrientTheSameShapes)
{
  // A positive normal_offset: no contraction, the views compare the two ends of each normal.
  const auto ends = CGAL::parameters::normal_offset(0.25);
  const struct
  {
    shapes::Sample sample;
    unsigned int pca_neighbors;
    double at_least;
  } cases[] = {{shapes::sphere(20000, Point_3(1, 2, 3), 2., 1), 18, 0.999},
               {shapes::torus(20000, Point_3(0, 0, 0), 1., 0.3, 2), 18, 0.995},
               {shapes::plate(30000, 0.04, 6), 10, 0.97}};
  for (const auto& c : cases)
  {
    std::size_t unoriented = 1;
    const std::vector<Vector_3> oriented = orienters::contraction_visibility(
      c.sample.points, ground_truth::pca_normals(c.sample.points, c.pca_neighbors), &unoriented, ends);
    EXPECT_EQ(unoriented, 0u);
    EXPECT_GE(ground_truth::outward_share(oriented, c.sample.true_normals), c.at_least);
  }
}

TEST(EndToEnd, ThinPlateKeepsItsTwoSheetsApart)
{
  // Two sheets 2 % of the size apart, about four sampling steps.
  const shapes::Sample plate = shapes::plate(30000, 0.04, 6);
  EXPECT_GE(outward_after_orientation(plate, 10), 0.97);
}

TEST(EndToEnd, ASparseThinPlateKeepsItsTwoSheetsApart)
{
  // Two sheets 1 % of the size apart, closer than the sampling step (about
  // 0.05): the graph links them and neither sheet is a decisive majority
  // (test_smoothing_stages.cpp). It came out 52 % outward, one sheet turned.
  const shapes::Sample plate = shapes::plate(3000, 0.02, 9);
  EXPECT_GE(outward_after_orientation(plate), 0.97);
}

TEST(EndToEnd, ANoisyThinPlateSaidClosedKeepsItsTwoSheetsApart)
{
  // Noise of 0.5 % of the diagonal moves each point 0.014, the sheets are 0.04 apart: their two layers
  // nearly touch, a single layer over the plate as far as anything in the points can tell, and by default
  // the plate comes out on one side as an open sheet would (50 % outward). Said closed, the views tell its
  // top from its bottom.
  shapes::Sample plate = shapes::plate(10000, 0.04, 91);
  ground_truth::add_fixed_distance_noise(plate, 0.005, 91);
  const std::vector<Vector_3> closed =
    orienters::contraction_visibility(plate.points, ground_truth::pca_normals(plate.points, 18), nullptr,
                                      CGAL::parameters::orientation_parameters().assume_closed_surfaces(true));
  EXPECT_GE(ground_truth::outward_share(closed, plate.true_normals), 0.85);
}

TEST(EndToEnd, ANoisyOpenSheetThatTheViewpointsDoNotDecideIsPropagated)
{
  // Noise larger than the sampling step: each point's votes follow the noise
  // layer it lies in, and the two viewpoint groups disagree.
  const shapes::Sample sheet = shapes::wavy_sheet(5000, 0.15, 0.05, 1);
  const std::vector<Vector_3> normals = ground_truth::pca_normals(sheet.points, 18);
  std::size_t unoriented = 1;
  const std::vector<Vector_3> checked = orienters::contraction_visibility(
    sheet.points, normals, &unoriented, CGAL::parameters::viewpoint_agreement_threshold(0.8));
  EXPECT_EQ(unoriented, 0u);
  const double mst = ground_truth::outward_share(orienters::mst(sheet.points, normals, 18), sheet.true_normals);
  EXPECT_GE(mst, 0.95);
  EXPECT_GE(ground_truth::outward_share(checked, sheet.true_normals), mst - 0.005);
  // Without the check the sheet is found open and voted from above (open_pieces.h; it came out
  // split, under 90 %, before the views of each point's neighbourhood were counted).
  const double unchecked = ground_truth::outward_share(
    orienters::contraction_visibility(sheet.points, normals, nullptr,
                                      CGAL::parameters::viewpoint_agreement_threshold(0.)),
    sheet.true_normals);
  EXPECT_GE(unchecked, mst - 0.005);
  const std::vector<Vector_3> sequential = orienters::contraction_visibility<CGAL::Sequential_tag>(
    sheet.points, normals, nullptr, CGAL::parameters::viewpoint_agreement_threshold(0.8));
  EXPECT_EQ(sequential, orienters::contraction_visibility<CGAL::Sequential_tag>(
                          sheet.points, normals, nullptr, CGAL::parameters::viewpoint_agreement_threshold(0.8)));
#ifdef CGAL_LINKED_WITH_TBB
  EXPECT_EQ(sequential, orienters::contraction_visibility<CGAL::Parallel_tag>(
                          sheet.points, normals, nullptr, CGAL::parameters::viewpoint_agreement_threshold(0.8)));
#endif
}

TEST(EndToEnd, TheAgreementCheckKeepsAThinPlateAndASphere)
{
  const shapes::Sample plate = shapes::plate(30000, 0.04, 6);
  const std::vector<Vector_3> plate_oriented =
    orienters::contraction_visibility(plate.points, ground_truth::pca_normals(plate.points, 10), nullptr,
                                      CGAL::parameters::viewpoint_agreement_threshold(0.8));
  EXPECT_GE(ground_truth::outward_share(plate_oriented, plate.true_normals), 0.97);
  const shapes::Sample sphere = shapes::sphere(20000, Point_3(1, 2, 3), 2., 1);
  const std::vector<Vector_3> sphere_oriented =
    orienters::contraction_visibility(sphere.points, ground_truth::pca_normals(sphere.points, 18), nullptr,
                                      CGAL::parameters::viewpoint_agreement_threshold(0.8));
  EXPECT_GE(ground_truth::outward_share(sphere_oriented, sphere.true_normals), 0.999);
}

TEST(EndToEnd, SolvingASubsetOrientsTheRestLikeTheWhole)
{
  const shapes::Sample torus = shapes::torus(20000, Point_3(0, 0, 0), 1., 0.3, 2);
  const std::vector<Vector_3> normals = ground_truth::pca_normals(torus.points, 18);
  const std::vector<Vector_3> whole = orienters::contraction_visibility(torus.points, normals);
  std::size_t unoriented = 1;
  const std::vector<Vector_3> from_subset = orienters::contraction_visibility(
    torus.points, normals, &unoriented, CGAL::parameters::maximum_number_of_solved_points(3000));
  EXPECT_EQ(unoriented, 0u);
  EXPECT_GE(ground_truth::outward_share(from_subset, torus.true_normals), 0.995);
  EXPECT_LE(orienters::sign_differences(from_subset, whole), torus.points.size() / 200);

  // Nearby sheets: carried signs must not leak to the other side.
  const shapes::Sample plate = shapes::plate(30000, 0.04, 6);
  const std::vector<Vector_3> plate_oriented =
    orienters::contraction_visibility(plate.points, ground_truth::pca_normals(plate.points, 10), nullptr,
                                      CGAL::parameters::maximum_number_of_solved_points(10000));
  EXPECT_GE(ground_truth::outward_share(plate_oriented, plate.true_normals), 0.97);
}

TEST(EndToEnd, PlanarPatchComesOutOnOneSide)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1., 1.);
  std::vector<Point_3> points;
  std::vector<Vector_3> normals;
  for (int i = 0; i < 3000; ++i)
  {
    points.emplace_back(unit(random), unit(random), 0.);
    normals.emplace_back(0, 0, i % 3 ? 1. : -1.);
  }
  const std::vector<Vector_3> oriented = orienters::contraction_visibility(points, normals);
  for (const Vector_3& n : oriented)
    EXPECT_EQ(n, oriented.front());
}

namespace {

/// PCA (k = 18) normals of n points sampled on CGAL's mesh `name`, moved by `noise` (a share of the diagonal).
ground_truth::Sample noisy_mesh_sample(const char* name, std::size_t n, double noise, std::vector<Vector_3>& normals)
{
  ground_truth::Mesh mesh;
  EXPECT_TRUE(ground_truth::load_mesh(std::string(CGAL_DATA_DIR) + "/meshes/" + name + ".off", mesh)) << name;
  ground_truth::Sample s = ground_truth::sample_mesh(mesh, n, 7);
  if (noise > 0.)
    ground_truth::add_fixed_distance_noise(s, noise, 11);
  normals = ground_truth::pca_normals(s.points, 18);
  return s;
}

/// On 30,000 points of `name` moved by `noise`, the consistent share is at least `at_least` and at most
/// `below_mst` (half a point) below mst_orient_normals' on the same normals.
void expect_consistent_as_with_mst(const char* name, double noise, double at_least, double below_mst = 0.005)
{
  std::vector<Vector_3> normals;
  const ground_truth::Sample s = noisy_mesh_sample(name, 30000, noise, normals);
  const double ours =
    ground_truth::consistent_share(orienters::contraction_visibility(s.points, normals), s.true_normals);
  const double mst = ground_truth::consistent_share(orienters::mst(s.points, normals, 18), s.true_normals);
  EXPECT_GE(ours, at_least) << name;
  EXPECT_GE(ours, mst - below_mst) << name;
}

} // namespace

TEST(OpenMeshes, NoisySheetsComeOutConsistentAsWithMst)
{
  // Under noise each view sees only the near face of the noise layer; the
  // sheets are found open through their points' neighbourhoods (open_pieces.h).
  // Before, they came out in patches: 63 % and 63 % consistent.
  for (const char* name : {"fold", "negative"})
    expect_consistent_as_with_mst(name, 0.005, 0.98);
}

TEST(OpenMeshes, NoisySheetsReadBothWaysComeOutAsWithMst)
{
  // At 1 % noise a sheet is a layer each view sees on its near face only. The planes triangular_hole and
  // degtri_sliding read as closed (0.195-0.198 of their sightings from behind) and came out split into the top
  // and the bottom of their layer, 50 % consistent; patch-01 reads as open (0.225) and came out 55 %. Read both
  // ways, each keeps the reading whose reliable edges disagree less (open_pieces.h).
  for (const char* name : {"triangular_hole", "degtri_sliding", "patch-01"})
    expect_consistent_as_with_mst(name, 0.01, 0.9);
}

TEST(OpenMeshes, NoisySheetsThatBothReadingsLeaveInPatchesComeOutAsWithMst)
{
  // At 1 % noise both readings left three_peaks, patch-30 and nefertiti in patches: 79.33, 92.63 and 93.45 %
  // consistent on these samples, against 97.90, 98.24 and 96.47 % with mst_orient_normals. A spanning tree that
  // disagrees on 80 times fewer of their reliable edges replaces the reading (undecided_pieces.h).
  for (const char* name : {"three_peaks", "patch-30", "nefertiti"})
    expect_consistent_as_with_mst(name, 0.01, 0.95);
}

TEST(OpenMeshes, AFlatSheetSeenFromOneSidePerPointComesOutAsWithMst)
{
  // polygon_mesh, clean, 30K points: 0.116 of its sightings from behind, below the share that reads a piece
  // both ways, and it came out in two halves (55.15 % consistent, MST 99.73 %). It is flat and in one layer.
  expect_consistent_as_with_mst("polygon_mesh", 0., 0.99);
}

TEST(OpenMeshes, FlatSheetsUnderHeavyNoiseComeOutOnOneSide)
{
  // At 3 % noise a sheet's layer is 7 neighbour distances thick. Read as closed, too, the sheets kept the
  // closed reading, which splits the layer into its top and its bottom: 50 % consistent. A flat piece in one
  // layer is open (open_pieces.h); its patches stay within a few points of mst_orient_normals'.
  for (const char* name : {"plane", "fold", "quad"})
    expect_consistent_as_with_mst(name, 0.03, 0.75, 0.05);
}

TEST(OpenMeshes, AThinClosedPartSampledSparselyIsNotTakenForASheet)
{
  // The blade's two faces are a few graph edges apart at 4,000 points: seen
  // through the neighbourhoods of every point it would look open (49 %).
  std::vector<Vector_3> normals;
  const ground_truth::Sample s = noisy_mesh_sample("blade", 4000, 0., normals);
  EXPECT_GE(ground_truth::outward_share(orienters::contraction_visibility(s.points, normals), s.true_normals), 0.95);
}

struct Mesh_case
{
  const char* name;
  double at_least; // share of points outward that the orienter must reach
};

class CgalMeshes : public ::testing::TestWithParam<Mesh_case>
{};

// 50K points with PCA (k = 18) normals: the bar of the project's issue, and
// never more than half a point below mst_orient_normals on the same normals.
TEST_P(CgalMeshes, AtLeastTheBarAndNotBelowMst)
{
  const Mesh_case c = GetParam();
  ground_truth::Mesh mesh;
  ASSERT_TRUE(ground_truth::load_mesh(std::string(CGAL_DATA_DIR) + "/meshes/" + c.name + ".off", mesh));
  const ground_truth::Sample s = ground_truth::sample_mesh(mesh, 50000, 1);
  const std::vector<Vector_3> unoriented = ground_truth::pca_normals(s.points, 18);
  const double ours =
    ground_truth::outward_share(orienters::contraction_visibility(s.points, unoriented), s.true_normals);
  const double mst = ground_truth::outward_share(orienters::mst(s.points, unoriented, 18), s.true_normals);
  std::cout << c.name << ": contraction-visibility " << 100. * ours << " %, mst_orient_normals " << 100. * mst
            << " %" << std::endl;
  EXPECT_GE(ours, c.at_least);
  EXPECT_GE(ours, mst - 0.005);
}

INSTANTIATE_TEST_SUITE_P(Data, CgalMeshes,
                         ::testing::Values(Mesh_case{"bunny00", 0.995}, Mesh_case{"armadillo", 0.995},
                                           Mesh_case{"blade", 0.90}, Mesh_case{"man", 0.95}, Mesh_case{"lion", 0.99},
                                           Mesh_case{"dino", 0.99}),
                         [](const ::testing::TestParamInfo<Mesh_case>& info) {
                           std::string name = info.param.name;
                           return name;
                         });

TEST(Callback, ReportsProgressInOrderUpToOne)
{
  const shapes::Sample s = shapes::sphere(3000, Point_3(0, 0, 0), 1., 10);
  for (double agreement_threshold : {0., 1.})
  {
    std::vector<double> reported;
    orienters::contraction_visibility(s.points, ground_truth::pca_normals(s.points, 18), nullptr,
                                      CGAL::parameters::viewpoint_agreement_threshold(agreement_threshold)
                                        .callback(std::function<bool(double)>([&](double p) {
                                          reported.push_back(p);
                                          return true;
                                        })));
    ASSERT_GE(reported.size(), 5u);
    EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end())) << agreement_threshold;
    EXPECT_GE(reported.front(), 0.);
    EXPECT_EQ(reported.back(), 1.);
  }
}

namespace {

/// Cancels the orienter at each of its progress calls but the last, on the points and normals given with
/// `parameters`, and checks that every run returns the range's begin and leaves the normals as they were.
/// Returns the number of progress calls of a run that is not cancelled.
template <typename Parameters>
std::size_t expect_cancelling_at_any_call_leaves_every_normal(const std::vector<Point_3>& points,
                                                              const std::vector<Vector_3>& normals,
                                                              const Parameters& parameters)
{
  std::size_t total_calls = 0;
  orienters::contraction_visibility(
    points, normals, nullptr,
    parameters.callback(std::function<bool(double)>([&](double) { return ++total_calls, true; })));
  // The last call reports 1 after everything is written: cancelling there is too late by design.
  for (std::size_t cancel_at = 1; cancel_at < total_calls; ++cancel_at)
  {
    std::vector<orienters::Indexed_point> data = orienters::indexed(points, normals);
    const std::vector<orienters::Indexed_point> before = data;
    std::size_t calls = 0;
    const auto result = CGAL::orient_by_contraction_visibility(
      data, parameters.point_map(orienters::Point_map())
              .normal_map(orienters::Normal_map())
              .callback(std::function<bool(double)>([&](double) { return ++calls < cancel_at; })));
    EXPECT_EQ(result, data.begin()) << cancel_at << " of " << total_calls;
    EXPECT_EQ(data, before) << cancel_at << " of " << total_calls;
    EXPECT_EQ(calls, cancel_at);
  }
  return total_calls;
}

} // namespace

TEST(Callback, CancellingAtAnyCallLeavesEveryNormalAsItWas)
{
  const shapes::Sample s = shapes::sphere(2000, Point_3(0, 0, 0), 1., 11);
  const std::vector<Vector_3> normals = ground_truth::pca_normals(s.points, 18);
  // Every point solved, then a subset solved and the signs carried to the rest,
  // then every point solved and every piece checked by the viewpoint groups
  // (threshold 1: the sphere's piece is propagated unless the groups agree everywhere).
  const std::pair<std::size_t, double> runs[] = {{2000, 0.}, {500, 0.}, {2000, 1.}};
  for (const auto& run : runs)
  {
    SCOPED_TRACE(std::to_string(run.first) + " solved, threshold " + std::to_string(run.second));
    expect_cancelling_at_any_call_leaves_every_normal(
      s.points, normals,
      CGAL::parameters::maximum_number_of_solved_points(run.first).viewpoint_agreement_threshold(run.second));
  }
}

TEST(Callback, CancellingWhileASheetIsReadBothWaysLeavesEveryNormalAsItWas)
{
  // A noisy sheet is read both ways (open_pieces.h): its second smoothing and its spanning tree report
  // progress, which a closed sphere of as many points does not.
  std::vector<Vector_3> sheet_normals;
  const ground_truth::Sample sheet = noisy_mesh_sample("patch-01", 3000, 0.01, sheet_normals);
  const shapes::Sample sphere = shapes::sphere(3000, Point_3(0, 0, 0), 1., 11);
  std::size_t sphere_calls = 0;
  orienters::contraction_visibility(
    sphere.points, ground_truth::pca_normals(sphere.points, 18), nullptr,
    CGAL::parameters::callback(std::function<bool(double)>([&](double) { return ++sphere_calls, true; })));
  EXPECT_GT(expect_cancelling_at_any_call_leaves_every_normal(sheet.points, sheet_normals,
                                                              CGAL::parameters::default_values()),
            sphere_calls);
}

TEST(StageObserver, SeesEveryStageInOrderAndTheOutputIsTheResult)
{
  const shapes::Sample s = shapes::sphere(3000, Point_3(0, 0, 0), 1., 12);
  const std::vector<Vector_3> normals = ground_truth::pca_normals(s.points, 18);
  // The inner images that the views compare with the input: the contracted points (normal_offset 0), which
  // the contraction moves off the normals' lines, or with a positive normal_offset the inner ends of the normals.
  for (const double offset : {0., 0.25})
  {
    std::vector<std::string> stages;
    std::vector<Vector_3> observed_output, observed_normals;
    std::size_t moved = 0, along_the_normal = 0;
    std::vector<Point_3> observed_input;
    const std::vector<Vector_3> oriented = orienters::contraction_visibility(
      s.points, normals, nullptr,
      CGAL::parameters::normal_offset(offset).stage_observer(
        CGAL::Orient_by_contraction_visibility::internal::Stage_observer(
          [&](const char* stage, const std::vector<Point_3>& where, const std::vector<Vector_3>& n) {
            stages.push_back(stage);
            EXPECT_EQ(where.size(), s.points.size());
            EXPECT_EQ(n.size(), s.points.size());
            if (stages.back() == "input")
            {
              observed_input = where;
              observed_normals = n;
            }
            if (stages.back() == "contracted")
              for (std::size_t i = 0; i < where.size() && i < observed_input.size(); ++i)
              {
                const Vector_3 step = where[i] - observed_input[i];
                moved += step != CGAL::NULL_VECTOR;
                along_the_normal += CGAL::cross_product(step, observed_normals[i]).squared_length() <=
                                    1e-12 * step.squared_length() * observed_normals[i].squared_length();
              }
            if (stages.back() == "output")
              observed_output = n;
          })));
    EXPECT_EQ(stages,
              (std::vector<std::string>{"input", "contracted", "voted", "first smoothing", "solved", "output"}));
    EXPECT_EQ(moved, s.points.size()) << "the inner images are reported, not the input";
    if (offset > 0.)
      EXPECT_EQ(along_the_normal, s.points.size()) << "the inner ends of the normals";
    else
      EXPECT_LT(along_the_normal, s.points.size() / 2) << "the contracted points";
    ASSERT_EQ(observed_output.size(), oriented.size());
    for (std::size_t i = 0; i < oriented.size(); ++i)
      EXPECT_GT(observed_output[i] * oriented[i], 0.);
  }
}

TEST(StageObserver, StagesUpToSolvedSeeTheSubsetAndOutputSeesEveryPoint)
{
  const shapes::Sample s = shapes::sphere(3000, Point_3(0, 0, 0), 1., 12);
  std::vector<std::pair<std::string, std::size_t> > seen;
  orienters::contraction_visibility(
    s.points, ground_truth::pca_normals(s.points, 18), nullptr,
    CGAL::parameters::maximum_number_of_solved_points(1000).stage_observer(
      CGAL::Orient_by_contraction_visibility::internal::Stage_observer(
        [&](const char* stage, const std::vector<Point_3>& where, const std::vector<Vector_3>&) {
          seen.emplace_back(stage, where.size());
        })));
  ASSERT_EQ(seen.size(), 6u);
  for (std::size_t t = 0; t + 1 < seen.size(); ++t)
  {
    EXPECT_EQ(seen[t].second, seen[0].second) << seen[t].first;
    EXPECT_NEAR(double(seen[t].second), 1000., 150.) << seen[t].first;
  }
  EXPECT_EQ(seen.back(), (std::pair<std::string, std::size_t>("output", 3000)));
}
