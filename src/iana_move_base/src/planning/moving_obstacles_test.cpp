#include "iana_move_base/planning/moving_obstacles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "iana_move_base/costmap/inflation.h"
#include "iana_move_base/planning/dwa_planner.h"
#include "../../test/closed_loop.h"

namespace iana_move_base {
namespace {

using test_support::Circle;
using test_support::Grid5cm;
using test_support::Scan;
using test_support::Segment;
using test_support::Step;
using test_support::StepBesideAWalker;

// The inflated costs of a 2.5 m corridor on grid g (walls in rows 4-5 and 54-55: y = +-1.25 m for a grid whose
// corner is at y = -1.5 m) with every finite scan point as a lethal cell.
CostGrid CorridorCosts(const GridGeometry& g, const std::vector<Point2>& scan) {
  CostGrid grid;
  grid.Reset(g, kFree);
  for (int mx = 0; mx < g.width; ++mx) {
    for (int my : {4, 5, 54, 55}) grid.cost[g.Index(mx, my)] = kLethal;
  }
  for (const Point2& p : scan) {
    int mx, my;
    if (std::isfinite(p.x) && g.WorldToMap(p.x, p.y, &mx, &my)) grid.cost[g.Index(mx, my)] = kLethal;
  }
  InflationConfig inflation;
  Inflate(inflation, &grid);
  return grid;
}

// One control cycle at time t: the tracker sees the scan, DWA plans on the corridor's costs with its movers.
DwaResult TrackAndPlan(double t, const GridGeometry& g, const std::vector<Point2>& scan, const Pose2& robot,
                       const Velocity& vel, const std::vector<Point2>& plan, bool predict,
                       MovingObstacleTracker* tracker, DwaPlanner* dwa) {
  const CostGrid grid = CorridorCosts(g, scan);
  tracker->Update(t, {robot.x, robot.y}, scan);
  dwa->SetMovers(predict ? tracker->Movers() : std::vector<MovingObstacle>());
  return dwa->ComputeVelocity(grid, robot, vel, plan, 0.0);
}

std::vector<Segment> Box(double cx, double cy, double half) {
  return {{cx - half, cy - half, cx + half, cy - half}, {cx + half, cy - half, cx + half, cy + half},
          {cx + half, cy + half, cx - half, cy + half}, {cx - half, cy + half, cx - half, cy - half}};
}

TEST(MovingObstacleTracker, AWalkingPersonIsTrackedWithItsVelocity) {
  MovingObstacleTracker tracker;
  const std::vector<Segment> wall = {{-5.0, 1.5, 8.0, 1.5}};
  for (int k = 0; k < 8; ++k) {
    const double t = k / 7.0;
    tracker.Update(t, {0.0, 0.0}, Scan({0.0, 0.0}, {{3.0 - 0.9 * t, 0.3, 0.22}}, wall));
  }
  const std::vector<MovingObstacle> movers = tracker.Movers();
  ASSERT_EQ(movers.size(), 1u);
  const double t = 7 / 7.0;
  EXPECT_NEAR(movers[0].vx, -0.9, 0.1);
  EXPECT_NEAR(movers[0].vy, 0.0, 0.1);
  // The centroid of the visible arc lies between the body's centre and the sensor.
  EXPECT_LT(std::hypot(movers[0].x - (3.0 - 0.9 * t), movers[0].y - 0.3), 0.22);
  EXPECT_GE(movers[0].radius, 0.2);
}

TEST(MovingObstacleTracker, StaticThingsSeenFromAMovingRobotAreNotMovers) {
  MovingObstacleTracker tracker;
  std::vector<Segment> world = Box(2.5, 0.8, 0.2);  // the test room's cardboard box
  const std::vector<Segment> walls = {{-5.0, 1.5, 8.0, 1.5}, {-5.0, -1.5, 8.0, -1.5}};
  world.insert(world.end(), walls.begin(), walls.end());
  const std::vector<Circle> pillar = {{1.5, -0.9, 0.1}};  // a table leg
  for (int k = 0; k < 21; ++k) {
    const double t = k / 7.0;
    const Point2 sensor{0.5 * t, 0.0};  // the robot drives past at 0.5 m/s
    tracker.Update(t, sensor, Scan(sensor, pillar, world));
    EXPECT_TRUE(tracker.Movers().empty()) << "scan " << k;
  }
  EXPECT_GT(tracker.track_count(), 0u);  // the box and the leg are tracked, as standing still
}

TEST(MovingObstacleTracker, AClusterAcrossTheFirstAndLastBeamIsOne) {
  MovingObstacleTracker tracker;
  // Directly behind the robot: beam 0 (-pi) and beam 359 (+179 deg) both hit the person.
  tracker.Update(0.0, {0.0, 0.0}, Scan({0.0, 0.0}, {{-1.5, 0.0, 0.22}}, {}));
  EXPECT_EQ(tracker.track_count(), 1u);
}

TEST(MovingObstacleTracker, ATrackNotSeenForLongIsDropped) {
  MovingObstacleTracker tracker;
  for (int k = 0; k < 5; ++k) tracker.Update(k / 7.0, {0.0, 0.0}, Scan({0.0, 0.0}, {{2.0 + 0.1 * k, 0.0, 0.22}}, {}));
  EXPECT_EQ(tracker.Movers().size(), 1u);
  // Nothing in sight for longer than max_coast_blind (an empty scan cannot contradict a prediction, so max_missing
  // alone does not drop it: AMoverTheScanSeesThroughIsNotCoasted).
  tracker.Update(4 / 7.0 + 6.1, {0.0, 0.0}, Scan({0.0, 0.0}, {}, {}));  // and than max_coast_blind
  EXPECT_TRUE(tracker.Movers().empty());
  EXPECT_EQ(tracker.track_count(), 0u);
}

TEST(MovingObstacleTracker, AMoverInTheDeadAngleIsPredictedOnUntilMaxCoastBlind) {
  MovingObstacleTracker tracker;
  for (int k = 0; k < 5; ++k) tracker.Update(k / 7.0, {0.0, 0.0}, Scan({0.0, 0.0}, {{-2.0 + 0.9 * k / 7.0, 0.0, 0.22}}, {}));
  ASSERT_EQ(tracker.Movers().size(), 1u);
  // The person walks on into a sector without echoes (the lidar's dead angle): NaN beams cannot contradict him.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Point2> blind(360, Point2{nan, nan});
  tracker.Update(1.5, {0.0, 0.0}, blind);
  const std::vector<MovingObstacle> coasted = tracker.Movers();
  ASSERT_EQ(coasted.size(), 1u);
  EXPECT_NEAR(coasted[0].x, -2.0 + 0.9 * 1.5, 0.25);  // predicted on at its velocity
  // No echo at all in his direction: predicted on beyond max_coast (2 s), up to max_coast_blind (6 s).
  tracker.Update(4 / 7.0 + 2.1, {0.0, 0.0}, blind);
  EXPECT_EQ(tracker.Movers().size(), 1u);
  tracker.Update(4 / 7.0 + 6.1, {0.0, 0.0}, blind);
  EXPECT_TRUE(tracker.Movers().empty());
}

TEST(MovingObstacleTracker, AnOccludedMoverIsPredictedOnlyUntilMaxCoast) {
  MovingObstacleTracker tracker;
  for (int k = 0; k < 5; ++k) tracker.Update(k / 7.0, {0.0, 0.0}, Scan({0.0, 0.0}, {{-1.0 - 0.9 * k / 7.0, 0.0, 0.22}}, {}));
  ASSERT_EQ(tracker.Movers().size(), 1u);
  // He walks on (west, away) behind a wall at x = -0.8 (longer than a trackable cluster): a nearer echo in his
  // direction, which could hide him but also anything else, so the prediction ends after max_coast.
  const std::vector<Segment> wall = {{-0.8, -1.5, -0.8, 1.5}};
  tracker.Update(1.5, {0.0, 0.0}, Scan({0.0, 0.0}, {}, wall));
  EXPECT_EQ(tracker.Movers().size(), 1u);
  tracker.Update(4 / 7.0 + 2.1, {0.0, 0.0}, Scan({0.0, 0.0}, {}, wall));
  EXPECT_TRUE(tracker.Movers().empty());
}

TEST(MovingObstacleTracker, AMoverTheScanSeesThroughIsNotCoasted) {
  MovingObstacleTracker tracker;
  const std::vector<Segment> wall = {{-5.0, 1.5, 8.0, 1.5}, {-5.0, -1.5, 8.0, -1.5}, {-4.0, -1.5, -4.0, 1.5}};
  for (int k = 0; k < 5; ++k) {
    tracker.Update(k / 7.0, {0.0, 0.0}, Scan({0.0, 0.0}, {{-2.0 + 0.9 * k / 7.0, 0.0, 0.22}}, wall));
  }
  ASSERT_EQ(tracker.Movers().size(), 1u);
  // 0.8 s later the beams towards where he would be reach the wall behind: he is not there (turned away).
  tracker.Update(4 / 7.0 + 0.8, {0.0, 0.0}, Scan({0.0, 0.0}, {}, wall));
  EXPECT_TRUE(tracker.Movers().empty());
}

// Echoes within 0.12 m of the map's walls (as the node marks them from the local costmap's map prior).
std::vector<bool> OnMap(const std::vector<Point2>& points, const std::vector<Segment>& map) {
  std::vector<bool> on(points.size(), false);
  for (size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points[i].x)) continue;
    for (const Segment& s : map) {
      const double ex = s.x1 - s.x0, ey = s.y1 - s.y0, l2 = ex * ex + ey * ey;
      double u = l2 > 0.0 ? ((points[i].x - s.x0) * ex + (points[i].y - s.y0) * ey) / l2 : 0.0;
      u = std::max(0.0, std::min(1.0, u));
      if (std::hypot(points[i].x - s.x0 - u * ex, points[i].y - s.y0 - u * ey) <= 0.12) on[i] = true;
    }
  }
  return on;
}

