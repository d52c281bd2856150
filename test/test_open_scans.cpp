// Copyright (c) 2026 the authors of the Orient_by_contraction_visibility package.
// SPDX-License-Identifier: GPL-3.0-or-later
// The whole method on open scans: scanner positions in the scan's own
// coordinates, a sensor per point, and the viewcube alone on CGAL's one-sided
// and airborne scans and on a planar patch (test_open_scan_stages.cpp has the
// stages; test_end_to_end.cpp the meshes with a border).

#include "orienters.h"
#include "shapes.h"

#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <boost/property_map/function_property_map.hpp>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#ifndef CGAL_DATA_DIR
#error "CGAL_DATA_DIR must name the unpacked data of libcgal-demo"
#endif

using ground_truth::Point_3;
using ground_truth::Vector_3;

/// A wavy open sheet (normals up) moved far from the origin and scaled, as a
/// scan in its own coordinates: [-1,1]^2 becomes 30 m around (1000, -500, 200).
shapes::Sample scanned_sheet()
{
  shapes::Sample sheet = shapes::wavy_sheet(5000, 0.15, 0., 3);
  for (Point_3& p : sheet.points)
    p = Point_3(1000, -500, 200) + 15. * (p - CGAL::ORIGIN);
  return sheet;
}

TEST(OpenScans, AScannerPositionInTheScansCoordinatesDecidesTheSideOfAnOpenSheet)
{
  const shapes::Sample sheet = scanned_sheet();
  const std::vector<Vector_3> normals = ground_truth::pca_normals(sheet.points, 18);
  for (double height : {40., -40.})
  {
    const std::vector<Point_3> scanner = {Point_3(1005, -495, 200 + height)};
    std::size_t unoriented = 1;
    const double up = ground_truth::outward_share(
      orienters::contraction_visibility(sheet.points, normals, &unoriented, CGAL::parameters::viewpoints(scanner)),
      sheet.true_normals);
    EXPECT_EQ(unoriented, 0u);
    EXPECT_GE(height > 0 ? up : 1. - up, 0.99) << "scanner at height " << height;
  }
}

TEST(OpenScans, EachPointFacesItsOwnSensorGivenByTheViewpointMap)
{
  const shapes::Sample sheet = scanned_sheet();
  const std::vector<Vector_3> normals = ground_truth::pca_normals(sheet.points, 18);
  for (double height : {40., -40.})
  {
    // Two sensors, each point taken by the one on its side of x = 1000.
    std::vector<Point_3> sensor;
    for (const Point_3& p : sheet.points)
      sensor.push_back(Point_3(p.x() < 1000 ? 990 : 1010, -500, 200 + height));
    const auto sensor_map = boost::make_function_property_map<orienters::Indexed_point>(
      [&](const orienters::Indexed_point& e) { return sensor[std::get<2>(e)]; });
    std::size_t unoriented = 1;
    const double up =
      ground_truth::outward_share(orienters::contraction_visibility(sheet.points, normals, &unoriented,
                                                                    CGAL::parameters::viewpoint_map(sensor_map)),
                                  sheet.true_normals);
    EXPECT_EQ(unoriented, 0u);
    EXPECT_GE(height > 0 ? up : 1. - up, 0.99) << "sensors at height " << height;
  }
}

TEST(OpenScans, APointFacesItsOwnSensorThoughOtherScannersSeeItFromBehind)
{
  // A room: a floor scanned from four stations inside it, its roof from one above it, both
  // wavy sheets 10 apart. The four inside stations see the roof from below; its own station
  // saw each roof point from above. Truth: everything up.
  shapes::Sample room = shapes::wavy_sheet(3000, 0.05, 0., 3);
  const shapes::Sample roof = shapes::wavy_sheet(3000, 0.05, 0., 4);
  for (std::size_t i = 0; i < roof.points.size(); ++i)
  {
    room.points.push_back(roof.points[i] + Vector_3(0, 0, 0.5));
    room.true_normals.push_back(roof.true_normals[i]);
  }
  const std::vector<Point_3> stations = {Point_3(-0.5, -0.5, 0.25), Point_3(0.5, -0.5, 0.25),
                                         Point_3(-0.5, 0.5, 0.25), Point_3(0.5, 0.5, 0.25), Point_3(0, 0, 3)};
  std::vector<Point_3> sensor;
  for (const Point_3& p : room.points)
    sensor.push_back(p.z() > 0.25 ? stations[4] : stations[(p.x() > 0 ? 1 : 0) + (p.y() > 0 ? 2 : 0)]);
  const auto sensor_map = boost::make_function_property_map<orienters::Indexed_point>(
    [&](const orienters::Indexed_point& e) { return sensor[std::get<2>(e)]; });
  const std::vector<Vector_3> normals = ground_truth::pca_normals(room.points, 18);
  EXPECT_GE(ground_truth::outward_share(
              orienters::contraction_visibility(room.points, normals, nullptr,
                                                CGAL::parameters::viewpoints(stations).viewpoint_map(sensor_map)),
              room.true_normals),
            0.99);
  // The positions alone turn the roof down.
  EXPECT_LT(ground_truth::outward_share(orienters::contraction_visibility(room.points, normals, nullptr,
                                                                          CGAL::parameters::viewpoints(stations)),
                                        room.true_normals),
            0.9);
}

