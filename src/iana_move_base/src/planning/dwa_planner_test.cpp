#include "iana_move_base/planning/dwa_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "iana_move_base/costmap/inflation.h"
#include "../../test/dwa_scene.h"

namespace iana_move_base {
namespace {

using test_support::Drive;
using test_support::DriveRun;
using test_support::Scene;
using test_support::StraightPlan;


TEST(DwaPlanner, NeverChoosesACollidingTrajectory) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-1.8, 1.8), yaw(-M_PI, M_PI), vel(0.0, 0.5), rot(-1.5, 1.5);
  int chosen = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Scene scene;
    for (int k = 0; k < 25; ++k) scene.Add(pos(rng), pos(rng));
    for (int k = 0; k < 30; ++k) scene.Add(0.6 + 0.05 * k * std::cos(trial), -0.7 + 0.05 * k);  // a wall
    scene.Finish();
    Pose2 pose{pos(rng) * 0.5, pos(rng) * 0.5, yaw(rng)};
    int mx, my;
    scene.grid.geometry.WorldToMap(pose.x, pose.y, &mx, &my);
    if (scene.grid.At(mx, my) >= kInscribed) continue;  // start must be collision-free
    DwaPlanner dwa{DwaConfig()};
    const Velocity current{vel(rng), rot(rng)};
    const DwaResult r = dwa.ComputeVelocity(scene.grid, pose, current, StraightPlan({pose.x, pose.y}, {1.9, 1.9}), 0.0);
    if (!r.ok) {
      EXPECT_EQ(r.cmd.v, 0.0);  // no safe arc: stop
      EXPECT_EQ(r.cmd.w, 0.0);
      continue;
    }
    ++chosen;
    // Re-simulate the chosen command finely and check it geometrically.
    DwaConfig fine;
    fine.sim_granularity = 0.005;
    DwaPlanner checker(fine);
    std::vector<Pose2> traj;
    int max_cost = 0;
    checker.Simulate(scene.grid, pose, r.cmd, &traj, &max_cost);
    for (const Pose2& p : traj) ASSERT_FALSE(scene.Touches(p)) << "trial " << trial << " at " << p.x << "," << p.y;
  }
  EXPECT_GT(chosen, 100);
}

TEST(DwaPlanner, StopsOrTurnsForAnObstacleStraightAhead) {
  Scene scene;
  for (int k = -10; k <= 10; ++k) scene.Add(0.45, 0.05 * k);  // wall 0.45 m ahead, 1 m wide
  scene.Finish();
  DwaPlanner dwa{DwaConfig()};
  const DwaResult r = dwa.ComputeVelocity(scene.grid, {0, 0, 0}, {0.3, 0.0}, StraightPlan({0, 0}, {1.8, 0}), 0.0);
  // Driving on at 0.2-0.4 m/s for 1.5 s would hit the wall: the choice is slower and/or turning.
  if (r.ok) {
    std::vector<Pose2> traj;
    int c = 0;
    EXPECT_TRUE(dwa.Simulate(scene.grid, {0, 0, 0}, r.cmd, &traj, &c));
    EXPECT_TRUE(r.cmd.v < 0.2 || std::fabs(r.cmd.w) > 0.1);
  } else {
    EXPECT_EQ(r.cmd.v, 0.0);
  }
}

TEST(DwaPlanner, DrivesAlongAClearPath) {
  Scene scene;
  scene.Finish();
  DwaPlanner dwa{DwaConfig()};
  const DwaResult r = dwa.ComputeVelocity(scene.grid, {0, 0, 0}, {0.4, 0.0}, StraightPlan({0, 0}, {1.8, 0}), 0.0);
  ASSERT_TRUE(r.ok);
  EXPECT_GT(r.cmd.v, 0.4);
  EXPECT_LT(std::fabs(r.cmd.w), 0.15);
}

