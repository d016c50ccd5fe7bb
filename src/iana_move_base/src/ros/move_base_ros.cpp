#include "move_base_ros.h"

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>
#include <sstream>

#include "iana_move_base/planning/goal_check.h"

namespace iana_move_base {

namespace {

GlobalPlannerConfig ReadPlannerConfig(ros::NodeHandle& pnh) {
  ros::NodeHandle p(pnh, "GlobalPlanner");
  GlobalPlannerConfig c;
  p.param("connectivity", c.connectivity, 8);
  bool use_dijkstra = false;
  p.param("use_dijkstra", use_dijkstra, false);
  c.use_astar = !use_dijkstra;
  p.param("allow_unknown", c.allow_unknown, false);
  p.param("neutral_cost", c.neutral_cost, 50.0);
  p.param("cost_factor", c.cost_factor, 0.8);
  p.param("unknown_cost", c.unknown_cost, 200);
  p.param("smooth_path", c.smooth, true);
  p.param("default_tolerance", c.goal_tolerance, 0.0);
  p.param("landmarks", c.landmarks, 8);
  if (c.connectivity != 4 && c.connectivity != 8) {
    ROS_ERROR("GlobalPlanner/connectivity must be 4 or 8, not %d; using 8", c.connectivity);
    c.connectivity = 8;
  }
  c.unknown_cost = std::max(0, std::min(252, c.unknown_cost));
  if (c.landmarks < 0 || c.landmarks > 8) {
    ROS_ERROR("GlobalPlanner/landmarks must be in [0, 8], not %d; using 8", c.landmarks);
    c.landmarks = 8;
  }
  return c;
}

DwaConfig ReadDwaConfig(ros::NodeHandle& pnh, double controller_frequency) {
  ros::NodeHandle p(pnh, "DWAPlannerROS");
  DwaConfig c;
  p.param("max_vel_x", c.max_vel_x, c.max_vel_x);
  p.param("min_vel_x", c.min_vel_x, c.min_vel_x);
  p.param("max_vel_theta", c.max_vel_theta, c.max_vel_theta);
  p.param("min_in_place_vel_theta", c.min_in_place_vel_theta, c.min_in_place_vel_theta);
  p.param("acc_lim_x", c.acc_lim_x, c.acc_lim_x);
  p.param("acc_lim_theta", c.acc_lim_theta, c.acc_lim_theta);
  p.param("sim_time", c.sim_time, c.sim_time);
  p.param("sim_granularity", c.sim_granularity, c.sim_granularity);
  p.param("vx_samples", c.vx_samples, c.vx_samples);
  p.param("vth_samples", c.vth_samples, c.vth_samples);
  p.param("path_distance_bias", c.path_distance_bias, c.path_distance_bias);
  p.param("goal_distance_bias", c.goal_distance_bias, c.goal_distance_bias);
  p.param("occdist_scale", c.occdist_scale, c.occdist_scale);
  p.param("forward_point_distance", c.forward_point_distance, c.forward_point_distance);
  p.param("xy_goal_tolerance", c.xy_goal_tolerance, c.xy_goal_tolerance);
  p.param("yaw_goal_tolerance", c.yaw_goal_tolerance, c.yaw_goal_tolerance);
  p.param("trans_stopped_vel", c.stopped_vel_trans, c.stopped_vel_trans);
  p.param("rot_stopped_vel", c.stopped_vel_rot, c.stopped_vel_rot);
  p.param("mover_clearance", c.mover_clearance, c.mover_clearance);
  p.param("mover_horizon", c.mover_horizon, c.mover_horizon);
  p.param("mover_comfort", c.mover_comfort, c.mover_comfort);
  p.param("mover_scale", c.mover_scale, c.mover_scale);
  p.param("evade_vel_x", c.evade_vel_x, c.evade_vel_x);
  p.param("evade_horizon", c.evade_horizon, c.evade_horizon);
  if (!(c.evade_vel_x >= 0.0)) {
    ROS_WARN("DWAPlannerROS/evade_vel_x must be >= 0 (a speed); using 0 (no reversing)");
    c.evade_vel_x = 0.0;
  }
  if (!(c.stopped_vel_rot > 0.0 && std::isfinite(c.stopped_vel_rot))) {
    // 0 would wait for an odometry reading of exactly 0 rad/s, i.e. possibly forever.
    ROS_ERROR("DWAPlannerROS/rot_stopped_vel must be a finite speed > 0 rad/s (got %f); using 0.1", c.stopped_vel_rot);
    c.stopped_vel_rot = 0.1;
  }
  if (c.min_vel_x < 0.0) {
    ROS_WARN("DWAPlannerROS/min_vel_x < 0: reversing is blind for IANA's sensors; clamping to 0");
    c.min_vel_x = 0.0;
  }
  c.control_period = 1.0 / controller_frequency;
  return c;
}

}  // namespace

MoveBaseRos::MoveBaseRos(ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : tf_listener_(tf_buffer_), server_(nh, "move_base", false) {
  pnh.param("controller_frequency", params_.controller_frequency, params_.controller_frequency);
  pnh.param("planner_frequency", params_.planner_frequency, params_.planner_frequency);
  pnh.param("controller_patience", params_.controller_patience, params_.controller_patience);
  pnh.param("planner_patience", params_.planner_patience, params_.planner_patience);
  pnh.param("oscillation_timeout", params_.oscillation_timeout, params_.oscillation_timeout);
  pnh.param("oscillation_distance", params_.oscillation_distance, params_.oscillation_distance);
  pnh.param("scan_timeout", params_.scan_timeout, params_.scan_timeout);
  pnh.param("scan_abort_timeout", params_.scan_abort_timeout, params_.scan_abort_timeout);
  pnh.param("map_timeout", params_.map_timeout, params_.map_timeout);
  pnh.param("tf_timeout", params_.tf_timeout, params_.tf_timeout);
  pnh.param("abort_if_unreachable_in_map", params_.abort_if_unreachable_in_map, true);
  pnh.param("recovery_behavior_enabled", recovery_config_.recovery_behavior_enabled, true);
  pnh.param("clearing_rotation_allowed", recovery_config_.clearing_rotation_allowed, true);
  pnh.param("conservative_reset_dist", recovery_config_.conservative_reset_dist, 3.0);
  pnh.param("aggressive_reset_dist", recovery_config_.aggressive_reset_dist, 0.8);
  pnh.param("rotate_recovery/max_vel_theta", params_.rotate_max_vel, params_.rotate_max_vel);
  pnh.param("rotate_recovery/min_in_place_vel_theta", params_.rotate_min_vel, params_.rotate_min_vel);
  pnh.param("rotate_recovery/acc_lim_theta", params_.rotate_acc, params_.rotate_acc);
  pnh.param<std::string>("robot_base_frame", base_frame_, "base_footprint");
  if (!(params_.controller_frequency > 0.0)) {
    ROS_ERROR("controller_frequency must be > 0; using 10 Hz");
    params_.controller_frequency = 10.0;
  }

  global_costmap_.reset(new CostmapRos("global_costmap", nh, pnh, &tf_buffer_));
  local_costmap_.reset(new CostmapRos("local_costmap", nh, pnh, &tf_buffer_));
  planner_.reset(new GlobalPlanner(ReadPlannerConfig(pnh)));
  DwaConfig dwa_config = ReadDwaConfig(pnh, params_.controller_frequency);
  {
    ros::NodeHandle lp(pnh, "local_costmap");
    double radius = 0.18, padding = 0.04;
    lp.param("robot_radius", radius, radius);
    lp.param("footprint_padding", padding, padding);
    dwa_config.robot_radius = radius + padding;
  }
  dwa_.reset(new DwaPlanner(dwa_config));
  {
    ros::NodeHandle mp(pnh, "moving_obstacles");
    MovingObstacleConfig mc;
    mp.param("enabled", track_movers_, true);
    mp.param("cluster_gap", mc.cluster_gap, mc.cluster_gap);
    mp.param("max_cluster_extent", mc.max_cluster_extent, mc.max_cluster_extent);
    mp.param("max_range", mc.max_range, mc.max_range);
    mp.param("max_speed", mc.max_speed, mc.max_speed);
    mp.param("history", mc.history, mc.history);
    mp.param("min_speed", mc.min_speed, mc.min_speed);
    mp.param("max_missing", mc.max_missing, mc.max_missing);
    mp.param("max_coast", mc.max_coast, mc.max_coast);
    mp.param("max_coast_blind", mc.max_coast_blind, mc.max_coast_blind);
    if (!(mc.max_coast_blind >= 0.0) || mc.max_coast_blind > 30.0) {
      ROS_ERROR("moving_obstacles/max_coast_blind %.3f s must be in [0, 30]; using 6", mc.max_coast_blind);
      mc.max_coast_blind = 6.0;
    }
    mp.param("min_radius", mc.min_radius, mc.min_radius);
    mp.param("map_gate", mover_map_gate_, mover_map_gate_);
    mp.param("map_fraction", mc.map_fraction, mc.map_fraction);
    mp.param("wait_timeout", params_.mover_wait_timeout, params_.mover_wait_timeout);
    tracker_ = MovingObstacleTracker(mc);
  }
  recoveries_.reset(new RecoverySequence(recovery_config_));
  rotation_.reset(new RotateInPlace(params_.rotate_max_vel, params_.rotate_min_vel, params_.rotate_acc));

  cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  plan_pub_ = pnh.advertise<nav_msgs::Path>("global_plan", 1, true);
  local_plan_pub_ = pnh.advertise<nav_msgs::Path>("local_plan", 1);
  goal_pub_ = pnh.advertise<geometry_msgs::PoseStamped>("current_goal", 1, true);
  // move_base_simple/goal goes through the action interface, so that it is preemptible and reported.
  action_goal_pub_ = nh.advertise<move_base_msgs::MoveBaseActionGoal>("move_base/goal", 1);
  simple_goal_sub_ = nh.subscribe("move_base_simple/goal", 1, &MoveBaseRos::OnSimpleGoal, this);
  scan_sub_ = nh.subscribe("scan", 2, &MoveBaseRos::OnScan, this);
  odom_sub_ = nh.subscribe("odom", 5, &MoveBaseRos::OnOdom, this);
  pnh.param("bumper/mark_distance", bumper_mark_distance_, bumper_mark_distance_);
  pnh.param("bumper/forward_window", bumper_forward_window_, bumper_forward_window_);
  if (!(bumper_forward_window_ >= 0.0) || bumper_forward_window_ > 5.0) {
    ROS_ERROR("bumper/forward_window %.3f s must be in [0, 5]; using 0.5", bumper_forward_window_);
    bumper_forward_window_ = 0.5;
  }
  pnh.param("bumper/echo_margin", bumper_echo_margin_, bumper_echo_margin_);
  if (!(bumper_echo_margin_ >= 0.0) || bumper_echo_margin_ > 0.3) {
    ROS_ERROR("bumper/echo_margin %.3f m must be in [0, 0.3]; using 0.1", bumper_echo_margin_);
    bumper_echo_margin_ = 0.1;
  }
  pnh.param("bumper/mover_margin", bumper_mover_margin_, bumper_mover_margin_);
  if (!(bumper_mover_margin_ >= 0.0) || bumper_mover_margin_ > 0.5) {
    ROS_ERROR("bumper/mover_margin %.3f m must be in [0, 0.5]; using 0.15", bumper_mover_margin_);
    bumper_mover_margin_ = 0.15;
  }
  if (!(bumper_mark_distance_ >= 0.0) || bumper_mark_distance_ > 0.2) {
    ROS_ERROR("bumper/mark_distance %.3f m must be in [0, 0.2]; using 0.03", bumper_mark_distance_);
    bumper_mark_distance_ = 0.03;
  }
  // Kobuki topic name: the lidar misses glass and objects below its plane; the bumpers feel them.
  bumper_sub_ = nh.subscribe("mobile_base/events/bumper", 10, &MoveBaseRos::OnBumper, this);
  make_plan_srv_ = pnh.advertiseService("make_plan", &MoveBaseRos::OnMakePlan, this);
  clear_srv_ = pnh.advertiseService("clear_costmaps", &MoveBaseRos::OnClearCostmaps, this);

  server_.registerGoalCallback([this]() { OnGoal(); });
  server_.registerPreemptCallback([this]() { OnPreempt(); });
  server_.start();
  control_timer_ = nh.createTimer(ros::Duration(1.0 / params_.controller_frequency), &MoveBaseRos::ControlCycle, this);
  ROS_INFO("move_base: ready (global %s, local %s, %d-connected %s)", global_costmap_->global_frame().c_str(),
           local_costmap_->global_frame().c_str(), planner_->config().connectivity,
           planner_->config().use_astar ? "A*" : "Dijkstra");
}

void MoveBaseRos::PublishVelocity(double v, double w) {
  geometry_msgs::Twist t;
  t.linear.x = v;
  t.angular.z = w;
  cmd_pub_.publish(t);
  if (v > kDrivingForward) last_forward_cmd_ = ros::Time::now();
}

void MoveBaseRos::Stop() { PublishVelocity(0.0, 0.0); }

void MoveBaseRos::Abort(const std::string& why) {
  Stop();
  ROS_ERROR("move_base: goal aborted: %s", why.c_str());
  move_base_msgs::MoveBaseResult result;
  if (server_.isActive()) server_.setAborted(result, why);
  state_ = State::kIdle;
  plan_.clear();
}

bool MoveBaseRos::ToFrame(const geometry_msgs::PoseStamped& in, const std::string& frame,
                          geometry_msgs::PoseStamped* out, std::string* error) const {
  if (in.header.frame_id.empty()) {
    *error = "goal has an empty frame_id (expected '" + frame + "' or a frame with a TF to it)";
    return false;
  }
  try {
    geometry_msgs::PoseStamped latest = in;
    latest.header.stamp = ros::Time(0);  // the goal is a place, not a moment: use the newest transform
    *out = tf_buffer_.transform(latest, frame, ros::Duration(0.2));
    return true;
  } catch (const tf2::TransformException& e) {
    *error = "cannot transform the goal from '" + in.header.frame_id + "' to '" + frame + "': " + e.what();
    return false;
  }
}

bool MoveBaseRos::RobotPose(const std::string& frame, Pose2* pose) const {
  try {
    const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(frame, base_frame_, ros::Time(0));
    pose->x = t.transform.translation.x;
    pose->y = t.transform.translation.y;
    pose->yaw = tf2::getYaw(t.transform.rotation);
    return true;
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "move_base: no robot pose in %s: %s", frame.c_str(), e.what());
    return false;
  }
}

void MoveBaseRos::OnSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& goal) {
  move_base_msgs::MoveBaseActionGoal action_goal;
  action_goal.header.stamp = ros::Time::now();
  action_goal.goal.target_pose = *goal;
  action_goal_pub_.publish(action_goal);
}