// The robot drives at 0.5 m/s along a wall at the edge of the tracker's 5 m range: only the wall's stretch within
// 5 m is a cluster (0.9 m), and it travels with the robot. Returns how many scans reported a mover.
int PhantomScans(bool with_map) {
  MovingObstacleTracker tracker;
  const std::vector<Segment> wall = {{-10.0, 4.98, 20.0, 4.98}};
  int phantom = 0;
  for (int k = 0; k < 21; ++k) {
    const double t = k / 7.0;
    const Point2 sensor{0.5 * t, 0.0};
    const std::vector<Point2> scan = Scan(sensor, {}, wall);
    const std::vector<bool> on = OnMap(scan, wall);
    tracker.Update(t, sensor, scan, with_map ? &on : nullptr);
    phantom += !tracker.Movers().empty();
  }
  return phantom;
}

TEST(MovingObstacleTracker, AWallCutByTheRangeLimitLooksLikeAMover) {
  EXPECT_GT(PhantomScans(false), 5);  // the mechanism: a static wall becomes a mover without the map
}

TEST(MovingObstacleTracker, EchoesOnTheMapAreNeverMovers) {
  EXPECT_EQ(PhantomScans(true), 0);
}

TEST(MovingObstacleTracker, APersonWalkingAlongAMapWallIsStillAMover) {
  MovingObstacleTracker tracker;
  const std::vector<Segment> walls = {{-5.0, 1.25, 8.0, 1.25}, {-5.0, -1.25, 8.0, -1.25}, {3.0, 1.25, 3.0, 0.75}};
  for (int k = 0; k < 8; ++k) {
    const double t = k / 7.0;
    // 0.5 m from the wall, passing a jamb stub 0.25 m from its body.
    const std::vector<Point2> scan = Scan({0.0, 0.0}, {{3.5 - 0.9 * t, 0.5, 0.22}}, walls);
    const std::vector<bool> on = OnMap(scan, walls);
    tracker.Update(t, {0.0, 0.0}, scan, &on);
  }
  const std::vector<MovingObstacle> movers = tracker.Movers();
  ASSERT_EQ(movers.size(), 1u);
  EXPECT_NEAR(movers[0].vx, -0.9, 0.15);
}

