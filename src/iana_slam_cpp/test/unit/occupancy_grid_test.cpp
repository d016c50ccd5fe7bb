#include "iana_slam_cpp/slam/occupancy_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "iana_slam_cpp/slam/range_scan.h"

namespace iana_slam_cpp {
namespace slam {
namespace {

// A scan starting at angle 0 with the lidar's 0.15 m minimum range.
RangeScan ScanFromZero(double angle_increment, double range_max, std::vector<float> ranges) {
  RangeScan scan;
  scan.angle_min = 0.0;
  scan.angle_increment = angle_increment;
  scan.range_min = 0.15;
  scan.range_max = range_max;
  scan.ranges = std::move(ranges);
  return scan;
}

TEST(OccupancyGridTest, RayCastingMarksHitOccupiedAndPathFree) {
  OccupancyGrid grid;
  const PointCloud2D points{Eigen::Vector2f(2.0f, 0.0f)};
  // Four misses are needed to pass the free threshold with P(miss) = 0.4.
  for (int i = 0; i < 5; ++i) grid.InsertScan(Pose2(0.0, 0.0, 0.0), points);
  EXPECT_GT(grid.Probability(2.01, 0.01), 0.9);
  EXPECT_LT(grid.Probability(1.0, 0.01), 0.2);
  EXPECT_LT(grid.Probability(0.1, 0.01), 0.2);
  EXPECT_FALSE(grid.IsKnown(1.0, 1.0));
  EXPECT_DOUBLE_EQ(grid.Probability(1.0, 1.0), 0.5);
  const OccupancyMap map = grid.ToMap();
  auto cell = [&](double x, double y) {
    const int ix = static_cast<int>(std::floor((x - map.origin_x) / map.resolution));
    const int iy = static_cast<int>(std::floor((y - map.origin_y) / map.resolution));
    return map.data[static_cast<size_t>(iy) * map.width + ix];
  };
  EXPECT_EQ(cell(2.01, 0.01), 100);
  EXPECT_EQ(cell(1.0, 0.01), 0);
  EXPECT_EQ(cell(1.0, 1.0), -1);
}

TEST(OccupancyGridTest, SingleMissAfterManyHitsKeepsCellOccupied) {
  OccupancyGrid grid;
  for (int i = 0; i < 10; ++i) grid.InsertScan(Pose2(0.0, 0.0, 0.0), {Eigen::Vector2f(1.0f, 0.0f)});
  grid.InsertScan(Pose2(0.0, 0.0, 0.0), {Eigen::Vector2f(3.0f, 0.0f)});  // beam passes through
  EXPECT_GT(grid.Probability(1.01, 0.01), 0.65);
  // Log-odds are clamped, so enough misses free the cell again (a moved obstacle).
  for (int i = 0; i < 40; ++i) grid.InsertScan(Pose2(0.0, 0.0, 0.0), {Eigen::Vector2f(3.0f, 0.0f)});
  EXPECT_LT(grid.Probability(1.01, 0.01), 0.2);
}

TEST(OccupancyGridTest, GrowsWithoutLosingCells) {
  OccupancyGrid grid;
  for (int i = 0; i < 3; ++i) grid.InsertScan(Pose2(0.0, 0.0, 0.0), {Eigen::Vector2f(1.0f, 0.0f)});
  const double before = grid.Probability(1.01, 0.01);
  // 60 m away in both directions: the grid must grow to the left, bottom, right and top.
  for (int i = 0; i < 3; ++i) grid.InsertScan(Pose2(-60.0, -60.0, 0.0), {Eigen::Vector2f(1.0f, 0.0f)});
  for (int i = 0; i < 3; ++i) grid.InsertScan(Pose2(60.0, 60.0, 0.0), {Eigen::Vector2f(1.0f, 0.0f)});
  EXPECT_DOUBLE_EQ(grid.Probability(1.01, 0.01), before);
  EXPECT_GT(grid.Probability(-58.99, -59.99), 0.9);
  EXPECT_GT(grid.Probability(61.01, 60.01), 0.9);
  EXPECT_GE(grid.log_odds().width() * grid.log_odds().resolution(), 120.0);
}

TEST(OccupancyGridTest, FreeRayClearsWithoutHit) {
  OccupancyGrid grid;
  for (int i = 0; i < 5; ++i) grid.InsertFreeRay(Pose2(0.0, 0.0, M_PI / 2), 0.0, 2.0);
  EXPECT_LT(grid.Probability(0.01, 1.99), 0.2);
  EXPECT_FALSE(grid.IsKnown(0.01, 2.2));
}

TEST(OccupancyGridTest, RenderingOptionsAreRangeChecked) {
  OccupancyGridOptions o;
  std::string error;
  EXPECT_TRUE(ValidOccupancyGridOptions(o, &error));
  o.miss_probability = 0.5;  // a pass-through would carry no information
  EXPECT_FALSE(ValidOccupancyGridOptions(o, &error));
  EXPECT_NE(error.find("miss_probability"), std::string::npos);
  o = OccupancyGridOptions();
  o.hit_probability = NAN;
  EXPECT_FALSE(ValidOccupancyGridOptions(o, &error));
  EXPECT_NE(error.find("hit_probability"), std::string::npos);
}

TEST(OccupancyGridTest, OccupiedHullSpansTheWallsAndClipsRays) {
  OccupancyGrid grid;
  EXPECT_TRUE(grid.OccupiedHull().empty());
  // Four walls of a 4 x 2 m room seen from its middle; then one cell that is only free.
  const Pose2 centre(2.0, 1.0, 0.0);
  for (int i = 0; i < 5; ++i) {
    grid.InsertScan(centre, {Eigen::Vector2f(1.99f, 0.0f), Eigen::Vector2f(-1.99f, 0.0f), Eigen::Vector2f(0.0f, 0.99f),
                             Eigen::Vector2f(0.0f, -0.99f)});
  }
  const std::vector<Eigen::Vector2d> hull = grid.OccupiedHull();
  ASSERT_GE(hull.size(), 3u);
  // The hull holds the four hit cells' outer corners: x in [0, 4.0], y in [0, 2.0] (0.05 m cells).
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const auto& p : hull) {
    min_x = std::min(min_x, p.x());
    max_x = std::max(max_x, p.x());
    min_y = std::min(min_y, p.y());
    max_y = std::max(max_y, p.y());
  }
  EXPECT_NEAR(min_x, 0.0, 1e-9);
  EXPECT_NEAR(max_x, 4.0, 1e-9);
  EXPECT_NEAR(min_y, 0.0, 1e-9);
  EXPECT_NEAR(max_y, 2.0, 1e-9);
  // From the centre, a ray east leaves the hull at x 4.0 at the latest; towards a corner at the diamond's edge.
  const double east = ClipToConvexPolygon(hull, Eigen::Vector2d(2.0, 1.0), Eigen::Vector2d(1.0, 0.0), 10.0);
  EXPECT_GT(east, 1.9);
  EXPECT_LE(east, 2.0 + 1e-9);
  EXPECT_DOUBLE_EQ(ClipToConvexPolygon(hull, Eigen::Vector2d(2.0, 1.0), Eigen::Vector2d(1.0, 0.0), 0.5), 0.5);
  EXPECT_LT(ClipToConvexPolygon(hull, Eigen::Vector2d(9.0, 1.0), Eigen::Vector2d(1.0, 0.0), 1.0), 0.0);
  // Shrunk by 0.5 m (edges moved inwards): the diamond's east corner, between edges of slope 1/2,
  // moves 0.5 / sin(atan(1/2)) = 1.12 m west; a sensor within the margin clips to nothing.
  const double shrunk = ClipToConvexPolygon(hull, Eigen::Vector2d(2.0, 1.0), Eigen::Vector2d(1.0, 0.0), 10.0, 0.5);
  EXPECT_NEAR(shrunk, east - 0.5 / std::sin(std::atan(0.5)), 0.05);
  EXPECT_LT(ClipToConvexPolygon(hull, Eigen::Vector2d(3.8, 1.0), Eigen::Vector2d(1.0, 0.0), 1.0, 0.5), 0.0);
}

TEST(ScanPreprocessingTest, NoReturnAnglesAreInfAndBeyondRangeOnly) {
  const RangeScan scan = ScanFromZero(0.5, 6.0, {INFINITY, NAN, -INFINITY, 0.0f, 2.0f, 6.0f, 7.5f, 0.05f});
  const std::vector<float> angles = NoReturnAngles(scan, ScanFilterOptions());
  ASSERT_EQ(angles.size(), 3u);  // +inf, the reading at range_max and the one beyond it
  EXPECT_FLOAT_EQ(angles[0], 0.0f);
  EXPECT_FLOAT_EQ(angles[1], 2.5f);
  EXPECT_FLOAT_EQ(angles[2], 3.0f);
}

TEST(ScanPreprocessingTest, RejectsInvalidReadingsAndThinsPoints) {
  const RangeScan scan =
      ScanFromZero(0.001, 12.0, {NAN, INFINITY, -INFINITY, 0.0f, -1.0f, 0.05f, 12.0f, 50.0f, 2.0f, 2.0f, 2.0f, 5.0f});
  ScanFilterOptions o;
  const PointCloud2D points = ScanToPoints(scan, o);
  ASSERT_EQ(points.size(), 4u);  // the three 2 m returns and the 5 m one
  EXPECT_NEAR(points[0].norm(), 2.0, 1e-5);
  EXPECT_NEAR(points[3].norm(), 5.0, 1e-5);
  // Beams 1 mrad apart at 2 m land 2 mm apart: one voxel.
  EXPECT_EQ(VoxelFilter(points, 0.05).size(), 2u);
  RangeScan empty;
  EXPECT_TRUE(ScanToPoints(empty, o).empty());
}

}  // namespace
}  // namespace slam
}  // namespace iana_slam_cpp
