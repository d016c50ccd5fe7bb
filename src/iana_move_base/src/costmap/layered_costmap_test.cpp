#include "iana_move_base/costmap/layered_costmap.h"
#include "iana_move_base/costmap/map_check.h"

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

TEST(LayeredCostmap, PriorKeepsMapWallsTheLidarDoesNotSee) {
  // The imvs_office door jamb: a wall end the lidar sees edge-on from the doorway, so no echo marks it and the
  // clearing rays along the wall's line erase it from the scan-only local costmap (a contact in the benchmark).
  CostmapConfig global_config;
  LayeredCostmap global(global_config);
  std::vector<int8_t> occ(200 * 200, 0);
  for (int x = 120; x < 200; ++x) occ[100 * 200 + x] = 100;  // wall along y = 5.0 from x = 6.0 on (map frame)
  global.SetStaticMap(Geometry(200, 200), occ);

  CostmapConfig local_config;
  local_config.use_static_map = false;
  local_config.track_unknown_space = false;
  LayeredCostmap local(local_config);
  local.Resize(Geometry(80, 80, -2.0, -2.0));
  // map -> odom: odom = R(yaw) map + t, with a yaw that is not a multiple of 90 degrees.
  const double yaw = 0.3, tx = -4.0, ty = -5.5;
  auto to_odom = [&](double x, double y, double* ox, double* oy) {
    *ox = std::cos(yaw) * x - std::sin(yaw) * y + tx;
    *oy = std::sin(yaw) * x + std::cos(yaw) * y + ty;
  };
  double rx, ry;
  to_odom(5.85, 4.9, &rx, &ry);  // the robot in the doorway next to the wall's end
  local.Recentre(rx, ry);
  // Clearing beams from the robot along and across the wall, no echo anywhere.
  ScanInFrame scan;
  scan.origin_x = rx;
  scan.origin_y = ry;
  for (int k = 0; k < 360; ++k) {
    scan.end_x.push_back(rx + 3.0 * std::cos(k * M_PI / 180.0));
    scan.end_y.push_back(ry + 3.0 * std::sin(k * M_PI / 180.0));
    scan.hit.push_back(false);
  }
  local.AddScan(scan);
  local.Update();
  double wx, wy;
  to_odom(6.5, 5.0, &wx, &wy);
  int mx, my;
  ASSERT_TRUE(local.geometry().WorldToMap(wx, wy, &mx, &my));
  EXPECT_LT(local.costs().At(mx, my), kInscribed);  // without the prior the wall is gone

  local.SetPrior(global, tx, ty, yaw, rx, ry, 0.18);
  local.Update();
  // Every wall cell inside the window is lethal in the local costmap, along the whole (rotated) wall.
  int checked = 0;
  for (double x = 6.0; x <= 7.5; x += 0.025) {
    to_odom(x, 5.025, &wx, &wy);
    if (!local.geometry().WorldToMap(wx, wy, &mx, &my)) continue;
    if (std::hypot(wx - rx, wy - ry) < 0.18) continue;
    EXPECT_GE(local.costs().At(mx, my), kInscribed) << "x " << x;
    ++checked;
  }
  EXPECT_GT(checked, 40);
  // The robot's own cell stays free, and far from the wall nothing is added.
  ASSERT_TRUE(local.geometry().WorldToMap(rx, ry, &mx, &my));
  EXPECT_LT(local.costs().At(mx, my), kLethal);
  to_odom(5.0, 4.0, &wx, &wy);
  ASSERT_TRUE(local.geometry().WorldToMap(wx, wy, &mx, &my));
  EXPECT_EQ(local.costs().At(mx, my), kFree);
  // Moving the window forgets the prior until it is set again for the new window.
  local.Recentre(rx + 1.0, ry);
  local.Update();
  to_odom(6.5, 5.0, &wx, &wy);
  ASSERT_TRUE(local.geometry().WorldToMap(wx, wy, &mx, &my));
  EXPECT_LT(local.costs().At(mx, my), kInscribed);
}