// Closed loop in a 2.5 m corridor (the imvs_office corridor's width): the robot drives east to a goal 8 m away,
// a person walks west towards it at 0.9 m/s slightly off the corridor's centre, and does not give way (the
// simulator's people never do). The costmap holds the walls and the person's current echoes, as the node's
// obstacle layer does; DWA gets the tracker's movers. Returns the smallest gap between robot and person [m]
// and whether the robot got to the goal's neighbourhood.
struct CorridorRun {
  double min_gap = std::numeric_limits<double>::infinity();
  double min_gap_moving = std::numeric_limits<double>::infinity();  // while the robot was commanded to move
  bool arrived = false;
};

CorridorRun RunCorridor(bool predict, double person_y) {
  const double kRobot = 0.18, kPerson = 0.22;
  const GridGeometry g = Grid5cm(-1.0, -1.5, 220, 60);
  const std::vector<Segment> walls = {{-1.0, 1.25, 10.0, 1.25}, {-1.0, -1.25, 10.0, -1.25}};
  std::vector<Point2> plan;
  for (int i = 0; i <= 80; ++i) plan.push_back({0.1 * i, 0.0});
  DwaConfig config;
  DwaPlanner dwa(config);
  MovingObstacleTracker tracker;
  Pose2 robot{0.0, 0.0, 0.0};
  Velocity vel;
  CorridorRun run;
  for (int k = 0; k < 400; ++k) {
    const double t = 0.1 * k;
    const Circle person{7.0 - 0.9 * t, person_y, kPerson};
    const std::vector<Point2> scan = Scan({robot.x, robot.y}, {person}, walls);
    const DwaResult r = TrackAndPlan(t, g, scan, robot, vel, plan, predict, &tracker, &dwa);
    vel = r.ok ? r.cmd : Velocity();
    // The base follows the command for one period, then the person steps.
    for (int s = 0; s < 10; ++s) {
      const double dt = 0.01, tt = t + s * dt;
      const Pose2 next = Step(robot, vel, dt);
      const double gap = std::hypot(next.x - (7.0 - 0.9 * tt), next.y - person_y) - kRobot - kPerson;
      if (gap < 0.0 && vel.v > 0.0) break;  // the simulator stops a robot at contact
      robot = next;
      run.min_gap = std::min(run.min_gap, std::hypot(robot.x - (7.0 - 0.9 * tt), robot.y - person_y) - kRobot - kPerson);
      if (std::fabs(vel.v) > 1e-3 || std::fabs(vel.w) > 1e-3) run.min_gap_moving = std::min(run.min_gap_moving, gap);
    }
    if (std::hypot(robot.x - 8.0, robot.y) < 0.3) {
      run.arrived = true;
      break;
    }
  }
  return run;
}

