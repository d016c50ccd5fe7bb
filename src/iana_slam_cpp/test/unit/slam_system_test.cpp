#include "iana_slam_cpp/slam/slam_system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "synthetic_world.h"

namespace iana_slam_cpp {
namespace slam {
namespace {

// Drives twice around the inner block of LoopWorld with odometry that drifts in heading and
// scale, and checks the SLAM trajectory against the truth (relative to the first pose).
TEST(SlamSystemTest, TracksADriftingLoopAndClosesIt) {
  const auto world = test::LoopWorld();
  std::vector<Pose2> truth;
  const double corners[4][2] = {{-8.0, 4.25}, {8.0, 4.25}, {8.0, -4.25}, {-8.0, -4.25}};
  for (int lap = 0; lap < 2; ++lap) {
    for (int c = 0; c < 4; ++c) {
      const double* a = corners[c];
      const double* b = corners[(c + 1) % 4];
      const double heading = std::atan2(b[1] - a[1], b[0] - a[0]);
      const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
      for (double s = 0.0; s < len; s += 0.1) {
        truth.emplace_back(a[0] + s * std::cos(heading), a[1] + s * std::sin(heading), heading);
      }
    }
  }
  SlamOptions options;
  options.submap_nodes = 10;
  SlamSystem slam(options);
  Pose2 odom;
  std::vector<Pose2> estimate;
  for (size_t i = 0; i < truth.size(); ++i) {
    if (i > 0) {
      const Pose2 m = Between(truth[i - 1], truth[i]);
      odom = odom * Pose2(m.x * 1.04, m.y, m.theta * 1.05 + 0.004);  // ~2.3 deg/m heading drift
    }
    estimate.push_back(slam.AddScan(0.2 * i, test::SimulateScan(world, truth[i]), odom, Pose2()));
  }
  slam.Finish();
  double sum = 0.0, worst = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const Pose2 rel = Between(truth[0], truth[i]);
    const double e = (slam.ScanPose(i).Translation() - rel.Translation()).norm();
    sum += e;
    worst = std::max(worst, e);
    EXPECT_NEAR(NormalizeAngle(slam.ScanPose(i).theta - rel.theta), 0.0, 0.02) << "scan " << i;
  }
  EXPECT_LT(sum / truth.size(), 0.03);
  EXPECT_LT(worst, 0.10);
  EXPECT_GT(slam.statistics().loop_closures, 0u);
  EXPECT_EQ(slam.num_scans(), truth.size());
  const OccupancyMap map = slam.BuildMap();
  EXPECT_GT(map.width * map.resolution, 15.0);
}

TEST(SlamSystemTest, EmptyAndInvalidScansFallBackToOdometry) {
  SlamSystem slam{SlamOptions()};
  RangeScan bad;
  bad.angle_min = -M_PI;
  bad.angle_increment = 2 * M_PI / 360;
  bad.range_max = 12.0;
  bad.ranges.assign(360, NAN);
  Pose2 p = slam.AddScan(0.0, bad, Pose2(0, 0, 0), Pose2());
  EXPECT_DOUBLE_EQ(p.x, 0.0);
  p = slam.AddScan(0.1, RangeScan(), Pose2(0.5, 0.1, 0.2), Pose2());
  EXPECT_NEAR(p.x, 0.5, 1e-9);
  EXPECT_NEAR(p.y, 0.1, 1e-9);
  EXPECT_NEAR(p.theta, 0.2, 1e-9);
  EXPECT_EQ(slam.num_scans(), 2u);
}

// A 6 x 4 m room whose south wall has a 3 m glass front (no segment: the lidar sees through it and
// nothing lies beyond): the beams through it return nothing.
OccupancyMap GlassRoomMap(const SlamOptions& options) {
  const std::vector<test::Segment> world{{0, 0, 1.5, 0}, {4.5, 0, 6, 0}, {6, 0, 6, 4}, {6, 4, 0, 4}, {0, 4, 0, 0},
                                         {2.0, 3.0, 2.6, 3.0}};
  SlamSystem slam{options};
  for (int i = 0; i < 9; ++i) {
    const Pose2 pose(2.0 + 0.25 * i, 2.0, 0.05 * i);
    slam.AddScan(0.5 * i, test::SimulateScan(world, pose, 360, 6.0), pose, Pose2());
  }
  return slam.BuildMap();
}

int8_t CellAt(const OccupancyMap& map, double x, double y) {
  const int ix = static_cast<int>(std::floor((x - map.origin_x) / map.resolution));
  const int iy = static_cast<int>(std::floor((y - map.origin_y) / map.resolution));
  if (ix < 0 || iy < 0 || ix >= map.width || iy >= map.height) return -1;
  return map.data[static_cast<size_t>(iy) * map.width + ix];
}

TEST(SlamSystemTest, BeamsWithoutReturnClearTheRoomUpToTheGlassButNotBeyondIt) {
  // First pose = map origin: the world's (2, 2) is the map's (0, 0).
  SlamOptions off;
  off.no_return_ray_length = 0.0;
  const OccupancyMap before = GlassRoomMap(off);
  const OccupancyMap after = GlassRoomMap(SlamOptions());
  // 0.8 m before the glass, straight south of the robot: only beams through the glass cross it
  EXPECT_EQ(CellAt(before, 1.0, -1.2), -1);
  EXPECT_EQ(CellAt(after, 1.0, -1.2), 0);
  // within no_return_hull_margin (0.5 m) of the walls' hull the beams without a return clear nothing,
  // and beyond the glass (outside the hull) nothing becomes free, even within no_return_ray_length
  EXPECT_EQ(CellAt(after, 1.0, -1.7), -1);
  EXPECT_EQ(CellAt(after, 1.0, -2.3), -1);
  EXPECT_EQ(CellAt(after, 1.0, -2.8), -1);
  // the walls stay walls (they lie on cell edges: a hit may fall on either side)
  EXPECT_TRUE(CellAt(after, 3.98, 0.5) == 100 || CellAt(after, 4.02, 0.5) == 100);
  EXPECT_TRUE(CellAt(after, -1.25, -1.98) == 100 || CellAt(after, -1.25, -2.02) == 100);
  EXPECT_EQ(CellAt(after, 3.98, 0.5) == 100 || CellAt(after, 4.02, 0.5) == 100,
            CellAt(before, 3.98, 0.5) == 100 || CellAt(before, 4.02, 0.5) == 100);
}

}  // namespace
}  // namespace slam
}  // namespace iana_slam_cpp
