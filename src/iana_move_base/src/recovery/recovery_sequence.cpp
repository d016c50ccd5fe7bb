#include "iana_move_base/recovery/recovery_sequence.h"

#include <algorithm>
#include <cmath>

namespace iana_move_base {

RecoverySequence::RecoverySequence(const RecoveryConfig& config) {
  if (!config.recovery_behavior_enabled) return;
  steps_.push_back({RecoveryKind::kConservativeReset, "conservative_reset", config.conservative_reset_dist});
  if (config.clearing_rotation_allowed) steps_.push_back({RecoveryKind::kRotate, "rotate_recovery", 0.0});
  steps_.push_back({RecoveryKind::kAggressiveReset, "aggressive_reset", config.aggressive_reset_dist});
  if (config.clearing_rotation_allowed) steps_.push_back({RecoveryKind::kRotate, "rotate_recovery", 0.0});
}

bool RecoverySequence::Next(RecoveryStep* step) {
  if (index_ >= steps_.size()) return false;
  *step = steps_[index_++];
  return true;
}

void RotateInPlace::Start(double yaw) {
  last_yaw_ = yaw;
  turned_ = 0.0;
  done_ = false;
}

double RotateInPlace::Update(double yaw) {
  if (done_) return 0.0;
  // Count only progress in the turning direction (+z), so that jitter cannot end the turn early.
  const double d = std::atan2(std::sin(yaw - last_yaw_), std::cos(yaw - last_yaw_));
  last_yaw_ = yaw;
  turned_ += d;
  const double left = 2.0 * M_PI - turned_;
  if (left <= 0.0) {
    done_ = true;
    return 0.0;
  }
  return std::max(min_vel_, std::min(max_vel_, std::sqrt(2.0 * acc_ * left)));
}

}  // namespace iana_move_base