TEST(MovingObstacleTracker, DwaWithPredictionGivesWayToAPersonWalkingTowardsTheRobot) {
  for (double person_y : {0.0, 0.2, -0.3}) {
    const CorridorRun with = RunCorridor(true, person_y);
    EXPECT_GT(with.min_gap, 0.0) << "person at y " << person_y;
    EXPECT_TRUE(with.arrived) << "person at y " << person_y;
  }
}

TEST(MovingObstacleTracker, WithoutPredictionTheSameEncounterEndsInContact) {
  // The root cause of the office contacts: a costmap of where the person is now lets DWA choose arcs that are
  // free now and taken by the person a second later.
  int contacts = 0;
  for (double person_y : {0.0, 0.2, -0.3}) contacts += RunCorridor(false, person_y).min_gap_moving < 0.01;
  EXPECT_GT(contacts, 0);
}

// A person walks straight through the spot where the robot stands at its goal, in a 2.5 m corridor, and does not
// give way. Returns the smallest robot-person gap [m]. `config` decides whether the robot may yield.
double RunStandingEncounter(const DwaConfig& config, double person_y, double person_vx) {
  const double kRobot = 0.18, kPerson = 0.22;
  const GridGeometry g = Grid5cm(-2.0, -1.5, 80, 60);
  const std::vector<Segment> walls = {{-9.0, 1.25, 9.0, 1.25}, {-9.0, -1.25, 9.0, -1.25}};
  const std::vector<Point2> plan = {{0.0, 0.0}};
  DwaPlanner dwa(config);
  MovingObstacleTracker tracker;
  Pose2 robot{0.0, 0.0, 0.0};
  Velocity vel;
  double min_gap = std::numeric_limits<double>::infinity();
  const double x0 = person_vx < 0.0 ? 5.0 : -5.0;
  for (int k = 0; k < 150; ++k) {
    const double t = 0.1 * k;
    const Circle person{x0 + person_vx * t, person_y, kPerson};
    const std::vector<Point2> scan = Scan({robot.x, robot.y}, {person}, walls);
    const DwaResult r = TrackAndPlan(t, g, scan, robot, vel, plan, true, &tracker, &dwa);
    vel = r.ok ? r.cmd : Velocity();
    const auto walker = [&](double tt) { return Point2{x0 + person_vx * tt, person_y}; };
    min_gap = std::min(min_gap, StepBesideAWalker(&robot, vel, t, walker, kRobot, kPerson));
  }
  return min_gap;
}

