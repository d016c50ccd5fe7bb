// Test and benchmark support (no gtest): a 4 m x 4 m local costmap scene and a closed loop of DWA on it.
#ifndef IANA_MOVE_BASE_TEST_DWA_SCENE_H_
#define IANA_MOVE_BASE_TEST_DWA_SCENE_H_

#include <cmath>
#include <vector>

#include "iana_move_base/costmap/inflation.h"
#include "iana_move_base/planning/dwa_planner.h"

namespace iana_move_base {
namespace test_support {

// A 4 m x 4 m local costmap centred on the origin with point obstacles, inflated with the defaults.
struct Scene {
  CostGrid grid;
  std::vector<Point2> obstacles;
  InflationConfig inflation;

  Scene() {
    GridGeometry g;
    g.width = g.height = 80;
    g.resolution = 0.05;
    g.origin_x = g.origin_y = -2.0;
    grid.Reset(g, kFree);
  }
  void Add(double x, double y) {
    int mx, my;
    if (!grid.geometry.WorldToMap(x, y, &mx, &my)) return;
    grid.cost[grid.geometry.Index(mx, my)] = kLethal;
    double cx, cy;
    grid.geometry.MapToWorld(mx, my, &cx, &cy);
    obstacles.push_back({cx, cy});
  }
  void Finish() { Inflate(inflation, &grid); }
  // Geometric check, independent of the cost grid: the Kobuki disc (radius 0.18 m) contains no obstacle
  // point (scan end points land on cell centres).
  bool Touches(const Pose2& p) const {
    for (const Point2& o : obstacles) {
      if (std::hypot(p.x - o.x, p.y - o.y) < 0.18) return true;
    }
    return false;
  }
};

inline std::vector<Point2> StraightPlan(Point2 a, Point2 b) {
  std::vector<Point2> plan;
  const int n = 40;
  for (int i = 0; i <= n; ++i) plan.push_back({a.x + (b.x - a.x) * i / n, a.y + (b.y - a.y) * i / n});
  return plan;
}

struct DriveRun {
  Pose2 pose;
  bool touched = false;
  int cycles = 0;
};
inline DriveRun Drive(const Scene& scene, DwaPlanner* dwa, Pose2 pose, const std::vector<Point2>& plan, double goal_yaw,
                      int max_cycles) {
  DriveRun run;
  Velocity current;
  const double dt = dwa->config().control_period;
  for (run.cycles = 0; run.cycles < max_cycles; ++run.cycles) {
    const DwaResult r = dwa->ComputeVelocity(scene.grid, pose, current, plan, goal_yaw);
    if (r.goal_reached) break;
    current = r.ok ? r.cmd : Velocity();
    for (int k = 0; k < 10; ++k) {
      pose.x += current.v * dt / 10 * std::cos(pose.yaw);
      pose.y += current.v * dt / 10 * std::sin(pose.yaw);
      pose.yaw += current.w * dt / 10;
      run.touched = run.touched || scene.Touches(pose);
    }
  }
  run.pose = pose;
  return run;
}

}  // namespace test_support
}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_TEST_DWA_SCENE_H_