void MoveBaseRos::OnGoal() {
  const move_base_msgs::MoveBaseGoal::ConstPtr goal = server_.acceptNewGoal();
  const geometry_msgs::Pose& p = goal->target_pose.pose;
  std::string error = CheckGoalPose(p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y,
                                    p.orientation.z, p.orientation.w);
  geometry_msgs::PoseStamped in_global;
  if (error.empty()) ToFrame(goal->target_pose, global_costmap_->global_frame(), &in_global, &error);
  if (!error.empty()) {
    Abort("rejected: " + error);
    return;
  }
  goal_ = in_global;
  goal_yaw_ = tf2::getYaw(goal_.pose.orientation);
  goal_pub_.publish(goal_);
  const ros::Time now = ros::Time::now();
  goal_start_ = last_valid_plan_ = last_valid_control_ = last_oscillation_reset_ = last_pose_ok_ = now;
  last_plan_attempt_ = ros::Time(0);
  recoveries_.reset(new RecoverySequence(recovery_config_));
  dwa_->Reset();
  plan_.clear();
  last_error_.clear();
  Pose2 pose;
  if (RobotPose(global_costmap_->global_frame(), &pose)) oscillation_pose_ = pose;
  state_ = global_costmap_->ready() ? State::kPlanning : State::kWaitingForMap;
  ROS_INFO("move_base: new goal (%.2f, %.2f, yaw %.2f) in %s", goal_.pose.position.x, goal_.pose.position.y,
           goal_yaw_, goal_.header.frame_id.c_str());
}