TEST(MovingObstacleTracker, AtItsGoalTheRobotYieldsToAPersonWalkingIntoIt) {
  DwaConfig yielding;
  for (double person_y : {0.0, 0.25, -0.2}) {
    for (double vx : {-0.9, 0.9}) {  // head-on, and from behind (partly in the 40 deg dead angle: not modelled)
      EXPECT_GT(RunStandingEncounter(yielding, person_y, vx), 0.0) << "person at y " << person_y << " vx " << vx;
    }
  }
}

TEST(MovingObstacleTracker, YieldsWhenThePersonsOwnEchoesBlockEveryArc) {
  // The robot drives at 0.4 m/s; a person front-right walks across its front towards its side (the thesis
  // configuration's imvs_office contact); her echoes in the costmap leave no collision-free arc in the dynamic
  // window (no in-place turn at this speed).
  const GridGeometry g = Grid5cm(-2.0, -2.0, 80, 80);
  CostGrid grid;
  grid.Reset(g, kFree);
  const double px = 0.5, py = -0.3;
  for (int mx = 0; mx < g.width; ++mx) {
    for (int my = 0; my < g.height; ++my) {
      double x, y;
      g.MapToWorld(mx, my, &x, &y);
      if (std::hypot(x - px, y - py) < 0.22) grid.cost[g.Index(mx, my)] = kLethal;
    }
  }
  InflationConfig inflation;
  Inflate(inflation, &grid);
  const std::vector<Point2> plan = {{0.0, 0.0}, {3.0, 0.0}};
  DwaPlanner dwa{DwaConfig()};
  const DwaResult blind = dwa.ComputeVelocity(grid, {0.0, 0.0, 0.0}, {0.4, 0.0}, plan, 0.0);
  ASSERT_FALSE(blind.ok) << "the scene must block every arc";
  dwa.SetMovers({{px, py, -0.7, 0.0, 0.22}});
  const DwaResult r = dwa.ComputeVelocity(grid, {0.0, 0.0, 0.0}, {0.4, 0.0}, plan, 0.0);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.yielding);
  EXPECT_GT(r.cmd.w, 0.0);  // away from her (she is on the right)
  EXPECT_GT(dwa.PredictedGap(r.best_trajectory, 3.0, 3.0), dwa.PredictedGap({{0.0, 0.0, 0.0}}, 0.0, 3.0));
}

// imvs_office's two session-5 contacts: the robot drives east along a 2.5 m corridor to a goal 8 m away and a
// person walks the same way at 0.9 m/s from 2.5 m behind, faster than the robot's 0.5 m/s, and does not give way.
// The simulator's people do not react, so the robot must leave the person's lane. Returns the smallest gap while
// the robot was commanded to move, the smallest gap overall [m], and the lateral offset [m] of the first yield's
// end from the person's lane centre (NaN if it never yielded).
struct OvertakenRun {
  double min_gap = std::numeric_limits<double>::infinity();
  double first_yield_offset = std::numeric_limits<double>::quiet_NaN();
};

