#include "iana_slam_cpp/io/carmen_log.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace iana_slam_cpp {
namespace io {
namespace {

TEST(CarmenLogTest, FlaserUsesFrontLaserOffsetParamAndKeepsTimestampVerbatim) {
  CarmenParser parser;
  LaserRecord r;
  EXPECT_FALSE(parser.ParseLine("PARAM robot_frontlaser_offset -0.04 1071078718.462495 merci 1071078718.462494", &r));
  ASSERT_TRUE(parser.ParseLine(
      "FLASER 4 1.0 2.0 81.91 nan -2.994295 8.292039 -3.120965 -3.034287 8.291214 -3.120965 1211.520329 magnum 0.015885",
      &r));
  EXPECT_EQ(r.ipc_timestamp, "1211.520329");
  EXPECT_DOUBLE_EQ(r.time, 1211.520329);
  ASSERT_EQ(r.scan.ranges.size(), 4u);
  EXPECT_FLOAT_EQ(r.scan.ranges[1], 2.0f);
  EXPECT_TRUE(std::isnan(r.scan.ranges[3]));
  EXPECT_DOUBLE_EQ(r.scan.angle_min, -M_PI / 2);
  EXPECT_DOUBLE_EQ(r.scan.angle_increment, M_PI / 4);
  EXPECT_DOUBLE_EQ(r.odom.x, -3.034287);
  EXPECT_DOUBLE_EQ(r.laser_offset.x, -0.04);
  EXPECT_DOUBLE_EQ(r.laser_offset.y, 0.0);
}

TEST(CarmenLogTest, FlaserBeamGeometry) {
  CarmenParser parser;
  LaserRecord r;
  std::string line = "FLASER 181";
  for (int i = 0; i < 181; ++i) line += " 1.0";
  line += " 0 0 0 0 0 0 5.0 host 5.0";
  ASSERT_TRUE(parser.ParseLine(line, &r));
  EXPECT_NEAR(r.scan.angle_min + 180 * r.scan.angle_increment, M_PI / 2, 1e-12);
  line = "FLASER 180";
  for (int i = 0; i < 180; ++i) line += " 1.0";
  line += " 0 0 0 0 0 0 5.0 host 5.0";
  ASSERT_TRUE(parser.ParseLine(line, &r));
  EXPECT_NEAR(r.scan.angle_increment, M_PI / 180, 1e-12);
}

TEST(CarmenLogTest, WithoutParamTheOffsetComesFromThePoseTriples) {
  CarmenParser parser;
  LaserRecord r;
  ASSERT_TRUE(parser.ParseLine("FLASER 2 1.0 1.0 1.1 2.0 0.0 1.0 2.0 0.0 7.5 h 7.5", &r));
  EXPECT_NEAR(r.laser_offset.x, 0.1, 1e-12);
  EXPECT_NEAR(r.laser_offset.y, 0.0, 1e-12);
}

TEST(CarmenLogTest, RobotLaser1) {
  CarmenParser parser;
  LaserRecord r;
  ASSERT_TRUE(parser.ParseLine(
      "ROBOTLASER1 0 -1.570796 3.141593 0.017453 81.9 0.01 0 3 1.0 2.0 3.0 0 "
      "1.22 0.0 0.0 1.0 0.0 0.0 0.1 0.0 0.5 0.2 0.3 1234.5678 host 0.5",
      &r));
  EXPECT_EQ(r.ipc_timestamp, "1234.5678");
  EXPECT_DOUBLE_EQ(r.scan.angle_min, -1.570796);
  EXPECT_DOUBLE_EQ(r.scan.angle_increment, 0.017453);
  EXPECT_DOUBLE_EQ(r.scan.range_max, 81.9);
  EXPECT_NEAR(r.laser_offset.x, 0.22, 1e-12);
  EXPECT_DOUBLE_EQ(r.odom.x, 1.0);
}

TEST(CarmenLogTest, MalformedLinesAreCountedAndSkipped) {
  CarmenParser parser;
  LaserRecord r;
  EXPECT_FALSE(parser.ParseLine("FLASER 5 1 2 3", &r));
  EXPECT_FALSE(parser.ParseLine("FLASER 2 1.0 x 0 0 0 0 0 0 1 h 1", &r));
  EXPECT_FALSE(parser.ParseLine("ODOM 1 2", &r));
  EXPECT_FALSE(parser.ParseLine("# comment", &r));
  EXPECT_FALSE(parser.ParseLine("SYNC foo", &r));
  EXPECT_EQ(parser.stats().malformed, 3u);
  EXPECT_EQ(parser.stats().lasers, 0u);
}

TEST(CarmenLogTest, ReadsGzipAndPlainFilesAlike) {
  const std::string content =
      "PARAM robot_frontlaser_offset 0.1 1 h 1\n"
      "ODOM 0 0 0 0 0 0 1.0 h 1.0\n"
      "FLASER 2 1.0 1.0 0 0 0 0 0 0 1.000001 h 1.0\n"
      "FLASER 2 1.0 1.0 0 0 0 0.5 0 0 2.000002 h 2.0\n";
  char tmpl[] = "/tmp/iana_carmen_test_XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  const std::string plain = dir + "/log.clf", gz = dir + "/log.clf.gz";
  FILE* f = std::fopen(plain.c_str(), "w");
  std::fputs(content.c_str(), f);
  std::fclose(f);
  gzFile g = gzopen(gz.c_str(), "wb");
  gzputs(g, content.c_str());
  gzclose(g);
  for (const std::string& path : {plain, gz}) {
    std::vector<LaserRecord> records;
    CarmenLogStats stats;
    std::string error;
    ASSERT_TRUE(ReadCarmenLog(path, [&](const LaserRecord& rec) { records.push_back(rec); }, &stats, &error)) << error;
    ASSERT_EQ(records.size(), 2u) << path;
    EXPECT_EQ(records[1].ipc_timestamp, "2.000002");
    EXPECT_DOUBLE_EQ(records[1].odom.x, 0.5);
    EXPECT_DOUBLE_EQ(records[1].laser_offset.x, 0.1);
    EXPECT_EQ(stats.odometry, 1u);
  }
  std::string error;
  EXPECT_FALSE(ReadCarmenLog(dir + "/missing.clf", [](const LaserRecord&) {}, nullptr, &error));
}

}  // namespace
}  // namespace io
}  // namespace iana_slam_cpp