TEST(LayeredCostmap, ObservedMarksWhatScansAndThePriorHaveSeen) {
  CostmapConfig config;
  config.use_static_map = false;
  config.track_unknown_space = false;
  LayeredCostmap local(config);
  local.Resize(Geometry(80, 80, -2.0, -2.0));
  ScanInFrame scan;
  scan.end_x = {1.0};
  scan.end_y = {0.0};
  scan.hit = {true};
  local.AddScan(scan);
  local.Update();
  const GridGeometry& g = local.geometry();
  int mx, my;
  ASSERT_TRUE(g.WorldToMap(0.5, 0.0, &mx, &my));
  EXPECT_EQ(local.observed()[g.Index(mx, my)], 1);  // cleared by the beam
  ASSERT_TRUE(g.WorldToMap(1.0, 0.0, &mx, &my));
  EXPECT_EQ(local.observed()[g.Index(mx, my)], 1);  // the echo
  ASSERT_TRUE(g.WorldToMap(-1.0, 0.0, &mx, &my));
  EXPECT_EQ(local.observed()[g.Index(mx, my)], 0);  // never seen, although its cost says free
  EXPECT_EQ(local.costs().At(mx, my), kFree);
  EXPECT_TRUE(local.observed().size() == g.Size());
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

TEST(LayeredCostmap, ABumperContactSurvivesBeamsAndRecoveriesUntilItExpires) {
  CostmapConfig config;
  config.track_unknown_space = false;
  LayeredCostmap costmap(config);
  costmap.Resize(Geometry(80, 80));
  costmap.AddContact(1.5, 2.0, 10.0);  // glass felt by the bumper, invisible to the lidar
  costmap.Update();
  int mx, my;
  costmap.geometry().WorldToMap(1.5, 2.0, &mx, &my);
  EXPECT_EQ(costmap.costs().At(mx, my), kLethal);
  EXPECT_EQ(costmap.observed()[costmap.geometry().Index(mx, my)], 1);
  // A beam without an echo passes through the glass: it must not clear what the bumper felt.
  costmap.AddScan(OneBeam(0.5, 2.0, 3.4, 2.0, false));
  // move_base's aggressive clearing forgets all sensed obstacles, but not the contact.
  costmap.ClearObstaclesOutside(0.0, 0.0, 0.0);
  costmap.Update();
  EXPECT_EQ(costmap.costs().At(mx, my), kLethal);
  // A rolling window moved by whole cells keeps the contact at the same world position.
  costmap.Recentre(2.3, 2.2);
  costmap.Update();
  costmap.geometry().WorldToMap(1.5, 2.0, &mx, &my);
  EXPECT_EQ(costmap.costs().At(mx, my), kLethal);
  EXPECT_FALSE(costmap.ForgetContactsBefore(10.0));
  EXPECT_TRUE(costmap.ForgetContactsBefore(10.5));
  costmap.Update();
  EXPECT_LT(costmap.costs().At(mx, my), kInscribed);
  costmap.AddContact(1.5, 2.0, 20.0);
  costmap.AddContact(std::nan(""), 2.0, 20.0);  // ignored
  EXPECT_EQ(costmap.contact_count(), 1u);
  costmap.ClearContacts();
  costmap.Update();
  EXPECT_LT(costmap.costs().At(mx, my), kInscribed);
}

TEST(CheckMapInfo, ARotatedOriginIsRefusedWithTheReason) {
  EXPECT_EQ(CheckMapInfo(100, 50, 0.05, 5000, 0.0), "");
  EXPECT_EQ(CheckMapInfo(100, 50, 0.05, 5000, 2.0 * M_PI), "");  // a full turn is no rotation
  const std::string rotated = CheckMapInfo(100, 50, 0.05, 5000, 0.5);
  EXPECT_NE(rotated.find("rotated by 0.5 rad"), std::string::npos) << rotated;
  EXPECT_NE(rotated.find("not supported"), std::string::npos) << rotated;
  EXPECT_NE(CheckMapInfo(100, 50, 0.05, 5000, -M_PI / 2).find("rotated"), std::string::npos);
  EXPECT_NE(CheckMapInfo(100, 50, 0.05, 5000, std::nan("")), "");
}

TEST(CheckMapInfo, MalformedMapsAreRefused) {
  EXPECT_NE(CheckMapInfo(0, 50, 0.05, 0, 0.0).find("malformed"), std::string::npos);
  EXPECT_NE(CheckMapInfo(100, 50, 0.0, 5000, 0.0).find("malformed"), std::string::npos);
  EXPECT_NE(CheckMapInfo(100, 50, std::nan(""), 5000, 0.0).find("malformed"), std::string::npos);
  EXPECT_NE(CheckMapInfo(100, 50, 0.05, 4999, 0.0).find("malformed"), std::string::npos);
}

}  // namespace
}  // namespace iana_move_base
