// Test helper: a polygon world of line segments and an ideal range finder in it.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "iana_slam_cpp/slam/pose2.h"
#include "iana_slam_cpp/slam/range_scan.h"

namespace iana_slam_cpp {
namespace test {

struct Segment {
  double x0, y0, x1, y1;
};

// A 20 m x 12 m room with an inner block (so a robot can drive a loop around it) and a few
// boxes and a diagonal wall that make every place distinguishable.
inline std::vector<Segment> LoopWorld() {
  std::vector<Segment> w;
  auto box = [&w](double x0, double y0, double x1, double y1) {
    w.push_back({x0, y0, x1, y0});
    w.push_back({x1, y0, x1, y1});
    w.push_back({x1, y1, x0, y1});
    w.push_back({x0, y1, x0, y0});
  };
  box(-10, -6, 10, 6);     // outer walls
  box(-6, -2.5, 6, 2.5);   // inner block
  box(-9, 4.2, -8.2, 5);   // boxes in the corridor
  box(3, -5.5, 3.6, -4.9);
  box(8.4, -1, 9.2, 0.5);
  w.push_back({-9.5, -3.5, -7.5, -5.5});  // diagonal wall
  w.push_back({7.5, 3.2, 9.5, 5.5});
  // Pillars of different widths along the outer walls so no corridor stretch is featureless.
  for (int i = 0; i < 7; ++i) {
    const double x = -7.0 + 2.3 * i, d = 0.2 + 0.05 * i;
    box(x, 6.0 - d, x + d, 6.0);
    box(x + 1.0, -6.0, x + 1.0 + d, -6.0 + d);
  }
  for (int i = 0; i < 3; ++i) {
    const double y = -1.5 + 1.6 * i, d = 0.25 + 0.05 * i;
    box(-10.0, y, -10.0 + d, y + d);
    box(10.0 - d, y + 0.7, 10.0, y + 0.7 + d);
  }
  return w;
}

inline double CastRay(const std::vector<Segment>& world, double ox, double oy, double angle, double max_range) {
  const double dx = std::cos(angle), dy = std::sin(angle);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : world) {
    const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
    const double denom = dx * ey - dy * ex;
    if (std::abs(denom) < 1e-12) continue;
    const double t = ((s.x0 - ox) * ey - (s.y0 - oy) * ex) / denom;
    const double u = ((s.x0 - ox) * dy - (s.y0 - oy) * dx) / denom;
    if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
  }
  return best <= max_range ? best : std::numeric_limits<double>::infinity();
}

// A 360-beam scan from a sensor at `pose`; beyond max_range the reading is inf.
inline slam::RangeScan SimulateScan(const std::vector<Segment>& world, const slam::Pose2& pose, int beams = 360,
                                    double max_range = 12.0) {
  slam::RangeScan scan;
  scan.angle_min = -M_PI;
  scan.angle_increment = 2.0 * M_PI / beams;
  scan.range_min = 0.1;
  scan.range_max = max_range;
  for (int i = 0; i < beams; ++i) {
    const double a = pose.theta + scan.angle_min + i * scan.angle_increment;
    scan.ranges.push_back(static_cast<float>(CastRay(world, pose.x, pose.y, a, max_range)));
  }
  return scan;
}

}  // namespace test
}  // namespace iana_slam_cpp