void MoveBaseRos::OnPreempt() {
  // A new goal also preempts; OnGoal then takes it. Only a plain cancel ends here with the robot stopped.
  if (server_.isNewGoalAvailable()) return;
  Stop();
  state_ = State::kIdle;
  plan_.clear();
  server_.setPreempted(move_base_msgs::MoveBaseResult(), "goal cancelled");
  ROS_INFO("move_base: goal cancelled");
}

void MoveBaseRos::OnScan(const sensor_msgs::LaserScan::ConstPtr& scan) {
  if (!(scan->angle_increment != 0.0) || !std::isfinite(scan->angle_min) || !std::isfinite(scan->angle_increment) ||
      !(scan->range_max > 0.0)) {
    ROS_ERROR_THROTTLE(5.0, "move_base: ignoring malformed scan (angle_increment %f, range_max %f)",
                       scan->angle_increment, scan->range_max);
    return;
  }
  last_scan_received_ = ros::Time::now();
  if (scan_warned_) {
    ROS_INFO("move_base: scans are back");
    scan_warned_ = false;
  }
  if (global_costmap_->ready()) global_costmap_->AddScan(*scan);
  local_costmap_->AddScan(*scan);
  // The map's walls in the local costmap too: the lidar misses glass and thin walls seen edge-on.
  if (local_costmap_->use_static_prior()) local_costmap_->SetPriorFrom(*global_costmap_);
  if (track_movers_ && local_costmap_->last_points_stamp() == scan->header.stamp && !scan->header.stamp.isZero()) {
    const std::vector<Point2>& points = local_costmap_->last_points();
    // Echoes on the map's walls and objects (the prior just set, through map -> odom) cannot be walking people.
    const bool gate = mover_map_gate_ > 0.0 && local_costmap_->use_static_prior();
    if (gate) {
      on_map_.assign(points.size(), false);
      for (size_t i = 0; i < points.size(); ++i) {
        if (std::isfinite(points[i].x)) on_map_[i] = local_costmap_->costmap().PriorNear(points[i].x, points[i].y, mover_map_gate_);
      }
    }
    tracker_.Update(scan->header.stamp.toSec(), local_costmap_->last_sensor(), points, gate ? &on_map_ : nullptr);
  }
}

