#include "iana_move_base/costmap/inflation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace iana_move_base {
namespace {

TEST(InflatedCost, FollowsCostmap2dLaw) {
  InflationConfig c;
  c.inscribed_radius = 0.20;
  c.inflation_radius = 0.55;
  c.cost_scaling_factor = 5.0;
  EXPECT_EQ(InflatedCost(0.0, c), kLethal);
  EXPECT_EQ(InflatedCost(0.05, c), kInscribed);
  EXPECT_EQ(InflatedCost(0.20, c), kInscribed);
  EXPECT_EQ(InflatedCost(0.25, c), static_cast<uint8_t>(252.0 * std::exp(-5.0 * 0.05)));  // 196
  EXPECT_EQ(InflatedCost(0.50, c), static_cast<uint8_t>(252.0 * std::exp(-5.0 * 0.30)));  // 56
  EXPECT_EQ(InflatedCost(0.56, c), kFree);
  // Monotone non-increasing with distance.
  for (double d = 0.0; d < 0.7; d += 0.01) EXPECT_GE(InflatedCost(d, c), InflatedCost(d + 0.01, c));
}

TEST(InflatedCost, ThesisValuesLeaveAlmostNoGradient) {
  // Thesis: inflation_radius 0.25, cost_scaling_factor 10, turtlebot robot_radius 0.20. Only 5 cm outside
  // the inscribed zone carry any cost, so a cost-aware planner has nothing to keep it off walls.
  InflationConfig thesis;
  thesis.inscribed_radius = 0.20;
  thesis.inflation_radius = 0.25;
  thesis.cost_scaling_factor = 10.0;
  EXPECT_EQ(InflatedCost(0.30, thesis), kFree);
  InflationConfig iana;  // defaults
  EXPECT_GT(InflatedCost(0.30, iana), 100);
  EXPECT_GT(InflatedCost(0.45, iana), 50);
}

CostGrid RandomGrid(std::mt19937* rng, int w, int h, double p_lethal) {
  CostGrid grid;
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = 0.05;
  grid.Reset(g, kFree);
  std::bernoulli_distribution lethal(p_lethal);
  for (auto& c : grid.cost) c = lethal(*rng) ? kLethal : kFree;
  return grid;
}

TEST(DistanceToLethal, MatchesBruteForce) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 5 + trial % 17, h = 3 + (trial * 7) % 19;
    const CostGrid grid = RandomGrid(&rng, w, h, trial % 3 == 0 ? 0.01 : 0.1);
    const std::vector<float> d = DistanceToLethal(grid);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        double best = std::numeric_limits<double>::infinity();
        for (int oy = 0; oy < h; ++oy)
          for (int ox = 0; ox < w; ++ox)
            if (grid.At(ox, oy) == kLethal) best = std::min(best, std::hypot(ox - x, oy - y) * 0.05);
        if (std::isinf(best)) {
          EXPECT_TRUE(std::isinf(d[y * w + x]));
        } else {
          EXPECT_NEAR(d[y * w + x], best, 1e-5) << "cell " << x << "," << y << " trial " << trial;
        }
      }
    }
  }
}

TEST(Inflate, CostsAroundASingleObstacle) {
  CostGrid grid;
  GridGeometry g;
  g.width = 41;
  g.height = 41;
  g.resolution = 0.05;
  grid.Reset(g, kFree);
  grid.cost[g.Index(20, 20)] = kLethal;
  grid.cost[g.Index(0, 0)] = kUnknown;     // far away: stays unknown
  grid.cost[g.Index(22, 20)] = kUnknown;   // 0.10 m away: inside the inscribed radius -> 253
  InflationConfig c;
  Inflate(c, &grid);
  EXPECT_EQ(grid.At(20, 20), kLethal);
  EXPECT_EQ(grid.At(24, 20), kInscribed);  // 0.20 m
  EXPECT_EQ(grid.At(25, 20), InflatedCost(0.25, c));
  EXPECT_EQ(grid.At(20, 30), InflatedCost(0.50, c));
  EXPECT_EQ(grid.At(20, 32), kFree);       // 0.60 m > inflation radius
  EXPECT_EQ(grid.At(0, 0), kUnknown);
  EXPECT_EQ(grid.At(22, 20), kInscribed);
  // Diagonal distance is Euclidean, not Manhattan: (23, 23) is 0.212 m away.
  EXPECT_EQ(grid.At(23, 23), InflatedCost(std::hypot(3, 3) * 0.05, c));
}

}  // namespace
}  // namespace iana_move_base
