#include "iana_slam_cpp/slam/localizer.h"

#include <gtest/gtest.h>

#include "synthetic_world.h"

namespace iana_slam_cpp {
namespace slam {
namespace {

OccupancyMap WorldMap(const std::vector<test::Segment>& world) {
  OccupancyGrid grid;
  for (double x = -8.0; x <= 8.0; x += 1.0) {
    for (double y : {-4.25, 4.25}) {
      const Pose2 p(x, y, 0.0);
      for (int k = 0; k < 5; ++k) grid.InsertScan(p, ScanToPoints(test::SimulateScan(world, p), ScanFilterOptions()));
    }
  }
  return grid.ToMap();
}

TEST(LocalizerTest, TracksOnFixedMapAndRelocalizesFromAGuess) {
  const auto world = test::LoopWorld();
  const OccupancyMap map = WorldMap(world);
  Localizer loc(SlamOptions(), LocalizerOptions(), map);
  // Robot starts at (-5, 4.25); odometry frame starts at zero and drifts in heading.
  const Pose2 start(-5.0, 4.25, 0.0);
  loc.SetPose(start);
  Pose2 odom;
  Pose2 truth = start;
  for (int i = 0; i < 60; ++i) {
    const Pose2 step(0.1, 0.0, 0.0);
    truth = truth * step;
    odom = odom * Pose2(0.104, 0.0, 0.006);
    const LocalizationResult r = loc.Track(test::SimulateScan(world, truth), odom, Pose2());
    ASSERT_TRUE(r.matched) << i;
    EXPECT_NEAR(r.pose.x, truth.x, 0.05) << i;
    EXPECT_NEAR(r.pose.y, truth.y, 0.05) << i;
    EXPECT_NEAR(r.pose.theta, truth.theta, 0.02) << i;
  }
  // The map is untouched by tracking.
  EXPECT_EQ(loc.map().data, map.data);
  // Kidnap: the robot is really at (3, -4.25, pi); the guess is 1 m and 20 deg off.
  const Pose2 kidnapped(3.0, -4.25, M_PI);
  loc.RequestRelocalization(Pose2(3.8, -3.7, M_PI - 0.35));
  const LocalizationResult r = loc.Track(test::SimulateScan(world, kidnapped), odom, Pose2());
  EXPECT_TRUE(r.relocalized);
  EXPECT_NEAR(r.pose.x, kidnapped.x, 0.05);
  EXPECT_NEAR(r.pose.y, kidnapped.y, 0.05);
  EXPECT_NEAR(NormalizeAngle(r.pose.theta - kidnapped.theta), 0.0, 0.02);
  // map -> odom composes with odometry to the map pose.
  const Pose2 composed = loc.MapToOdom() * odom;
  EXPECT_NEAR(composed.x, r.pose.x, 1e-9);
}

}  // namespace
}  // namespace slam
}  // namespace iana_slam_cpp
