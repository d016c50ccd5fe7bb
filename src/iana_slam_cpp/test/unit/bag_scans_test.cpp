#include "../../src/tools/bag_scans.h"

#include <gtest/gtest.h>

#include <cmath>

namespace iana_slam_cpp {
namespace tools {
namespace {

// The real TurtleBot 4 bag from the shared datasets (not shipped in the repository).
const char* kBag = "/work/shared/datasets/slam/real_robot/turtlebot4_olin_mac/macfirst_floor_take_2.bag";

TEST(BagScansTest, ReadsScansWithOdometryAndLaserMountFromTf) {
  std::vector<io::LaserRecord> records;
  size_t skipped = 0;
  std::string error;
  ASSERT_TRUE(ReadBagScans(kBag, "scan", "odom", "base_footprint", &records, &skipped, &error)) << error;
  // 357 scans in the bag; the first precedes the first odometry TF.
  EXPECT_EQ(records.size() + skipped, 357u);
  EXPECT_LE(skipped, 2u);
  ASSERT_FALSE(records.empty());
  EXPECT_EQ(records[0].scan.ranges.size(), 720u);
  // base_link -> rplidar_link is yawed +90 deg (tf_static), base_link coincides with base_footprint in the plane.
  EXPECT_NEAR(records[0].laser_offset.theta, M_PI / 2, 0.01);
  for (size_t i = 1; i < records.size(); ++i) ASSERT_GT(records[i].time, records[i - 1].time);
  // About 8 m of odometry path over the bag.
  double path = 0.0;
  for (size_t i = 1; i < records.size(); ++i) {
    path += std::hypot(records[i].odom.x - records[i - 1].odom.x, records[i].odom.y - records[i - 1].odom.y);
  }
  EXPECT_GT(path, 6.0);
  EXPECT_LT(path, 11.0);
}

TEST(BagScansTest, MissingBagFailsWithMessage) {
  std::vector<io::LaserRecord> records;
  size_t skipped = 0;
  std::string error;
  EXPECT_FALSE(ReadBagScans("/nonexistent/x.bag", "scan", "odom", "base_footprint", &records, &skipped, &error));
  EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace tools
}  // namespace iana_slam_cpp