TEST(DwaPlanner, TurnsTowardsAPathBehind) {
  Scene scene;
  scene.Finish();
  DwaPlanner dwa{DwaConfig()};
  const DwaResult r = dwa.ComputeVelocity(scene.grid, {0, 0, 0}, {0.0, 0.0}, StraightPlan({0, 0}, {0.0, 1.8}), 0.0);
  ASSERT_TRUE(r.ok);
  EXPECT_GT(r.cmd.w, 0.1);  // path to the left: turn left
}

TEST(DwaPlanner, FromStandstillFacingAWallItTurnsInPlace) {
  Scene scene;
  for (int k = -20; k <= 20; ++k) scene.Add(0.30, 0.05 * k);  // wall 0.3 m ahead: every forward arc collides
  scene.Finish();
  DwaConfig c;
  DwaPlanner dwa(c);
  const DwaResult r = dwa.ComputeVelocity(scene.grid, {0, 0, 0}, {0.0, 0.0}, StraightPlan({0, 0}, {0.0, 1.8}), 0.0);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GT(r.cmd.w, 0.0);  // towards the path on the left
  if (r.cmd.v == 0.0) EXPECT_GE(r.cmd.w, c.min_in_place_vel_theta);  // a turn the Kobuki can start
}

// Closed loop with exact kinematics: each command is executed for one control period.

// Root cause of most stalls in the simulator benchmark: next to a box corner, with the local goal behind it,
// the straight-line goal distance rewarded facing the box; every forward arc then hit the inscribed zone,
// so the robot turned in place towards the box and away again until the oscillation timeout. Geometry of
// test_room_obstacles' cardboard box (0.6 m square) with the robot 0.244 m from its corner, as logged.
TEST(DwaPlanner, GetsAroundABoxCornerInsteadOfTurningOnTheSpot) {
  Scene scene;
  // Box (in robot-centred coordinates) from (0.2, 0.14) to (0.8, 0.74), edges every 5 cm.
  for (int k = 0; k <= 12; ++k) {
    scene.Add(0.2 + 0.05 * k, 0.14);
    scene.Add(0.2 + 0.05 * k, 0.74);
    scene.Add(0.2, 0.14 + 0.05 * k);
    scene.Add(0.8, 0.14 + 0.05 * k);
  }
  scene.Finish();
  // The global plan passes below the box at 0.35 m from it, then up behind it.
  std::vector<Point2> plan;
  auto segment = [&](Point2 a, Point2 b) {
    const int n = static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 0.05));
    for (int i = 0; i < n; ++i) plan.push_back({a.x + (b.x - a.x) * i / n, a.y + (b.y - a.y) * i / n});
  };
  segment({0.0, 0.0}, {0.25, -0.21});
  segment({0.25, -0.21}, {1.15, -0.21});
  segment({1.15, -0.21}, {1.3, 0.6});
  plan.push_back({1.3, 0.6});
  // Headings the robot had while stuck. Facing the box's side (0.82 in the benchmark, 1.0, 1.2, 2.0) it used to
  // turn in place away from the plan — the first part of the turn towards it points deeper along the box's
  // bottom — and creep up along the box's other side into its far corner, where it stalled; an in-place turn
  // facing an obstacle is now judged by the rest of its half turn. That alone made it turn back and forth at 0.55,
  // 0.7, 1.0 and 1.2 (each heading's forward point looks better from the other), so an in-place turn does not
  // reverse until the robot has moved 5 cm.
  for (double yaw : {0.0, 0.55, -1.3, 0.82, 0.7, 1.0, 1.2, 2.0}) {
    DwaPlanner dwa{DwaConfig()};
    const DriveRun run = Drive(scene, &dwa, {0.0, 0.0, yaw}, plan, 0.0, 300);
    EXPECT_FALSE(run.touched) << "start yaw " << yaw;
    EXPECT_LT(std::hypot(run.pose.x - 1.3, run.pose.y - 0.6), DwaConfig().xy_goal_tolerance + 0.01) << "start yaw " << yaw << " ended at (" << run.pose.x
                                                                    << ", " << run.pose.y << ") after " << run.cycles;
  }
}