OvertakenRun RunOvertaken(double person_y) {
  const double kRobot = 0.18, kPerson = 0.22, kVx = 0.9, kX0 = -2.5;
  const GridGeometry g = Grid5cm(-4.0, -1.5, 300, 60);
  const std::vector<Segment> walls = {{-9.0, 1.25, 12.0, 1.25}, {-9.0, -1.25, 12.0, -1.25}};
  std::vector<Point2> plan;
  for (int i = 0; i <= 80; ++i) plan.push_back({0.1 * i, 0.0});
  DwaPlanner dwa{DwaConfig()};
  MovingObstacleTracker tracker;
  Pose2 robot{0.0, 0.0, 0.0};
  Velocity vel;
  OvertakenRun run;
  for (int k = 0; k < 300; ++k) {
    const double t = 0.1 * k;
    const Circle person{kX0 + kVx * t, person_y, kPerson};
    const std::vector<Point2> scan = Scan({robot.x, robot.y}, {person}, walls);
    const DwaResult r = TrackAndPlan(t, g, scan, robot, vel, plan, true, &tracker, &dwa);
    vel = r.ok ? r.cmd : Velocity();
    if (r.yielding && std::isnan(run.first_yield_offset)) {
      run.first_yield_offset = std::fabs(r.best_trajectory.back().y - person_y);
    }
    for (int s = 0; s < 10; ++s) {
      const double dt = 0.01, tt = t + s * dt;
      const Pose2 next = Step(robot, vel, dt);
      const double gap_next = std::hypot(next.x - (kX0 + kVx * tt), next.y - person_y) - kRobot - kPerson;
      if (gap_next >= 0.0) robot = next;  // the simulator lets an overlapped robot only increase the gap
      run.min_gap = std::min(run.min_gap, std::hypot(robot.x - (kX0 + kVx * tt), robot.y - person_y) - kRobot - kPerson);
    }
    if (kX0 + kVx * t > robot.x + 3.0) break;  // he has passed
  }
  return run;
}

TEST(MovingObstacleTracker, AFasterWalkerFromBehindIsLetPastByLeavingHisLane) {
  for (double person_y : {0.0, 0.15, -0.15}) {
    const OvertakenRun run = RunOvertaken(person_y);
    EXPECT_GT(run.min_gap, 0.0) << "person at y " << person_y;
    // Out of his lane: the yield's end is further from his lane's centre than robot + person radii (0.22 + 0.22).
    ASSERT_FALSE(std::isnan(run.first_yield_offset)) << "person at y " << person_y << ": never yielded";
    EXPECT_GT(run.first_yield_offset, 0.44) << "person at y " << person_y;
  }
}

TEST(MovingObstacleTracker, AtItsGoalTheRobotStepsOutOfAFasterWalkersLaneInsteadOfRunningAhead) {
  // The robot stands at its goal in a 2.5 m corridor facing east; a person 2.5 m behind walks east at 0.9 m/s.
  // Running ahead at 0.5 m/s keeps more than mover_comfort from him for the 3 s horizon, and so, with the gap
  // capped at mover_comfort, tied with stepping aside; he catches up after the horizon (imvs_office, session 5).
  const GridGeometry g = Grid5cm(-4.0, -1.5, 160, 60);
  const CostGrid grid = CorridorCosts(g, {});
  for (double person_y : {0.0, 0.15, -0.15}) {
    DwaPlanner dwa{DwaConfig()};
    const MovingObstacle walker{-2.5, person_y, 0.9, 0.0, 0.22};
    dwa.SetMovers({walker});
    const DwaResult r = dwa.ComputeVelocity(grid, {0.0, 0.0, 0.0}, {}, {{0.0, 0.0}}, 0.0);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(r.yielding) << "person at y " << person_y;
    bool rejected = false;
    // The gap of the yield's end to his lane (as DWA's arc scoring measures it): positive = out of his way.
    EXPECT_GT(dwa.MoverGap(r.best_trajectory, &rejected), 0.0) << "person at y " << person_y << ", cmd " << r.cmd.v
                                                               << " m/s " << r.cmd.w << " rad/s";
  }
}

// imvs_office session 6, goal 29: the robot crossed the 2.5 m corridor northwards at 0.175 m/s after two yields and
// was walked into from the side by a person walking its lane at 0.9 m/s. Closed loop: the robot starts at the
// corridor's south side facing north, its goal 1.6 m across at the north side; a walker comes along the corridor
// from x0 at 0.9 m/s on lane y_lane and does not give way. Returns the smallest robot-walker gap [m] (the robot
// standing or moving) and whether the robot got to its goal.
struct CrossingRun {
  double min_gap = std::numeric_limits<double>::infinity();
  bool arrived = false;
};

