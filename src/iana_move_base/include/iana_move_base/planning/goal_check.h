// Checks on a goal pose before any planning: finite numbers and a usable orientation.
#ifndef IANA_MOVE_BASE_PLANNING_GOAL_CHECK_H_
#define IANA_MOVE_BASE_PLANNING_GOAL_CHECK_H_

#include <cmath>
#include <string>

namespace iana_move_base {

// Empty if the pose can be used as a goal, else the reason. Position [m], orientation as a quaternion;
// an all-zero quaternion (an unset orientation) is rejected rather than guessed.
inline std::string CheckGoalPose(double x, double y, double z, double qx, double qy, double qz, double qw) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return "goal position is not finite (NaN/inf)";
  if (!std::isfinite(qx) || !std::isfinite(qy) || !std::isfinite(qz) || !std::isfinite(qw)) {
    return "goal orientation is not finite (NaN/inf)";
  }
  const double norm = std::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
  if (std::fabs(norm - 1.0) > 1e-2) return "goal orientation is not a unit quaternion (norm " + std::to_string(norm) + ")";
  // A planar robot can only reach orientations about z; a tilted goal is a client bug.
  const double tilt = 2.0 * std::sqrt(qx * qx + qy * qy);
  if (tilt > 1e-2) return "goal orientation is not a rotation about z";
  return std::string();
}

// Yaw [rad] of a unit quaternion about z.
inline double YawOf(double qx, double qy, double qz, double qw) {
  return std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
}

}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_PLANNING_GOAL_CHECK_H_