TEST(DwaPlanner, GoalDistanceFieldGoesAroundObstacles) {
  Scene scene;
  for (int k = -10; k <= 10; ++k) scene.Add(0.5, 0.05 * k);  // a 1 m wall between the robot and the target
  scene.Finish();
  DwaPlanner dwa{DwaConfig()};
  const std::vector<float>& f = dwa.GoalDistanceField(scene.grid, {1.0, 0.0});
  int mx, my;
  scene.grid.geometry.WorldToMap(0.0, 0.0, &mx, &my);
  const float around = f[scene.grid.geometry.Index(mx, my)];
  // Around either end of the wall, outside its 0.22 m inscribed zone: at least 2 * hypot(0.5, 0.72) m.
  EXPECT_GT(around, 2.0 * std::hypot(0.5, 0.72) - 0.1);
  EXPECT_LT(around, 2.0 * std::hypot(0.5, 0.72) * 1.2);  // octile steps (+8 %) and the arc round the end
  scene.grid.geometry.WorldToMap(1.0, 0.0, &mx, &my);
  EXPECT_EQ(f[scene.grid.geometry.Index(mx, my)], 0.0f);
  scene.grid.geometry.WorldToMap(0.5, 0.0, &mx, &my);
  EXPECT_TRUE(std::isinf(f[scene.grid.geometry.Index(mx, my)]));  // lethal cells are never entered
}

TEST(DwaPlanner, InsideTheInscribedZoneItNeverCreepsCloser) {
  Scene scene;
  for (int k = -20; k <= 20; ++k) scene.Add(0.20, 0.05 * k);  // wall 0.2 m ahead: the robot is already too close
  scene.Finish();
  DwaPlanner dwa{DwaConfig()};
  // The plan runs straight through the wall: following it would mean contact.
  const DwaResult r = dwa.ComputeVelocity(scene.grid, {0, 0, 0}, {0.0, 0.0}, StraightPlan({0, 0}, {1.8, 0.0}), 0.0);
  if (r.ok && r.cmd.v > 0.0) {
    std::vector<Pose2> traj;
    int c = 0;
    dwa.Simulate(scene.grid, {0, 0, 0}, r.cmd, &traj, &c);
    EXPECT_LT(traj.back().x, 0.0 + 1e-9) << "moved towards the wall";
  }
  // Turning in place stays possible, so the robot can face away and leave.
  std::vector<Pose2> traj;
  int c = 0;
  EXPECT_TRUE(dwa.Simulate(scene.grid, {0, 0, 0}, {0.0, 0.5}, &traj, &c));
  EXPECT_FALSE(dwa.Simulate(scene.grid, {0, 0, 0}, {0.02, 0.0}, &traj, &c));  // creeping forward: refused
}

TEST(DwaPlanner, EscapingOrYieldingNeverSweepsTheBodyPastAJambEnd) {
  // imvs_office: the robot stands in a 1 m doorway 0.2 m from the west jamb (inside the inscribed zone), a wall
  // that ends at x = 0. Arcs that start in the zone may cross inscribed cells; passing the jamb's end they never
  // touch its lethal cells and end in the free opening beyond, yet the body sweeps through the jamb's corner.
  Scene scene;
  for (int k = 0; k < 20; ++k) scene.Add(-0.975 + 0.05 * k, 0.225);  // wall y = 0.225, ending at x = 0
  scene.Finish();
  DwaConfig config;
  DwaPlanner dwa(config);
  const Pose2 start{-0.075, 0.025, 0.0};
  auto clearance = [&](const Pose2& p) {
    double d = std::numeric_limits<double>::infinity();
    for (const Point2& o : scene.obstacles) d = std::min(d, std::hypot(p.x - o.x, p.y - o.y));
    return d;
  };
  const double start_clearance = clearance(start);
  ASSERT_LT(start_clearance, config.robot_radius);  // escaping
  int accepted = 0;
  for (double v = -0.15; v <= 0.5001; v += 0.025) {
    for (double w = -2.0; w <= 2.0001; w += 0.1) {
      for (double duration : {config.sim_time, config.evade_horizon}) {
        std::vector<Pose2> traj;
        int c = 0;
        if (!dwa.SimulateFor(duration, scene.grid, start, {v, w}, &traj, &c)) continue;
        ++accepted;
        for (const Pose2& p : traj) {
          ASSERT_GE(clearance(p), start_clearance - 1e-3) << "v " << v << " w " << w << " at " << p.x << ", " << p.y;
        }
      }
    }
  }
  EXPECT_GT(accepted, 0);  // moving away (and turning in place) stays possible
}