CrossingRun RunCrossing(const DwaConfig& config, double x0, double y_lane, double vx) {
  const double kRobot = 0.18, kPerson = 0.22;
  const GridGeometry g = Grid5cm(-2.0, -1.5, 80, 60);
  const std::vector<Segment> walls = {{-9.0, 1.25, 9.0, 1.25}, {-9.0, -1.25, 9.0, -1.25}};
  std::vector<Point2> plan;
  for (int i = 0; i <= 16; ++i) plan.push_back({0.0, -0.8 + 0.1 * i});
  DwaPlanner dwa(config);
  MovingObstacleTracker tracker;
  Pose2 robot{0.0, -0.8, M_PI / 2};
  Velocity vel;
  CrossingRun run;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.1 * k;
    const Circle person{x0 + vx * t, y_lane, kPerson};
    const std::vector<Point2> scan = Scan({robot.x, robot.y}, {person}, walls);
    const DwaResult r = TrackAndPlan(t, g, scan, robot, vel, plan, true, &tracker, &dwa);
    if (r.goal_reached) run.arrived = true;
    vel = r.ok ? r.cmd : Velocity();
    for (int s = 0; s < 10; ++s) {
      const double dt = 0.01, tt = t + s * dt;
      const Pose2 next = Step(robot, vel, dt);
      const double gap_next = std::hypot(next.x - (x0 + vx * tt), next.y - y_lane) - kRobot - kPerson;
      if (gap_next >= 0.0) robot = next;  // the simulator stops a robot at contact; the walker walks on
      run.min_gap = std::min(run.min_gap, std::hypot(robot.x - (x0 + vx * tt), robot.y - y_lane) - kRobot - kPerson);
    }
  }
  return run;
}

TEST(MovingObstacleTracker, CrossingACorridorTheRobotKeepsOutOfAWalkersLane) {
  int contacts = 0, arrived = 0, runs = 0;
  for (double y_lane : {0.0, 0.35, -0.35}) {
    for (double x0 : {-4.0, -3.5, -3.0, -2.5, -2.0, 2.0, 2.5, 3.0, 3.5, 4.0}) {
      const CrossingRun run = RunCrossing(DwaConfig(), x0, y_lane, x0 < 0.0 ? 0.9 : -0.9);
      ++runs;
      contacts += run.min_gap < 0.01;
      arrived += run.arrived;
    }
  }
  EXPECT_EQ(contacts, 0);
  EXPECT_EQ(arrived, runs);  // and it does get across
}

// imvs_office session 7 (rtf 1.0 run, goal 4): the robot drove west along the corridor in the lane of a 0.9 m/s
// walker behind it, to a goal in that lane; he stayed in the lidar's 40 deg dead angle for 7.7 s, was forgotten
// after max_coast (2 s) and walked into its back. Closed loop: the robot drives east at 0.5 m/s along his lane in a
// 2.5 m corridor to its goal 6 m away on that lane; he walks 4.5 m behind at 0.9 m/s and is seen only for the first
// 0.9 s (the robot was turning), then hides in the dead angle. Returns the smallest gap [m].
double RunOvertakenInTheDeadAngle(const MovingObstacleConfig& tracking, double person_y) {
  const double kRobot = 0.18, kPerson = 0.22, kVx = 0.9, kX0 = -4.5, kDead = 20.0 * M_PI / 180.0;
  const GridGeometry g = Grid5cm(-6.0, -1.5, 300, 60);
  const std::vector<Segment> walls = {{-9.0, 1.25, 12.0, 1.25}, {-9.0, -1.25, 12.0, -1.25}};
  std::vector<Point2> plan;
  for (int i = 0; i <= 60; ++i) plan.push_back({0.1 * i, person_y});
  DwaPlanner dwa{DwaConfig()};
  MovingObstacleTracker tracker(tracking);
  Pose2 robot{0.0, person_y, 0.0};
  Velocity vel{0.5, 0.0};
  double min_gap = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 250; ++k) {
    const double t = 0.1 * k;
    const Circle person{kX0 + kVx * t, person_y, kPerson};
    std::vector<Point2> scan = Scan({robot.x, robot.y}, {person}, walls);
    for (int i = 0; i < 360 && t >= 0.9; ++i) {  // the mount column behind the lidar
      const double a = -M_PI + i * M_PI / 180.0 - robot.yaw - M_PI;
      if (std::fabs(std::atan2(std::sin(a), std::cos(a))) < kDead) scan[i] = {std::nan(""), std::nan("")};
    }
    const DwaResult r = TrackAndPlan(t, g, scan, robot, vel, plan, true, &tracker, &dwa);
    vel = r.ok ? r.cmd : Velocity();
    const auto walker = [&](double tt) { return Point2{kX0 + kVx * tt, person_y}; };
    min_gap = std::min(min_gap, StepBesideAWalker(&robot, vel, t, walker, kRobot, kPerson));
    if (kX0 + kVx * t > robot.x + 3.0) break;  // he has passed
  }
  return min_gap;
}

