// Dynamic Window Approach local planner for a differential-drive (non-holonomic) base: samples (v, w)
// reachable within one control period, forward-simulates each arc and scores it against the local costmap
// and the global plan (Fox, Burgard, Thrun 1997; scoring as in ROS dwa_local_planner).
#ifndef IANA_MOVE_BASE_PLANNING_DWA_PLANNER_H_
#define IANA_MOVE_BASE_PLANNING_DWA_PLANNER_H_

#include <string>
#include <vector>

#include "iana_move_base/costmap/grid.h"
#include "iana_move_base/planning/global_planner.h"
#include "iana_move_base/planning/moving_obstacles.h"

namespace iana_move_base {

struct Pose2 {
  double x = 0.0, y = 0.0, yaw = 0.0;  // [m, m, rad]
};

struct DwaConfig {
  // Kobuki limits (kobuki: 0.7 m/s, ~3 rad/s hardware; turtlebot caps at 0.5 m/s).
  double max_vel_x = 0.5;        // [m/s]
  double min_vel_x = 0.0;        // [m/s] no reversing: the lidar is the only sensor behind the robot
  double max_vel_theta = 2.0;    // [rad/s]
  double min_in_place_vel_theta = 0.4;  // [rad/s] slower in-place turns do not overcome Kobuki's friction
  double acc_lim_x = 1.0;        // [m/s^2]
  double acc_lim_theta = 2.0;    // [rad/s^2]
  double sim_time = 1.5;         // [s] forward simulation horizon
  double sim_granularity = 0.025;  // [m] spacing of the collision checks along an arc
  int vx_samples = 6;
  int vth_samples = 20;
  double control_period = 0.1;   // [s] the dynamic window spans what is reachable in one period
  // Score = path_distance_bias * d_path [m] + goal_distance_bias * d_goal [m] + occdist_scale * max cost.
  double path_distance_bias = 32.0;
  double goal_distance_bias = 24.0;
  double occdist_scale = 0.02;
  double forward_point_distance = 0.325;  // [m] the goal distance is scored at this point ahead of the robot
  double xy_goal_tolerance = 0.08;    // [m]
  double yaw_goal_tolerance = 0.15;   // [rad]
  double stopped_vel_trans = 0.05;    // [m/s] slower counts as stopped (before turning to the goal yaw)
  // [rad/s] the goal counts as reached only once the in-place turn is slower than this inside the yaw tolerance:
  // success declared while still turning let the robot turn on (braking, pose latency) and end 0.19-0.22 rad
  // off in three session-7 goals (tolerance 0.15 rad).
  double stopped_vel_rot = 0.1;
  // Moving obstacles (SetMovers), predicted at constant velocity. An arc is rejected if the robot's disc
  // (robot_radius) comes within mover_clearance of a mover's disc at the same time within sim_time. The arc's
  // end is also scored against each mover's lane, the stretch it will walk within mover_horizon: mover_scale
  // per metre of gap below mover_comfort. The simulator's people, like many real ones, do not give way; a
  // robot that only avoids the time-coincident contact slows down in the lane (slower arcs end the contact
  // later, beyond the horizon) and is walked into; scoring the lane makes it step aside early, and only lateral
  // distance lowers that score.
  double robot_radius = 0.22;      // [m] inscribed radius (footprint + padding)
  double mover_clearance = 0.10;   // [m]
  double mover_horizon = 4.0;      // [s]
  double mover_comfort = 0.6;      // [m]
  double mover_scale = 200.0;      // [1/m]
  // Yielding. The people do not give way, so a robot standing in a lane is walked into. When a mover's predicted
  // disc reaches the standing robot's within evade_horizon and no scored arc keeps clear of it (or the robot is
  // at its goal), the robot takes the collision-free motion whose arc, held at its end, keeps the largest gap to
  // every mover over evade_horizon, reversing at up to evade_vel_x only here (the lidar is blind behind).
  double evade_vel_x = 0.15;       // [m/s] 0: no reversing
  double evade_horizon = 3.0;      // [s]
};

struct Velocity {
  double v = 0.0;  // [m/s]
  double w = 0.0;  // [rad/s]
};

struct DwaResult {
  bool ok = false;
  std::string error;
  Velocity cmd;
  bool goal_reached = false;  // within both tolerances: the caller stops and reports success
  bool rotating_to_goal = false;  // within xy tolerance, turning in place to the goal yaw
  // No arc was left only because of predicted moving obstacles: the caller stops and waits for them to pass
  // rather than running recoveries (a rotate recovery would turn the robot in a walking person's way).
  bool blocked_by_movers = false;
  // The command steps out of a mover's predicted path (see DwaConfig::evade_*); blocked_by_movers is set too.
  bool yielding = false;
  int evaluated = 0;
  int collision_free = 0;
  std::vector<Pose2> best_trajectory;
};

class DwaPlanner {
 public:
  explicit DwaPlanner(const DwaConfig& config) : config_(config) {}
  // One control step. `plan` is the global plan in the costmap's frame; `goal_yaw` [rad] the final heading.
  DwaResult ComputeVelocity(const CostGrid& costmap, const Pose2& pose, const Velocity& current,
                            const std::vector<Point2>& plan, double goal_yaw);
  // Forward-simulates (v, w) from `pose` for sim_time; false if any pose lands on a cell >= kInscribed
  // or outside the costmap. max_cost gets the highest cell cost met.
  bool Simulate(const CostGrid& costmap, const Pose2& pose, const Velocity& vel, std::vector<Pose2>* traj,
                int* max_cost) const {
    return SimulateFor(config_.sim_time, costmap, pose, vel, traj, max_cost);
  }
  bool SimulateFor(double duration, const CostGrid& costmap, const Pose2& pose, const Velocity& vel,
                   std::vector<Pose2>* traj, int* max_cost) const;
  // Per cell of the costmap given to the next calls: nonzero where something was ever observed
  // (LayeredCostmap::observed). Reversing arcs may only pass observed cells: behind the robot is the lidar's
  // dead angle, and a costmap that calls unseen cells free would let the robot back into a wall it never saw.
  // nullptr (or a size that does not match the costmap): every cell counts as observed.
  void SetObserved(const std::vector<uint8_t>* observed) { observed_ = observed; }
  // Moving obstacles in the costmap's frame for the next ComputeVelocity calls (empty: none).
  void SetMovers(const std::vector<MovingObstacle>& movers) { movers_ = movers; }
  // Smallest gap [m] between the robot's disc at the end of `traj` (poses sim_time / (size - 1) apart) and the
  // movers' lanes; +inf without movers. `*rejected`: along `traj` the robot comes within mover_clearance of a
  // mover's predicted disc (or, if it already was at the start, closer than it was).
  double MoverGap(const std::vector<Pose2>& traj, bool* rejected) const;
  // Smallest gap [m] between the robot's disc at `end` and the movers' lanes (the stretch each walks within
  // mover_horizon); +inf without movers.
  double LaneGap(const Pose2& end) const;
  // Smallest gap [m] between the robot's disc and any mover's predicted disc over [0, horizon], the robot following
  // `traj` (poses `duration` / (size - 1) apart) and then standing at its end; +inf without movers.
  double PredictedGap(const std::vector<Pose2>& traj, double duration, double horizon) const;
  // Forgets the latched "goal position reached" state (new goal).
  void Reset() {
    xy_reached_ = false;
    turn_latch_ = 0;
  }
  const DwaConfig& config() const { return config_; }
  // Distance [m] from every cell of `costmap` to the cell of `target`, travelling around obstacles
  // (8-connected, octile steps); cells in the inscribed zone cost kInscribedDetour times their length, lethal
  // and unknown cells are impassable (infinity). Recomputed by ComputeVelocity each cycle; public for tests.
  const std::vector<float>& GoalDistanceField(const CostGrid& costmap, const Point2& target);
  static constexpr float kInscribedDetour = 10.0f;

 private:
  // True if the forward point (fx, fy) [m] lies in an obstacle's inscribed zone, on one, or off the costmap.
  bool FacesAnObstacle(const CostGrid& costmap, double fx, double fy) const;
  // Goal distance [m] of point (x, y): around obstacles, or straight when close to the target.
  double GoalDistance(const CostGrid& costmap, const Point2& target, double x, double y) const;
  // Fills `result` with a yielding command and returns true if a mover threatens the robot standing at `pose`
  // and some motion keeps a larger gap to the movers than standing (and than `gap_to_beat`); ties go to the
  // motion closest to `preferred`.
  bool Yield(const CostGrid& costmap, const Pose2& pose, const Velocity& current, double gap_to_beat,
             const Velocity& preferred, DwaResult* result) const;

  DwaConfig config_;
  std::vector<MovingObstacle> movers_;
  const std::vector<uint8_t>* observed_ = nullptr;
  bool xy_reached_ = false;
  int turn_latch_ = 0;  // direction (+1 left, -1 right) of the last in-place turn, 0 once the robot has moved
  Pose2 turn_latch_pose_;
  std::vector<float> field_;
  std::vector<std::pair<float, int>> heap_;
};

}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_PLANNING_DWA_PLANNER_H_