TEST(DwaPlanner, BacksOffOnlyIntoCellsItHasObserved) {
  // The local costmap calls never-seen cells free; behind the robot lies the lidar's 40 deg dead angle.
  Scene scene;
  scene.Finish();
  std::vector<uint8_t> observed(scene.grid.geometry.Size(), 1);
  for (int my = 0; my < scene.grid.geometry.height; ++my) {
    for (int mx = 0; mx < scene.grid.geometry.width; ++mx) {
      double x, y;
      scene.grid.geometry.MapToWorld(mx, my, &x, &y);
      if (x < -0.1) observed[scene.grid.geometry.Index(mx, my)] = 0;  // never seen: behind the robot
    }
  }
  DwaPlanner dwa{DwaConfig()};
  std::vector<Pose2> traj;
  int c = 0;
  EXPECT_TRUE(dwa.SimulateFor(3.0, scene.grid, {0, 0, 0}, {-0.15, 0.0}, &traj, &c));  // no mask: all counts as seen
  dwa.SetObserved(&observed);
  EXPECT_FALSE(dwa.SimulateFor(3.0, scene.grid, {0, 0, 0}, {-0.15, 0.0}, &traj, &c));
  EXPECT_TRUE(dwa.SimulateFor(3.0, scene.grid, {0, 0, M_PI}, {-0.15, 0.0}, &traj, &c));  // backing into seen cells
  EXPECT_TRUE(dwa.SimulateFor(1.5, scene.grid, {0, 0, M_PI}, {0.3, 0.0}, &traj, &c));   // forward: unchanged
  std::vector<uint8_t> wrong_size(10, 0);
  dwa.SetObserved(&wrong_size);  // a mask for another grid is ignored rather than read out of bounds
  EXPECT_TRUE(dwa.SimulateFor(3.0, scene.grid, {0, 0, 0}, {-0.15, 0.0}, &traj, &c));
}

TEST(DwaPlanner, RespectsTheDynamicWindow) {
  Scene scene;
  scene.Finish();
  DwaConfig c;
  DwaPlanner dwa(c);
  const DwaResult r = dwa.ComputeVelocity(scene.grid, {0, 0, 0}, {0.1, 0.3}, StraightPlan({0, 0}, {1.8, -1.0}), 0.0);
  ASSERT_TRUE(r.ok);
  EXPECT_LE(std::fabs(r.cmd.v - 0.1), c.acc_lim_x * c.control_period + 1e-9);
  EXPECT_LE(std::fabs(r.cmd.w - 0.3), c.acc_lim_theta * c.control_period + 1e-9);
}

TEST(DwaPlanner, MeasuredSpeedAboveTheLimitsNeverYieldsACommandAboveThem) {
  // Odometry can read faster than the limits (seen with the Kobuki emulator: 2x the true speed in one frame).
  Scene scene;
  scene.Finish();
  DwaConfig c;
  DwaPlanner dwa(c);
  for (const Velocity current : {Velocity{c.max_vel_x + 0.4, 0.0}, Velocity{0.3, c.max_vel_theta + 1.5},
                                 Velocity{0.3, -c.max_vel_theta - 1.5}, Velocity{c.min_vel_x - 0.5, 0.0}}) {
    const DwaResult r = dwa.ComputeVelocity(scene.grid, {0, 0, 0}, current, StraightPlan({0, 0}, {1.8, 0.0}), 0.0);
    if (!r.ok) continue;  // stopping is allowed; a command beyond the limits is not
    EXPECT_LE(r.cmd.v, c.max_vel_x + 1e-9) << current.v << " " << current.w;
    EXPECT_GE(r.cmd.v, std::min(0.0, c.min_vel_x) - 1e-9) << current.v << " " << current.w;
    EXPECT_LE(std::fabs(r.cmd.w), std::max(c.max_vel_theta, c.min_in_place_vel_theta) + 1e-9) << current.w;
  }
}

