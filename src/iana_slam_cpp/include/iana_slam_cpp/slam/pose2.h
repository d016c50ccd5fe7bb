// Rigid 2D transform (SE(2)) used everywhere in the SLAM core: x, y [m], theta [rad].
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace iana_slam_cpp {
namespace slam {

// Wraps an angle [rad] into (-pi, pi].
inline double NormalizeAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Pose2() = default;
  Pose2(double x_in, double y_in, double theta_in) : x(x_in), y(y_in), theta(theta_in) {}

  // this ⊕ other: other expressed in this frame, result in the parent frame.
  Pose2 operator*(const Pose2& o) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return Pose2(x + c * o.x - s * o.y, y + s * o.x + c * o.y, NormalizeAngle(theta + o.theta));
  }
  Eigen::Vector2d operator*(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return Eigen::Vector2d(x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y());
  }
  Pose2 Inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return Pose2(-c * x - s * y, s * x - c * y, NormalizeAngle(-theta));
  }
  Eigen::Vector2d Translation() const { return Eigen::Vector2d(x, y); }
};

// The motion from a to b expressed in a's frame: a⁻¹ ⊕ b.
inline Pose2 Between(const Pose2& a, const Pose2& b) { return a.Inverse() * b; }

}  // namespace slam
}  // namespace iana_slam_cpp
