// Test and benchmark support (no gtest): a 2D world of circles (people) and segments (walls) seen by a 360-beam
// lidar, and the unicycle base stepped through it, for closed loops of tracker + DWA.
#ifndef IANA_MOVE_BASE_TEST_CLOSED_LOOP_H_
#define IANA_MOVE_BASE_TEST_CLOSED_LOOP_H_

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "iana_move_base/planning/dwa_planner.h"

namespace iana_move_base {
namespace test_support {

struct Circle {
  double x, y, r;
};
struct Segment {
  double x0, y0, x1, y1;
};

// 360 beams of 1 degree from `sensor` (beam 0 at -pi, like the RPLidar driver), first hit on circles and segments
// within 6 m; NaN x where nothing is hit.
inline std::vector<Point2> Scan(const Point2& sensor, const std::vector<Circle>& circles,
                                const std::vector<Segment>& segs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Point2> points(360, Point2{nan, nan});
  for (int i = 0; i < 360; ++i) {
    const double a = -M_PI + i * M_PI / 180.0, dx = std::cos(a), dy = std::sin(a);
    double best = 6.0;
    for (const Circle& c : circles) {
      const double fx = sensor.x - c.x, fy = sensor.y - c.y;
      const double b = fx * dx + fy * dy, cc = fx * fx + fy * fy - c.r * c.r, disc = b * b - cc;
      if (disc < 0.0) continue;
      const double t = -b - std::sqrt(disc);
      if (t > 0.0) best = std::min(best, t);
    }
    for (const Segment& s : segs) {
      const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
      const double den = dx * ey - dy * ex;
      if (std::fabs(den) < 1e-12) continue;
      const double t = ((s.x0 - sensor.x) * ey - (s.y0 - sensor.y) * ex) / den;
      const double u = ((s.x0 - sensor.x) * dy - (s.y0 - sensor.y) * dx) / den;
      if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
    }
    if (best < 6.0) points[i] = {sensor.x + best * dx, sensor.y + best * dy};
  }
  return points;
}

// A 5 cm grid of width x height cells with its corner at (origin_x, origin_y) [m].
inline GridGeometry Grid5cm(double origin_x, double origin_y, int width, int height) {
  GridGeometry g;
  g.resolution = 0.05;
  g.origin_x = origin_x;
  g.origin_y = origin_y;
  g.width = width;
  g.height = height;
  return g;
}

// The unicycle base after dt s at velocity vel.
inline Pose2 Step(const Pose2& robot, const Velocity& vel, double dt) {
  Pose2 next = robot;
  next.x += vel.v * dt * std::cos(robot.yaw);
  next.y += vel.v * dt * std::sin(robot.yaw);
  next.yaw += vel.w * dt;
  return next;
}

// One control period (10 steps of 0.01 s from time t) of the robot at `vel` beside a person whose centre is
// walker(time): the simulator's people walk on through a standing robot, a moving robot is stopped at contact.
// Returns the smallest gap [m] between the discs (radii robot_r, person_r) during the period.
template <typename Walker>
double StepBesideAWalker(Pose2* robot, const Velocity& vel, double t, const Walker& walker, double robot_r,
                         double person_r) {
  double min_gap = std::numeric_limits<double>::infinity();
  for (int s = 0; s < 10; ++s) {
    const double dt = 0.01;
    const Point2 q = walker(t + s * dt);
    const Pose2 next = Step(*robot, vel, dt);
    if (std::hypot(next.x - q.x, next.y - q.y) - robot_r - person_r >= 0.0) *robot = next;
    min_gap = std::min(min_gap, std::hypot(robot->x - q.x, robot->y - q.y) - robot_r - person_r);
  }
  return min_gap;
}

}  // namespace test_support
}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_TEST_CLOSED_LOOP_H_