TEST(DwaPlanner, AtTheGoalTurnsInPlaceToTheGoalYawThenReportsSuccess) {
  Scene scene;
  scene.Finish();
  DwaPlanner dwa{DwaConfig()};
  const std::vector<Point2> plan = StraightPlan({-0.5, 0}, {0.03, 0.02});
  DwaResult r = dwa.ComputeVelocity(scene.grid, {0, 0, 0}, {0.0, 0.0}, plan, M_PI / 2);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.rotating_to_goal);
  EXPECT_FALSE(r.goal_reached);
  EXPECT_EQ(r.cmd.v, 0.0);
  EXPECT_GT(r.cmd.w, 0.0);
  r = dwa.ComputeVelocity(scene.grid, {0, 0, M_PI / 2 - 0.05}, {0.0, 0.0}, plan, M_PI / 2);
  EXPECT_TRUE(r.goal_reached);
  EXPECT_EQ(r.cmd.w, 0.0);
}

// The simulator's Kobuki (iana_sim kinematics: 5 rad/s^2) with the pose the planner sees `lag` seconds old. The robot
// arrives at its xy goal still turning at `w0`; the yaw where it finally stands must be within the tolerance. Pose and
// velocity are equally old (both come from odometry through TF in the node).
double FinalYawErrorAfterSuccess(double yaw0, double w0, double lag, double goal_yaw) {
  Scene scene;
  scene.Finish();
  DwaPlanner dwa{DwaConfig()};
  const std::vector<Point2> plan = StraightPlan({-0.5, 0}, {0.0, 0.0});
  std::vector<Pose2> history(static_cast<size_t>(std::lround(lag / 0.01)) + 1, Pose2{w0, 0.0, yaw0});
  double yaw = yaw0, w = w0, w_cmd = 0.0;
  bool reached = false;
  for (int cycle = 0; cycle < 200 && !reached; ++cycle) {
    // Pose2 carries (yaw, w) of the same odometry reading: x holds w here.
    const DwaResult r = dwa.ComputeVelocity(scene.grid, {0, 0, history.front().yaw}, {0.0, history.front().x}, plan,
                                            goal_yaw);
    reached = r.goal_reached;
    w_cmd = reached ? 0.0 : r.cmd.w;
    for (int s = 0; s < 10; ++s) {
      w += std::max(-0.05, std::min(0.05, w_cmd - w));
      yaw += w * 0.01;
      history.erase(history.begin());
      history.push_back(Pose2{w, 0.0, yaw});
    }
  }
  EXPECT_TRUE(reached);
  for (int s = 0; s < 100; ++s) {  // move_base stops the robot at success
    w += std::max(-0.05, std::min(0.05, -w));
    yaw += w * 0.01;
  }
  return std::fabs(std::remainder(goal_yaw - yaw, 2.0 * M_PI));
}

TEST(DwaPlanner, SuccessIsDeclaredOnlyOnceTheTurnHasStoppedWithinTheYawTolerance) {
  // Session 7: three goals ended 0.19-0.22 rad off after success (tolerance 0.15). Success declared while still
  // turning at 1.2 rad/s inside the tolerance ends 0.38 rad off with a 0.2 s old pose.
  for (double lag : {0.0, 0.1, 0.2}) {
    for (double w0 : {-1.2, -0.5, 0.0, 0.5, 1.2}) {
      for (double yaw0 : {0.1, -0.1, 0.6, -1.5, 2.5}) {
        EXPECT_LE(FinalYawErrorAfterSuccess(yaw0, w0, lag, 0.0), DwaConfig().yaw_goal_tolerance)
            << "lag " << lag << " w0 " << w0 << " yaw0 " << yaw0;
      }
    }
  }
}

}  // namespace
}  // namespace iana_move_base
