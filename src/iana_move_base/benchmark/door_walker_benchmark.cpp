#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "iana_move_base/costmap/inflation.h"
#include "iana_move_base/planning/dwa_planner.h"
#include "iana_move_base/planning/moving_obstacles.h"
#include "../test/closed_loop.h"

namespace iana_move_base {
namespace {

using test_support::Circle;
using test_support::Grid5cm;
using test_support::Scan;
using test_support::Segment;
using test_support::StepBesideAWalker;

// imvs_office session 7 (36fe043): 6 of 12 contacts were at the corridor's 1 m doors through which a walker paces
// (Kofi Annan, north door; Amelie Mauresmo, south door) while the robot went through the same door. In a door there is
// no room to step out of his lane. Closed loop: corridor y in [-1.25, 1.25], its north wall with a 1 m door at
// x in [-0.5, 0.5] into a room up to y = 4.5; the walker paces x = 0 between (0, -0.4) and (0, 3.5) at 0.8 m/s with
// 3 s pauses, starting at phase `phase` [s]; the robot goes from (-2.5, -0.6) to (0.8, 3.2) in the room. Returns the
// smallest gap [m] and whether it arrived within 40 s.
struct DoorRun {
  double min_gap = std::numeric_limits<double>::infinity();
  bool arrived = false;
};

Point2 Pacer(double t) {
  const double y0 = -0.4, y1 = 3.5, v = 0.8, pause = 3.0, walk = (y1 - y0) / v, cycle = 2 * (walk + pause);
  double u = std::fmod(t, cycle);
  if (u < pause) return {0.0, y0};
  u -= pause;
  if (u < walk) return {0.0, y0 + v * u};
  u -= walk;
  if (u < pause) return {0.0, y1};
  u -= pause;
  return {0.0, y1 - v * u};
}

DoorRun RunDoor(double phase) {
  const double kRobot = 0.18, kPerson = 0.22;
  const GridGeometry g = Grid5cm(-4.0, -1.5, 120, 130);
  const std::vector<Segment> walls = {{-9.0, -1.25, 9.0, -1.25}, {-9.0, 1.25, -0.5, 1.25}, {0.5, 1.25, 9.0, 1.25},
                                      {-3.0, 1.25, -3.0, 4.5},   {3.0, 1.25, 3.0, 4.5},   {-3.0, 4.5, 3.0, 4.5}};
  std::vector<Point2> plan;
  for (double x = -2.5; x < 0.0; x += 0.1) plan.push_back({x, -0.6 + 0.6 * (x + 2.5) / 2.5});
  for (double y = 0.0; y <= 2.5; y += 0.1) plan.push_back({0.0, y});
  for (double f = 0.1; f <= 1.0; f += 0.1) plan.push_back({0.8 * f, 2.5 + 0.7 * f});
  DwaPlanner dwa{DwaConfig()};
  MovingObstacleTracker tracker;
  Pose2 robot{-2.5, -0.6, 0.0};
  Velocity vel;
  DoorRun run;
  for (int k = 0; k < 400; ++k) {
    const double t = 0.1 * k;
    const Point2 pp = Pacer(phase + t);
    std::vector<Point2> scan = Scan({robot.x, robot.y}, {{pp.x, pp.y, kPerson}}, walls);
    CostGrid grid;
    grid.Reset(g, kFree);
    for (const Segment& w : walls) {
      const int n = static_cast<int>(std::ceil(std::hypot(w.x1 - w.x0, w.y1 - w.y0) / 0.02));
      for (int i = 0; i <= n; ++i) {
        int mx, my;
        if (g.WorldToMap(w.x0 + (w.x1 - w.x0) * i / n, w.y0 + (w.y1 - w.y0) * i / n, &mx, &my)) grid.cost[g.Index(mx, my)] = kLethal;
      }
    }
    for (const Point2& p : scan) {
      int mx, my;
      if (std::isfinite(p.x) && g.WorldToMap(p.x, p.y, &mx, &my)) grid.cost[g.Index(mx, my)] = kLethal;
    }
    Inflate(InflationConfig(), &grid);
    tracker.Update(t, {robot.x, robot.y}, scan);
    dwa.SetMovers(tracker.Movers());
    const DwaResult r = dwa.ComputeVelocity(grid, robot, vel, plan, M_PI / 2);
    if (r.goal_reached) {
      run.arrived = true;
      break;
    }
    vel = r.ok ? r.cmd : Velocity();
    const auto walker = [phase](double tt) { return Pacer(phase + tt); };
    run.min_gap = std::min(run.min_gap, StepBesideAWalker(&robot, vel, t, walker, kRobot, kPerson));
  }
  return run;
}

// Was the disabled gtest DISABLED_ThroughADoorAWalkerPacesTheRobotIsNotWalkedInto (on d517253: 6 of the 16 phases
// end in contact, min gaps -0.22 to -0.05 m; phase 7: the robot steps aside beside the door while he walks out into
// the corridor, heads through the door while he pauses at its corridor end, and he steps off north behind it at
// 0.8 m/s in the door). A measuring tool until it is fixed (a disabled test cannot fail): prints every phase's
// smallest gap and arrival, and the contact count.
int Run() {
  int contacts = 0, arrived = 0;
  std::printf("phase [s] | min gap [m] | arrived within 40 s\n");
  for (double phase = 0.0; phase < 16.0; phase += 1.0) {
    const DoorRun run = RunDoor(phase);
    std::printf("%9.1f | %11.3f | %s\n", phase, run.min_gap, run.arrived ? "yes" : "no");
    contacts += run.min_gap < 0.01;
    arrived += run.arrived;
  }
  std::printf("contacts (gap < 0.01 m): %d of 16 phases; arrived: %d of 16\n", contacts, arrived);
  return 0;
}

}  // namespace
}  // namespace iana_move_base

int main() { return iana_move_base::Run(); }