void MoveBaseRos::OnOdom(const nav_msgs::Odometry::ConstPtr& odom) {
  if (!std::isfinite(odom->twist.twist.linear.x) || !std::isfinite(odom->twist.twist.angular.z)) return;
  odom_velocity_ = {odom->twist.twist.linear.x, odom->twist.twist.angular.z};
  have_odom_ = true;
}

void MoveBaseRos::OnBumper(const iana_msgs::BumperEvent::ConstPtr& event) {
  if (event->state != iana_msgs::BumperEvent::PRESSED) return;
  // Kobuki's three bumpers split the front half: centre +-30 deg, left/right 30-90 deg to each side. Three
  // marks across each bumper's arc, just outside the body, become lethal cells in both costmaps.
  double centre;
  const char* name;
  switch (event->bumper) {
    case iana_msgs::BumperEvent::LEFT: centre = M_PI / 3.0; name = "left"; break;
    case iana_msgs::BumperEvent::CENTER: centre = 0.0; name = "centre"; break;
    case iana_msgs::BumperEvent::RIGHT: centre = -M_PI / 3.0; name = "right"; break;
    default:
      ROS_ERROR("move_base: ignoring a bumper event for unknown bumper %u", event->bumper);
      return;
  }
  const double r = local_costmap_->robot_radius() + bumper_mark_distance_;
  std::vector<Point2> points;
  for (const double offset : {-M_PI / 9.0, 0.0, M_PI / 9.0}) {
    points.push_back({r * std::cos(centre + offset), r * std::sin(centre + offset)});
  }
  // Glass or a low object can press a bumper only while the robot drives forward into it (the bumpers cover the
  // front half of a round base: turning in place or backing off cannot press them against something static).
  // A press while the robot stood, turned or backed off was something moving into it — a person, often from the
  // lidar's dead angle before the tracker calls him a mover — and a 120 s mark there closed a door to the goal in
  // session 6's first imvs_office run (then 6 contacts with the same person, the goal timed out).
  const bool driving = (have_odom_ && odom_velocity_.v > kDrivingForward) ||
                       (!last_forward_cmd_.isZero() &&
                        (ros::Time::now() - last_forward_cmd_).toSec() <= bumper_forward_window_);
  if (!driving) {
    ROS_WARN("move_base: %s bumper pressed while the robot was not driving forward: something moved into it; "
             "not marked", name);
    return;
  }
  // A walking person who touched the robot is no lasting obstacle: his echo is at the contact point (a tracked
  // mover there, or any laser echo: what the lidar sees, the obstacle layer has and clears when it is gone).
  geometry_msgs::TransformStamped robot;
  try {
    robot = tf_buffer_.lookupTransform(local_costmap_->global_frame(), base_frame_, ros::Time(0));
  } catch (const tf2::TransformException& e) {
    ROS_WARN("move_base: no TF to check a bumper contact against the scan (%s); marking it", e.what());
  }
  if (!robot.header.frame_id.empty()) {
    tf2::Transform t;
    tf2::fromMsg(robot.transform, t);
    std::vector<Point2> in_local;
    for (const Point2& p : points) {
      const tf2::Vector3 v = t * tf2::Vector3(p.x, p.y, 0.0);
      in_local.push_back({v.x(), v.y()});
    }
    std::vector<Point2> unexplained = in_local;
    const char* why = nullptr;
    if (track_movers_) {
      unexplained = ContactsNotOnMovers(unexplained, tracker_.Movers(), bumper_mover_margin_);
      if (unexplained.size() < in_local.size()) why = "by a moving obstacle (a person)";
    }
    const size_t before_echoes = unexplained.size();
    if (bumper_echo_margin_ > 0.0) {
      unexplained = ContactsNotSeen(unexplained, local_costmap_->last_points(), bumper_echo_margin_);
      if (unexplained.size() < before_echoes && why == nullptr) why = "where the lidar sees something";
    }
    if (unexplained.size() < points.size()) {
      std::vector<Point2> kept;
      for (size_t i = 0; i < points.size(); ++i) {
        for (const Point2& u : unexplained) {
          if (u.x == in_local[i].x && u.y == in_local[i].y) {
            kept.push_back(points[i]);
            break;
          }
        }
      }
      ROS_WARN("move_base: %s bumper pressed %s: %zu of %zu contact points not marked", name, why,
               points.size() - kept.size(), points.size());
      points.swap(kept);
      if (points.empty()) return;
    }
  }
  const int local = local_costmap_->AddContacts(points);
  const int global = global_costmap_->AddContacts(points);
  ROS_WARN("move_base: %s bumper pressed: an obstacle the lidar cannot see is marked in the costmaps (%d local, "
           "%d global cells)", name, local, global);
  // Plan around it at once instead of at the next planner_frequency tick.
  last_plan_attempt_ = ros::Time(0);
}

