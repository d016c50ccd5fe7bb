#include "iana_slam_cpp/slam/map_io.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <string>

namespace iana_slam_cpp {
namespace slam {
namespace {

std::string TempPrefix(const std::string& name) {
  char tmpl[] = "/tmp/iana_slam_map_test_XXXXXX";
  const char* dir = mkdtemp(tmpl);
  return std::string(dir) + "/" + name;
}

TEST(MapIoTest, SaveLoadRoundTripsExactly) {
  OccupancyMap map;
  map.resolution = 0.05;
  map.origin_x = -12.35;
  map.origin_y = 7.1;
  map.origin_yaw = 0.0;
  map.width = 73;
  map.height = 41;
  std::mt19937 rng(7);
  const int8_t values[3] = {-1, 0, 100};
  for (int i = 0; i < map.width * map.height; ++i) map.data.push_back(values[rng() % 3]);
  const std::string prefix = TempPrefix("map");
  std::string error;
  ASSERT_TRUE(SaveMap(map, prefix, &error)) << error;
  OccupancyMap loaded;
  ASSERT_TRUE(LoadMap(prefix + ".yaml", &loaded, &error)) << error;
  EXPECT_EQ(loaded.width, map.width);
  EXPECT_EQ(loaded.height, map.height);
  EXPECT_DOUBLE_EQ(loaded.resolution, map.resolution);
  EXPECT_DOUBLE_EQ(loaded.origin_x, map.origin_x);
  EXPECT_DOUBLE_EQ(loaded.origin_y, map.origin_y);
  EXPECT_EQ(loaded.data, map.data);
  // A second save of the loaded map gives the same bytes (nothing drifts on reload).
  const std::string prefix2 = TempPrefix("map");
  ASSERT_TRUE(SaveMap(loaded, prefix2, &error)) << error;
  std::ifstream a(prefix + ".pgm", std::ios::binary), b(prefix2 + ".pgm", std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
}

TEST(MapIoTest, ImageTopRowIsHighestY) {
  OccupancyMap map;
  map.width = 2;
  map.height = 2;
  map.data = {100, 0, -1, -1};  // row 0 (lowest y): occupied, free
  const std::string prefix = TempPrefix("orient");
  std::string error;
  ASSERT_TRUE(SaveMap(map, prefix, &error)) << error;
  std::ifstream f(prefix + ".pgm", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(f)), {});
  ASSERT_GE(bytes.size(), 4u);
  const std::string pixels = bytes.substr(bytes.size() - 4);
  EXPECT_EQ(static_cast<unsigned char>(pixels[0]), 205);
  EXPECT_EQ(static_cast<unsigned char>(pixels[2]), 0);
  EXPECT_EQ(static_cast<unsigned char>(pixels[3]), 254);
}

TEST(MapIoTest, CorruptFilesFailWithMessage) {
  const std::string prefix = TempPrefix("bad");
  std::string error;
  OccupancyMap map;
  EXPECT_FALSE(LoadMap(prefix + "_missing.yaml", &map, &error));
  EXPECT_NE(error.find("cannot open"), std::string::npos);
  {
    std::ofstream y(prefix + ".yaml");
    y << "image: bad.pgm\nresolution: abc\norigin: [0, 0, 0]\n";
  }
  EXPECT_FALSE(LoadMap(prefix + ".yaml", &map, &error));
  {
    std::ofstream y(prefix + ".yaml");
    y << "image: bad.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
    std::ofstream p(prefix + ".pgm", std::ios::binary);
    p << "P5\n10 10\n255\nshort";
  }
  EXPECT_FALSE(LoadMap(prefix + ".yaml", &map, &error));
  EXPECT_NE(error.find("truncated"), std::string::npos);
  OccupancyMap empty;
  EXPECT_FALSE(SaveMap(empty, prefix + "_empty", &error));
}

}  // namespace
}  // namespace slam
}  // namespace iana_slam_cpp