TEST(MovingObstacleTracker, AFasterWalkerInTheDeadAngleIsPredictedUntilHeCatchesUp) {
  MovingObstacleConfig forgetful;
  forgetful.max_coast_blind = forgetful.max_coast;  // before session 7: forgotten 2 s after he was last seen
  int contacts_forgetful = 0;
  for (double person_y : {0.0, 0.3, -0.3}) {
    EXPECT_GT(RunOvertakenInTheDeadAngle(MovingObstacleConfig(), person_y), 0.01) << "person at y " << person_y;
    contacts_forgetful += RunOvertakenInTheDeadAngle(forgetful, person_y) < 0.01;
  }
  EXPECT_GT(contacts_forgetful, 0);
}

TEST(MovingObstacleTracker, ABumperContactWhereAMoverIsIsNotAnObstacle) {
  // The robot at the origin facing east; its centre bumper's three marks 0.21 m out, at 0 and +-20 deg.
  std::vector<Point2> marks;
  for (double a : {-M_PI / 9.0, 0.0, M_PI / 9.0}) marks.push_back({0.21 * std::cos(a), 0.21 * std::sin(a)});
  // A person who walked into the front: his tracked centroid is the visible arc, a little in front of the contact.
  const MovingObstacle person{0.3, 0.0, -0.9, 0.0, 0.22};
  EXPECT_TRUE(ContactsNotOnMovers(marks, {person}, 0.15).empty());
  // Glass (no mover there) and a person walking by 1 m to the side: every mark stays.
  EXPECT_EQ(ContactsNotOnMovers(marks, {}, 0.15).size(), 3u);
  EXPECT_EQ(ContactsNotOnMovers(marks, {{0.2, 1.0, 0.9, 0.0, 0.22}}, 0.15).size(), 3u);
  // A person grazing the left edge explains the left mark only.
  const std::vector<Point2> kept = ContactsNotOnMovers(marks, {{0.2, 0.27, 0.0, 0.9, 0.22}}, 0.0);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_LT(kept[0].y, 0.0);
  EXPECT_NEAR(kept[1].y, 0.0, 1e-9);
}

TEST(MovingObstacleTracker, ABumperContactTheLidarSeesIsNotMarked) {
  // The robot at the origin facing east; its centre bumper's three marks 0.21 m out, at 0 and +-20 deg.
  std::vector<Point2> marks;
  for (double a : {-M_PI / 9.0, 0.0, M_PI / 9.0}) marks.push_back({0.21 * std::cos(a), 0.21 * std::sin(a)});
  // A person who had paused and stepped off into the robot (no tracked mover yet): her front touches the body.
  const std::vector<Point2> person = Scan({0.0, 0.0}, {{0.41, 0.0, 0.22}}, {});
  EXPECT_TRUE(ContactsNotSeen(marks, person, 0.1).empty());
  // Glass (no echo), or a wall 0.3 m beyond the low box the bumper felt: every mark stays.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ContactsNotSeen(marks, std::vector<Point2>(360, Point2{nan, nan}), 0.1).size(), 3u);
  EXPECT_EQ(ContactsNotSeen(marks, Scan({0.0, 0.0}, {}, {{0.5, -2.0, 0.5, 2.0}}), 0.1).size(), 3u);
  // A person grazing the left side only: the right and middle marks stay.
  const std::vector<Point2> kept = ContactsNotSeen(marks, Scan({0.0, 0.0}, {{0.2, 0.38, 0.22}}, {}), 0.1);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_LT(kept[0].y, 0.0);
  EXPECT_NEAR(kept[1].y, 0.0, 1e-9);
}

TEST(MovingObstacleTracker, WithoutYieldingTheStandingRobotIsWalkedInto) {
  DwaConfig standing;
  standing.evade_horizon = 0.0;  // no mover can reach the robot within 0 s: it never yields
  int contacts = 0;
  for (double person_y : {0.0, 0.25, -0.2}) contacts += RunStandingEncounter(standing, person_y, -0.9) < 0.01;
  EXPECT_EQ(contacts, 3);
}

}  // namespace
}  // namespace iana_move_base