PlanResult MoveBaseRos::MakePlan(const Pose2& start, double goal_x, double goal_y) {
  return planner_->Plan(global_costmap_->Costs(), {start.x, start.y}, {goal_x, goal_y});
}

void MoveBaseRos::PublishPlan(const std::vector<Point2>& path, double goal_yaw) {
  nav_msgs::Path msg;
  msg.header.stamp = ros::Time::now();
  msg.header.frame_id = global_costmap_->global_frame();
  for (size_t i = 0; i < path.size(); ++i) {
    geometry_msgs::PoseStamped p;
    p.header = msg.header;
    p.pose.position.x = path[i].x;
    p.pose.position.y = path[i].y;
    // Each pose faces along the path; the last one has the goal's heading.
    const double yaw = i + 1 < path.size() ? std::atan2(path[i + 1].y - path[i].y, path[i + 1].x - path[i].x) : goal_yaw;
    tf2::Quaternion q;
    q.setRPY(0.0, 0.0, yaw);
    p.pose.orientation = tf2::toMsg(q);
    msg.poses.push_back(p);
  }
  plan_pub_.publish(msg);
}

bool MoveBaseRos::OnMakePlan(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res) {
  const std::string frame = global_costmap_->global_frame();
  res.plan.header.frame_id = frame;
  res.plan.header.stamp = ros::Time::now();
  if (!global_costmap_->ready()) {
    ROS_ERROR("move_base/make_plan: no map yet on 'map'");
    return false;
  }
  Pose2 start;
  std::string error;
  if (req.start.header.frame_id.empty()) {
    if (!RobotPose(frame, &start)) {
      ROS_ERROR("move_base/make_plan: empty start frame and no robot pose");
      return false;
    }
  } else {
    geometry_msgs::PoseStamped s;
    if (!ToFrame(req.start, frame, &s, &error)) {
      ROS_ERROR("move_base/make_plan: start: %s", error.c_str());
      return false;
    }
    start = {s.pose.position.x, s.pose.position.y, tf2::getYaw(s.pose.orientation)};
  }
  geometry_msgs::PoseStamped g;
  const geometry_msgs::Pose& gp = req.goal.pose;
  error = CheckGoalPose(gp.position.x, gp.position.y, gp.position.z, gp.orientation.x, gp.orientation.y,
                        gp.orientation.z, gp.orientation.w);
  if (error.empty()) ToFrame(req.goal, frame, &g, &error);
  if (!error.empty()) {
    ROS_ERROR("move_base/make_plan: %s", error.c_str());
    return false;
  }
  GlobalPlannerConfig c = planner_->config();
  if (std::isfinite(req.tolerance) && req.tolerance > 0.0) c.goal_tolerance = req.tolerance;
  GlobalPlanner planner(c);
  const PlanResult r = planner.Plan(global_costmap_->Costs(), {start.x, start.y}, {g.pose.position.x, g.pose.position.y});
  if (!r.ok) {
    // Like move_base: the call succeeds with an empty plan; the reason goes to the log.
    ROS_WARN("move_base/make_plan: %s", r.error.c_str());
    return true;
  }
  const double yaw = tf2::getYaw(g.pose.orientation);
  for (size_t i = 0; i < r.path.size(); ++i) {
    geometry_msgs::PoseStamped p;
    p.header = res.plan.header;
    p.pose.position.x = r.path[i].x;
    p.pose.position.y = r.path[i].y;
    const double a = i + 1 < r.path.size() ? std::atan2(r.path[i + 1].y - r.path[i].y, r.path[i + 1].x - r.path[i].x) : yaw;
    tf2::Quaternion q;
    q.setRPY(0.0, 0.0, a);
    p.pose.orientation = tf2::toMsg(q);
    res.plan.poses.push_back(p);
  }
  return true;
}

