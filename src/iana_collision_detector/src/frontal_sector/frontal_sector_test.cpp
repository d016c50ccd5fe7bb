#include "iana_collision_detector/frontal_sector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace iana_collision_detector {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A 360-beam, 1° scan like the RPLidar A1's, all beams reading `fill`.
RangeScan FullTurnScan(float fill) {
  RangeScan scan;
  scan.angle_min = -M_PI;
  scan.angle_increment = kDeg;
  scan.range_min = 0.15;
  scan.range_max = 12.0;
  scan.ranges.assign(360, fill);
  return scan;
}

// Index of the beam pointing at `angle` (sensor frame) in FullTurnScan.
size_t BeamAt(double angle) { return static_cast<size_t>(std::lround((angle + M_PI) / kDeg)) % 360; }

TEST(FrontalSector, RotatedLidarSeesObstacleAheadNotBehind) {
  RangeScan scan = FullTurnScan(5.0f);
  scan.ranges[BeamAt(0.0)] = 0.4f;        // behind the robot: lidar mounted backwards
  scan.ranges[BeamAt(M_PI - 0.1)] = 1.2f;  // 0.1 rad left of straight ahead
  FrontalSectorConfig config;
  config.sensor_yaw = M_PI;
  const FrontalSectorResult result = DistanceToClosestObstacleAhead(scan, config);
  EXPECT_TRUE(result.valid);
  EXPECT_FLOAT_EQ(result.distance, 1.2f);
  EXPECT_FALSE(result.in_sector[BeamAt(0.0)]);

  config.sensor_yaw = 0.0;  // the wrong mount assumption would report the obstacle behind
  EXPECT_FLOAT_EQ(DistanceToClosestObstacleAhead(scan, config).distance, 0.4f);
}

TEST(FrontalSector, SectorIs45DegreesWide) {
  RangeScan scan = FullTurnScan(5.0f);
  scan.ranges[BeamAt(25.0 * kDeg)] = 0.5f;  // outside ±22.5°
  scan.ranges[BeamAt(-25.0 * kDeg)] = 0.5f;
  scan.ranges[BeamAt(-20.0 * kDeg)] = 2.0f;  // inside
  FrontalSectorConfig config;
  const FrontalSectorResult result = DistanceToClosestObstacleAhead(scan, config);
  EXPECT_FLOAT_EQ(result.distance, 2.0f);
  EXPECT_EQ(result.beams_in_sector, 45);  // -22° .. +22° at 1°
}

TEST(FrontalSector, InfinityMeansFreeUpToRangeMaxAndNanIsIgnored) {
  RangeScan scan = FullTurnScan(std::numeric_limits<float>::infinity());
  scan.ranges[BeamAt(0.0)] = std::numeric_limits<float>::quiet_NaN();
  FrontalSectorConfig config;
  FrontalSectorResult result = DistanceToClosestObstacleAhead(scan, config);
  EXPECT_TRUE(result.valid);
  EXPECT_FLOAT_EQ(result.distance, 12.0f);

  scan.ranges[BeamAt(5.0 * kDeg)] = 30.0f;  // beyond range_max
  EXPECT_FLOAT_EQ(DistanceToClosestObstacleAhead(scan, config).distance, 12.0f);
}

TEST(FrontalSector, BlindSectorIsReportedAsBlocked) {
  RangeScan scan = FullTurnScan(std::numeric_limits<float>::quiet_NaN());
  scan.ranges[BeamAt(90.0 * kDeg)] = 3.0f;  // outside the sector: must not make the sector look free
  const FrontalSectorResult result = DistanceToClosestObstacleAhead(scan, FrontalSectorConfig());
  EXPECT_FALSE(result.valid);
  EXPECT_FLOAT_EQ(result.distance, 0.0f);
}

TEST(FrontalSector, LidarDropoutsBelowRangeMinAreNotObstacles) {
  RangeScan scan = FullTurnScan(4.0f);
  for (int d = -10; d <= 10; ++d) scan.ranges[BeamAt(d * kDeg)] = 0.0f;  // RPLidar reports 0 for no echo
  const FrontalSectorResult result = DistanceToClosestObstacleAhead(scan, FrontalSectorConfig());
  EXPECT_FALSE(result.too_close);
  EXPECT_FLOAT_EQ(result.distance, 4.0f);
}

TEST(FrontalSector, DepthSensorTooCloseRule) {
  // Kinect-like: 640 beams over 70°, range_min 0.5 m. Inner 45° considered.
  RangeScan scan;
  scan.angle_increment = 70.0 * kDeg / 639.0;
  scan.angle_min = -35.0 * kDeg;
  scan.range_min = 0.5;
  scan.range_max = 8.0;
  scan.ranges.assign(640, 3.0f);
  scan.ranges[0] = 1.0f;  // at -35°, outside the inner part: a wall to the side, not ahead
  FrontalSectorConfig config;
  config.too_close_min_count = 20;
  EXPECT_FLOAT_EQ(DistanceToClosestObstacleAhead(scan, config).distance, 3.0f);

  for (int i = 300; i < 310; ++i) scan.ranges[i] = 0.2f;  // 10 noisy near readings: filtered out
  FrontalSectorResult result = DistanceToClosestObstacleAhead(scan, config);
  EXPECT_FALSE(result.too_close);
  EXPECT_FLOAT_EQ(result.distance, 3.0f);

  for (int i = 300; i < 340; ++i) scan.ranges[i] = 0.2f;  // 40: something fills the blind zone
  result = DistanceToClosestObstacleAhead(scan, config);
  EXPECT_TRUE(result.too_close);
  EXPECT_FLOAT_EQ(result.distance, 0.0f);
}

TEST(FrontalSector, ReversedScanDirection) {
  RangeScan scan = FullTurnScan(5.0f);
  scan.angle_min = M_PI;
  scan.angle_increment = -kDeg;  // some drivers scan clockwise
  scan.ranges[180] = 0.9f;       // angle 0
  EXPECT_FLOAT_EQ(DistanceToClosestObstacleAhead(scan, FrontalSectorConfig()).distance, 0.9f);
}

TEST(FrontalSector, ValidateRejectsMalformedScans) {
  RangeScan scan = FullTurnScan(1.0f);
  EXPECT_TRUE(ValidateScan(scan).empty());
  RangeScan bad = scan;
  bad.angle_increment = 0.0;
  EXPECT_FALSE(ValidateScan(bad).empty());
  bad = scan;
  bad.angle_min = std::nan("");
  EXPECT_FALSE(ValidateScan(bad).empty());
  bad = scan;
  bad.range_max = bad.range_min;
  EXPECT_FALSE(ValidateScan(bad).empty());
  bad = scan;
  bad.ranges.clear();
  EXPECT_FALSE(ValidateScan(bad).empty());
  bad = scan;
  bad.ranges.resize(1000);
  EXPECT_FALSE(ValidateScan(bad).empty());
}

TEST(FrontalSector, NormalizeAngle) {
  EXPECT_NEAR(NormalizeAngle(3.0 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-0.5), -0.5, 1e-12);
  EXPECT_NEAR(NormalizeAngle(2.0 * M_PI + 0.25), 0.25, 1e-12);
}

}  // namespace
}  // namespace iana_collision_detector

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
