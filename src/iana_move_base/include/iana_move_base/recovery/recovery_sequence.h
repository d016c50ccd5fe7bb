// Recovery behaviours in move_base's default order, and the in-place rotation they use.
#ifndef IANA_MOVE_BASE_RECOVERY_RECOVERY_SEQUENCE_H_
#define IANA_MOVE_BASE_RECOVERY_RECOVERY_SEQUENCE_H_

#include <string>
#include <vector>

namespace iana_move_base {

enum class RecoveryKind { kConservativeReset, kRotate, kAggressiveReset };

struct RecoveryStep {
  RecoveryKind kind;
  std::string name;
  double reset_distance = 0.0;  // [m] side of the square around the robot that keeps its obstacles (resets)
};

struct RecoveryConfig {
  bool recovery_behavior_enabled = true;
  bool clearing_rotation_allowed = true;  // false: skip the rotations (e.g. a robot that must not spin)
  double conservative_reset_dist = 3.0;   // [m]
  double aggressive_reset_dist = 0.8;     // [m] 4 x circumscribed radius 0.2 m (move_base's rule)
};

// Walks conservative reset -> rotate -> aggressive reset -> rotate; then reports exhaustion.
class RecoverySequence {
 public:
  explicit RecoverySequence(const RecoveryConfig& config);
  // The next behaviour to run; false when all have been tried (the caller aborts the goal).
  bool Next(RecoveryStep* step);
  // Back to the first behaviour: the robot made progress again.
  void Reset() { index_ = 0; }
  size_t tried() const { return index_; }
  const std::vector<RecoveryStep>& steps() const { return steps_; }

 private:
  std::vector<RecoveryStep> steps_;
  size_t index_ = 0;
};

// Turns the robot one full turn in place (rotate_recovery): fed the yaw each cycle, it returns the angular
// velocity [rad/s] and says when the turn is complete.
class RotateInPlace {
 public:
  RotateInPlace(double max_vel, double min_vel, double acc_lim) : max_vel_(max_vel), min_vel_(min_vel), acc_(acc_lim) {}
  void Start(double yaw);
  // Angular velocity command for the current yaw [rad]; 0 and done() once a full turn is behind.
  double Update(double yaw);
  bool done() const { return done_; }
  double turned() const { return turned_; }

 private:
  double max_vel_, min_vel_, acc_;
  double last_yaw_ = 0.0;
  double turned_ = 0.0;
  bool done_ = true;
};

}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_RECOVERY_RECOVERY_SEQUENCE_H_