bool MoveBaseRos::OnClearCostmaps(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  global_costmap_->ClearObstacles(0.0, 0.0, 0.0);
  local_costmap_->ClearObstacles(0.0, 0.0, 0.0);
  global_costmap_->ClearContacts();
  local_costmap_->ClearContacts();
  ROS_INFO("move_base: costmaps cleared (sensed obstacles and bumper contacts forgotten)");
  return true;
}

void MoveBaseRos::StartRecoveryOrAbort(const std::string& why) {
  last_error_ = why;
  Stop();
  if (!recoveries_->Next(&current_recovery_)) {
    Abort("failed to find a valid plan/control even after " + std::to_string(recoveries_->tried()) +
          " recovery behaviours: " + why);
    return;
  }
  ROS_WARN("move_base: %s; running recovery %zu: %s", why.c_str(), recoveries_->tried(), current_recovery_.name.c_str());
  state_ = State::kClearing;
  if (current_recovery_.kind == RecoveryKind::kRotate) {
    Pose2 pose;
    if (RobotPose(local_costmap_->global_frame(), &pose)) rotation_->Start(pose.yaw);
  }
}

void MoveBaseRos::ControlCycle(const ros::TimerEvent&) {
  if (state_ == State::kIdle || !server_.isActive()) return;
  const ros::Time now = ros::Time::now();

  if (state_ == State::kWaitingForMap) {
    if (global_costmap_->ready()) {
      ROS_INFO("move_base: map received, planning");
      state_ = State::kPlanning;
      last_valid_plan_ = last_valid_control_ = last_oscillation_reset_ = now;
    } else {
      ROS_WARN_THROTTLE(5.0, "move_base: waiting for a map on 'map' (%.0f s of %.0f)", (now - goal_start_).toSec(),
                        params_.map_timeout);
      if ((now - goal_start_).toSec() > params_.map_timeout) Abort("no map received on 'map'");
      return;
    }
  }

  // Without fresh scans the local costmap is blind: stop, and give up if the lidar stays silent.
  const double scan_age = last_scan_received_.isZero() ? (now - goal_start_).toSec() : (now - last_scan_received_).toSec();
  if (scan_age > params_.scan_timeout) {
    Stop();
    if (!scan_warned_) ROS_ERROR("move_base: no scan for %.1f s: robot stopped", scan_age);
    scan_warned_ = true;
    if (scan_age > params_.scan_abort_timeout) Abort("no laser scan for " + std::to_string(scan_age) + " s");
    // The wait is not the robot's fault: do not let it count against the patience timers.
    last_valid_control_ = last_valid_plan_ = last_oscillation_reset_ = now;
    return;
  }

  Pose2 pose_global, pose_local;
  if (!RobotPose(global_costmap_->global_frame(), &pose_global) || !RobotPose(local_costmap_->global_frame(), &pose_local)) {
    Stop();
    if ((now - last_pose_ok_).toSec() > params_.tf_timeout) Abort("no robot pose from TF");
    return;
  }
  last_pose_ok_ = now;

  move_base_msgs::MoveBaseFeedback feedback;
  feedback.base_position.header.stamp = now;
  feedback.base_position.header.frame_id = global_costmap_->global_frame();
  feedback.base_position.pose.position.x = pose_global.x;
  feedback.base_position.pose.position.y = pose_global.y;
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, pose_global.yaw);
  feedback.base_position.pose.orientation = tf2::toMsg(q);
  server_.publishFeedback(feedback);

  if (state_ == State::kClearing) {
    if (current_recovery_.kind == RecoveryKind::kRotate) {
      const double w = rotation_->Update(pose_local.yaw);
      if (!rotation_->done()) {
        PublishVelocity(0.0, w);
        return;
      }
      Stop();
    } else {
      global_costmap_->ClearObstacles(pose_global.x, pose_global.y, current_recovery_.reset_distance);
      local_costmap_->ClearObstacles(pose_local.x, pose_local.y, current_recovery_.reset_distance);
    }
    state_ = State::kPlanning;
    last_valid_plan_ = last_valid_control_ = last_oscillation_reset_ = now;
    oscillation_pose_ = pose_global;
    last_plan_attempt_ = ros::Time(0);
  }

  // Oscillation / no progress: measured in the global frame, paused while turning to the goal yaw.
  if (std::hypot(pose_global.x - oscillation_pose_.x, pose_global.y - oscillation_pose_.y) > params_.oscillation_distance) {
    oscillation_pose_ = pose_global;
    last_oscillation_reset_ = now;
    recoveries_->Reset();  // real progress: the recoveries start over next time
  }

  const bool replan_due = state_ == State::kPlanning ||
                          (params_.planner_frequency > 0.0 &&
                           (now - last_plan_attempt_).toSec() >= 1.0 / params_.planner_frequency);
  if (replan_due) {
    last_plan_attempt_ = now;
    const PlanResult r = MakePlan(pose_global, goal_.pose.position.x, goal_.pose.position.y);
    if (r.ok) {
      plan_ = r.path;
      last_valid_plan_ = now;
      PublishPlan(plan_, goal_yaw_);
      if (state_ == State::kPlanning) {
        state_ = State::kControlling;
        last_valid_control_ = now;
      }
    } else {
      if (params_.abort_if_unreachable_in_map) {
        // Recoveries only clear sensed obstacles and look around; a goal the map itself rules out stays out.
        GlobalPlanner static_planner(planner_->config());
        const PlanResult s = static_planner.Plan(global_costmap_->StaticCosts(), {pose_global.x, pose_global.y},
                                                 {goal_.pose.position.x, goal_.pose.position.y});
        if (!s.ok) {
          Abort("goal unreachable in the map: " + s.error);
          return;
        }
      }
      ROS_WARN_THROTTLE(2.0, "move_base: no plan: %s", r.error.c_str());
      if (state_ == State::kPlanning) Stop();
      if ((now - last_valid_plan_).toSec() > params_.planner_patience) {
        StartRecoveryOrAbort("no valid plan for " + std::to_string(params_.planner_patience) + " s: " + r.error);
        return;
      }
      if (state_ == State::kPlanning) return;
    }
  }
  if (state_ != State::kControlling || plan_.empty()) return;

  // Global plan into the local costmap's frame with the current map -> odom transform.
  geometry_msgs::TransformStamped g2l;
  try {
    g2l = tf_buffer_.lookupTransform(local_costmap_->global_frame(), global_costmap_->global_frame(), ros::Time(0));
  } catch (const tf2::TransformException& e) {
    Stop();
    ROS_WARN_THROTTLE(5.0, "move_base: no TF %s -> %s: %s", global_costmap_->global_frame().c_str(),
                      local_costmap_->global_frame().c_str(), e.what());
    return;
  }
  tf2::Transform t;
  tf2::fromMsg(g2l.transform, t);
  std::vector<Point2> local_plan;
  local_plan.reserve(plan_.size());
  for (const Point2& p : plan_) {
    const tf2::Vector3 v = t * tf2::Vector3(p.x, p.y, 0.0);
    local_plan.push_back({v.x(), v.y()});
  }
  const double goal_yaw_local = goal_yaw_ + tf2::getYaw(g2l.transform.rotation);
  const Velocity current = have_odom_ ? odom_velocity_ : Velocity();
  dwa_->SetMovers(track_movers_ ? tracker_.Movers() : std::vector<MovingObstacle>());
  const CostGrid& local_costs = local_costmap_->Costs();
  dwa_->SetObserved(&local_costmap_->costmap().observed());
  const DwaResult r = dwa_->ComputeVelocity(local_costs, pose_local, current, local_plan, goal_yaw_local);
  if (r.goal_reached) {
    Stop();
    std::ostringstream s;
    s << "goal reached (" << std::hypot(goal_.pose.position.x - pose_global.x, goal_.pose.position.y - pose_global.y)
      << " m from the goal)";
    ROS_INFO("move_base: %s", s.str().c_str());
    server_.setSucceeded(move_base_msgs::MoveBaseResult(), s.str());
    state_ = State::kIdle;
    plan_.clear();
    return;
  }
  if (r.rotating_to_goal) last_oscillation_reset_ = now;  // turning on the spot at the goal is progress
  if (!r.blocked_by_movers) waiting_for_movers_since_ = ros::Time(0);
  if (r.ok) {
    PublishVelocity(r.cmd.v, r.cmd.w);
    last_valid_control_ = now;
    if (r.yielding) {
      // Stepping out of a walking person's way is neither failure nor oscillation.
      last_oscillation_reset_ = now;
      if (waiting_for_movers_since_.isZero()) {
        waiting_for_movers_since_ = now;
        ROS_INFO("move_base: yielding to a moving obstacle (%.2f m/s, %.2f rad/s)", r.cmd.v, r.cmd.w);
      }
    }
    if (local_plan_pub_.getNumSubscribers() > 0) {
      nav_msgs::Path lp;
      lp.header.stamp = now;
      lp.header.frame_id = local_costmap_->global_frame();
      for (const Pose2& p : r.best_trajectory) {
        geometry_msgs::PoseStamped ps;
        ps.header = lp.header;
        ps.pose.position.x = p.x;
        ps.pose.position.y = p.y;
        ps.pose.orientation.w = 1.0;
        lp.poses.push_back(ps);
      }
      local_plan_pub_.publish(lp);
    }
  } else if (r.blocked_by_movers &&
             (waiting_for_movers_since_.isZero() || (now - waiting_for_movers_since_).toSec() < params_.mover_wait_timeout)) {
    // Someone walks where the robot would go: stand still and let them pass. Recoveries would turn the robot
    // on the spot in their way, and the wait is not the robot failing, so the patience timers are held.
    Stop();
    if (waiting_for_movers_since_.isZero()) {
      waiting_for_movers_since_ = now;
      ROS_INFO("move_base: waiting for a moving obstacle to pass");
    }
    last_valid_control_ = last_oscillation_reset_ = now;
    return;
  } else {
    Stop();
    ROS_WARN_THROTTLE(2.0, "move_base: local planner: %s", r.error.c_str());
    if ((now - last_valid_control_).toSec() > params_.controller_patience) {
      StartRecoveryOrAbort("no valid control for " + std::to_string(params_.controller_patience) + " s: " + r.error);
      return;
    }
  }
  if (params_.oscillation_timeout > 0.0 && (now - last_oscillation_reset_).toSec() > params_.oscillation_timeout) {
    StartRecoveryOrAbort("robot is oscillating (moved less than " + std::to_string(params_.oscillation_distance) +
                         " m in " + std::to_string(params_.oscillation_timeout) + " s)");
  }
}

}  // namespace iana_move_base
