#include "iana_slam_cpp/slam/occupancy_grid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "iana_slam_cpp/slam/range_scan.h"

namespace iana_slam_cpp {
namespace slam {
namespace {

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

TEST(ScanPreprocessingTest, RejectsInvalidReadingsAndThinsPoints) {
  RangeScan scan;
  scan.angle_min = 0.0;
  scan.angle_increment = 0.001;
  scan.range_min = 0.15;
  scan.range_max = 12.0;
  scan.ranges = {NAN, INFINITY, -INFINITY, 0.0f, -1.0f, 0.05f, 12.0f, 50.0f, 2.0f, 2.0f, 2.0f, 5.0f};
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
