// The move_base node: action server, planning/control/recovery state machine, services and topics.
#ifndef IANA_MOVE_BASE_ROS_MOVE_BASE_ROS_H_
#define IANA_MOVE_BASE_ROS_MOVE_BASE_ROS_H_

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <iana_msgs/BumperEvent.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <string>
#include <vector>

#include "costmap_ros.h"
#include "iana_move_base/planning/dwa_planner.h"
#include "iana_move_base/planning/global_planner.h"
#include "iana_move_base/planning/moving_obstacles.h"
#include "iana_move_base/recovery/recovery_sequence.h"

namespace iana_move_base {

class MoveBaseRos {
 public:
  MoveBaseRos(ros::NodeHandle& nh, ros::NodeHandle& pnh);

 private:
  enum class State { kIdle, kWaitingForMap, kPlanning, kControlling, kClearing };

  struct Params {
    double controller_frequency = 10.0;  // [Hz]
    double planner_frequency = 1.0;      // [Hz] re-planning while driving; 0 = only when needed
    double controller_patience = 3.0;    // [s]
    double planner_patience = 5.0;       // [s]
    double oscillation_timeout = 10.0;   // [s] 0 = off
    double oscillation_distance = 0.2;   // [m]
    double scan_timeout = 0.5;           // [s] no scan for longer: stop the robot
    double scan_abort_timeout = 10.0;    // [s] no scan for longer: abort the goal
    double map_timeout = 30.0;           // [s] waiting for a first map before aborting the goal
    double tf_timeout = 5.0;             // [s] no robot pose for longer: abort
    bool abort_if_unreachable_in_map = true;
    double rotate_max_vel = 1.0, rotate_min_vel = 0.4, rotate_acc = 2.0;  // [rad/s], [rad/s^2]
    double mover_wait_timeout = 20.0;    // [s] waiting for moving obstacles to pass before recoveries
  };

  void OnGoal();
  void OnPreempt();
  void OnSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& goal);
  void OnScan(const sensor_msgs::LaserScan::ConstPtr& scan);
  void OnOdom(const nav_msgs::Odometry::ConstPtr& odom);
  void OnBumper(const iana_msgs::BumperEvent::ConstPtr& event);
  bool OnMakePlan(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res);
  bool OnClearCostmaps(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  void ControlCycle(const ros::TimerEvent&);

  bool RobotPose(const std::string& frame, Pose2* pose) const;
  bool ToFrame(const geometry_msgs::PoseStamped& in, const std::string& frame, geometry_msgs::PoseStamped* out,
               std::string* error) const;
  PlanResult MakePlan(const Pose2& start, double goal_x, double goal_y);
  void PublishPlan(const std::vector<Point2>& path, double goal_yaw);
  void StartRecoveryOrAbort(const std::string& why);
  void Abort(const std::string& why);
  void Stop();
  void PublishVelocity(double v, double w);

  Params params_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  std::unique_ptr<CostmapRos> global_costmap_, local_costmap_;
  std::unique_ptr<GlobalPlanner> planner_;
  std::unique_ptr<DwaPlanner> dwa_;
  MovingObstacleTracker tracker_;
  bool track_movers_ = true;
  double mover_map_gate_ = 0.12;  // [m] an echo this close to a map obstacle counts as on the map
  std::vector<bool> on_map_;
  ros::Time waiting_for_movers_since_;
  RecoveryConfig recovery_config_;
  std::unique_ptr<RecoverySequence> recoveries_;
  std::unique_ptr<RotateInPlace> rotation_;
  RecoveryStep current_recovery_;
  std::string base_frame_;

  actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction> server_;
  ros::Publisher cmd_pub_, plan_pub_, goal_pub_, action_goal_pub_, local_plan_pub_;
  ros::Subscriber simple_goal_sub_, scan_sub_, odom_sub_, bumper_sub_;
  // [m] beyond a tracked mover's radius: a bumper contact point this close to it is the mover, not marked
  double bumper_mover_margin_ = 0.15;
  double bumper_echo_margin_ = 0.1;  // [m] a contact point this close to a laser echo is not marked
  // [s] a bumper press this soon after the last forward command is the robot's own push (marked)
  double bumper_forward_window_ = 0.5;
  static constexpr double kDrivingForward = 0.02;  // [m/s] slower counts as not driving forward
  ros::Time last_forward_cmd_;
  double bumper_mark_distance_ = 0.03;  // [m] beyond robot_radius: where a pressed bumper's obstacle is marked
  ros::ServiceServer make_plan_srv_, clear_srv_;
  ros::Timer control_timer_;

  State state_ = State::kIdle;
  geometry_msgs::PoseStamped goal_;  // in the global frame
  double goal_yaw_ = 0.0;
  std::vector<Point2> plan_;         // global frame
  std::string last_error_;
  ros::Time goal_start_, last_valid_plan_, last_valid_control_, last_plan_attempt_, last_oscillation_reset_;
  ros::Time last_scan_received_, last_pose_ok_;
  Pose2 oscillation_pose_;
  Velocity odom_velocity_;
  bool have_odom_ = false;
  bool scan_warned_ = false;
};

}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_ROS_MOVE_BASE_ROS_H_
