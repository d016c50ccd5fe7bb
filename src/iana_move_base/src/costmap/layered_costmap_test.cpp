#include "iana_move_base/costmap/layered_costmap.h"

#include <gtest/gtest.h>

#include <cmath>

namespace iana_move_base {
namespace {

GridGeometry Geometry(int w, int h, double ox = 0.0, double oy = 0.0) {
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = 0.05;
  g.origin_x = ox;
  g.origin_y = oy;
  return g;
}

ScanInFrame OneBeam(double ox, double oy, double ex, double ey, bool hit) {
  ScanInFrame s;
  s.origin_x = ox;
  s.origin_y = oy;
  s.end_x = {ex};
  s.end_y = {ey};
  s.hit = {hit};
  return s;
}

TEST(LayeredCostmap, StaticMapThresholdsAndUnknown) {
  CostmapConfig config;
  LayeredCostmap costmap(config);
  std::vector<int8_t> occ(100 * 100, 0);
  occ[50 * 100 + 50] = 100;
  occ[10 * 100 + 10] = -1;
  occ[80 * 100 + 80] = 40;  // below lethal_threshold 65: free
  costmap.SetStaticMap(Geometry(100, 100), occ);
  costmap.Update();
  EXPECT_EQ(costmap.costs().At(50, 50), kLethal);
  EXPECT_EQ(costmap.costs().At(10, 10), kUnknown);
  EXPECT_EQ(costmap.costs().At(80, 80), kFree);
  EXPECT_EQ(costmap.costs().At(53, 50), kInscribed);
}

TEST(LayeredCostmap, RayTracingClearsAPersonWhoWalkedAway) {
  CostmapConfig config;
  config.track_unknown_space = false;
  LayeredCostmap costmap(config);
  costmap.Resize(Geometry(80, 80));
  costmap.AddScan(OneBeam(0.5, 2.0, 1.5, 2.0, true));  // person at 1 m
  costmap.Update();
  int mx, my;
  costmap.geometry().WorldToMap(1.5, 2.0, &mx, &my);
  EXPECT_EQ(costmap.costs().At(mx, my), kLethal);
  costmap.AddScan(OneBeam(0.5, 2.0, 3.2, 2.0, true));  // the beam now reaches the wall behind
  costmap.Update();
  EXPECT_LT(costmap.costs().At(mx, my), kInscribed);
  costmap.geometry().WorldToMap(3.2, 2.0, &mx, &my);
  EXPECT_NE(costmap.costs().At(mx, my), kLethal) << "3.2 m hit is beyond obstacle_range 2.5 m";
}

TEST(LayeredCostmap, NoEchoClearsWhenInfIsValid) {
  CostmapConfig config;
  config.track_unknown_space = false;
  LayeredCostmap costmap(config);
  costmap.Resize(Geometry(80, 80));
  costmap.AddScan(OneBeam(0.5, 2.0, 2.0, 2.0, true));
  costmap.AddScan(OneBeam(0.5, 2.0, 20.0, 2.0, false));
  costmap.Update();
  int mx, my;
  costmap.geometry().WorldToMap(2.0, 2.0, &mx, &my);
  EXPECT_EQ(costmap.costs().At(mx, my), kFree);
}

TEST(LayeredCostmap, ScansNeverClearStaticWallsButRevealUnknown) {
  CostmapConfig config;
  LayeredCostmap costmap(config);
  std::vector<int8_t> occ(100 * 100, -1);
  occ[40 * 100 + 60] = 100;  // wall cell at x = 3.0..3.05, y = 2.0
  costmap.SetStaticMap(Geometry(100, 100), occ);
  costmap.AddScan(OneBeam(1.0, 2.02, 4.0, 2.02, false));  // no echo: would clear straight through the wall
  costmap.Update();
  EXPECT_EQ(costmap.costs().At(60, 40), kLethal);
  EXPECT_EQ(costmap.costs().At(30, 40), kFree);   // seen free now
  EXPECT_EQ(costmap.costs().At(30, 60), kUnknown);  // never seen
}

TEST(LayeredCostmap, ClearObstaclesOutsideKeepsTheSquareAroundTheRobot) {
  CostmapConfig config;
  config.track_unknown_space = false;
  LayeredCostmap costmap(config);
  costmap.Resize(Geometry(100, 100));
  costmap.AddScan(OneBeam(2.5, 2.5, 3.0, 2.5, true));  // 0.5 m from the robot
  costmap.AddScan(OneBeam(2.5, 2.5, 2.5, 4.5, true));  // 2.0 m from the robot, another direction
  costmap.ClearObstaclesOutside(2.5, 2.5, 3.0);        // keeps |dx|,|dy| <= 1.5 m
  costmap.Update();
  int mx, my;
  costmap.geometry().WorldToMap(3.0, 2.5, &mx, &my);
  EXPECT_EQ(costmap.costs().At(mx, my), kLethal);
  costmap.geometry().WorldToMap(2.5, 4.5, &mx, &my);
  EXPECT_EQ(costmap.costs().At(mx, my), kFree);
  costmap.ClearObstaclesOutside(2.5, 2.5, 0.0);  // everything
  costmap.Update();
  costmap.geometry().WorldToMap(3.0, 2.5, &mx, &my);
  EXPECT_EQ(costmap.costs().At(mx, my), kFree);
}

TEST(LayeredCostmap, RecentreKeepsObstaclesInPlace) {
  CostmapConfig config;
  config.track_unknown_space = false;
  LayeredCostmap costmap(config);
  costmap.Resize(Geometry(80, 80, -2.0, -2.0));
  costmap.AddScan(OneBeam(0.0, 0.0, 1.0, 0.5, true));
  costmap.Recentre(1.03, 0.0);
  costmap.Update();
  EXPECT_NEAR(costmap.geometry().origin_x, -1.0, 0.051);
  int mx, my;
  ASSERT_TRUE(costmap.geometry().WorldToMap(1.0, 0.5, &mx, &my));
  EXPECT_EQ(costmap.costs().At(mx, my), kLethal);
  // Exactly one lethal cell survived the shift.
  int lethal = 0;
  for (uint8_t c : costmap.costs().cost) lethal += c == kLethal;
  EXPECT_EQ(lethal, 1);
}

TEST(LayeredCostmap, OccupancyConversion) {
  const std::vector<int8_t> o = ToOccupancy({0, 1, 128, 252, 253, 254, 255});
  EXPECT_EQ(o[0], 0);
  EXPECT_EQ(o[1], 1);
  EXPECT_GT(o[2], 1);
  EXPECT_LT(o[2], 98);
  EXPECT_EQ(o[3], 98);
  EXPECT_EQ(o[4], 99);
  EXPECT_EQ(o[5], 100);
  EXPECT_EQ(o[6], -1);
}

}  // namespace
}  // namespace iana_move_base