TEST(OpenScans, EveryViewcubeSizeOrientsASphere)
{
  const shapes::Sample sphere = shapes::sphere(5000, Point_3(1, 2, 3), 2., 4);
  const std::vector<Vector_3> normals = ground_truth::pca_normals(sphere.points, 18);
  for (int count : {6, 14, 26})
    EXPECT_GE(ground_truth::outward_share(
                orienters::contraction_visibility(sphere.points, normals, nullptr,
                                                  CGAL::parameters::number_of_viewcube_viewpoints(count)),
                sphere.true_normals),
              0.999)
      << count << " viewpoints";
}

TEST(OpenScans, OneSidedScansComeOutOnTheirScannedSide)
{
  // CGAL's one-sided scans of a hippo, in pieces, with their scanner's normals as truth: the
  // viewcube sees them from both sides (83.75 % of hippo1 before pieces seen so were voted
  // from one side).
  for (const char* name : {"hippo1.ply", "hippo2.ply"})
  {
    CGAL::Point_set_3<Point_3> scan;
    ASSERT_TRUE(CGAL::IO::read_point_set(std::string(CGAL_DATA_DIR) + "/points_3/" + name, scan)) << name;
    ASSERT_TRUE(scan.has_normal_map());
    const std::vector<Point_3> points(scan.points().begin(), scan.points().end());
    const std::vector<Vector_3> truth(scan.normals().begin(), scan.normals().end());
    std::size_t unoriented = 1;
    const std::vector<Vector_3> oriented =
      orienters::contraction_visibility(points, ground_truth::pca_normals(points, 18), &unoriented);
    EXPECT_EQ(unoriented, 0u);
    EXPECT_GE(ground_truth::outward_share(oriented, truth), 0.99) << name;
  }
}

TEST(OpenScans, AnAirborneScanComesOutUpFromItsScannerAboveIt)
{
  // CGAL's airborne LIDAR scan b9_training.ply (22,300 points: ground, roofs, a few walls) with
  // jet normals, as CGAL's pipeline estimates them; the scanner somewhere above the scene, in the
  // scan's coordinates. Before the facing votes took part in the choice among the results and
  // took gamma 2, the ground came out down from 150 m (38.58 % up) and partly from 250 m (92.66 %):
  // the roofs and the ground meet only across walls, where no reliable edge says how their sides
  // must agree, and with gamma 1 the scanner saw too little of the ground.
  CGAL::Point_set_3<Point_3> scan;
  ASSERT_TRUE(CGAL::IO::read_point_set(std::string(CGAL_DATA_DIR) + "/points_3/b9_training.ply", scan));
  const std::vector<Point_3> points(scan.points().begin(), scan.points().end());
  const std::vector<Vector_3> normals = ground_truth::jet_normals(points, 18);
  const std::vector<Vector_3> up(points.size(), Vector_3(0, 0, 1));
  for (double height : {120., 150., 250., 400., 1000.})
  {
    const std::vector<Point_3> scanner = {Point_3(596694, 243676, height)};
    const std::vector<Vector_3> oriented =
      orienters::contraction_visibility(points, normals, nullptr, CGAL::parameters::viewpoints(scanner));
    EXPECT_GE(ground_truth::outward_share(oriented, up), 0.98) << "scanner at height " << height;
  }
}

TEST(OpenScans, AnAirborneScanComesOutUpWithoutItsScanner)
{
  // b9_training.ply with the viewcube: each point of the terrain is seen from one side only (a bump's top
  // from above, a dip's bottom from below), so its piece never read as open, and the ground came out down:
  // 37.66 % up with PCA normals. It is much thinner than wide and lies in one layer over its mean plane, so
  // it is read both ways (open_pieces.h); read open, the upper views' facing votes turn it up. With jet
  // normals the spanning tree then replaces the reading (91.72 %: doc/tuning.md, "Flat pieces in one layer").
  CGAL::Point_set_3<Point_3> scan;
  ASSERT_TRUE(CGAL::IO::read_point_set(std::string(CGAL_DATA_DIR) + "/points_3/b9_training.ply", scan));
  const std::vector<Point_3> points(scan.points().begin(), scan.points().end());
  const std::vector<Vector_3> up(points.size(), Vector_3(0, 0, 1));
  const std::vector<Vector_3> pca = ground_truth::pca_normals(points, 18),
                              jet = ground_truth::jet_normals(points, 18);
  EXPECT_GE(ground_truth::outward_share(orienters::contraction_visibility(points, pca), up), 0.95) << "PCA";
  EXPECT_GE(ground_truth::outward_share(orienters::contraction_visibility(points, jet), up), 0.9) << "jet";
}

TEST(OpenScans, APlanarCheckerboardComesOutOnOneSide)
{
  // A regular grid, its normals alternating +z and -z like a checkerboard.
  std::vector<Point_3> points;
  std::vector<Vector_3> normals;
  for (int x = 0; x < 100; ++x)
    for (int y = 0; y < 100; ++y)
    {
      points.emplace_back(0.01 * x, 0.01 * y, 0.);
      normals.emplace_back(0., 0., (x + y) % 2 ? 1. : -1.);
    }
  const std::vector<Vector_3> oriented = orienters::contraction_visibility(points, normals);
  for (const Vector_3& n : oriented)
    EXPECT_EQ(n, oriented.front());
}
