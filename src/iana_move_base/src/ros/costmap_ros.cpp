#include "costmap_ros.h"

#include "iana_move_base/costmap/map_check.h"

#include <geometry_msgs/TransformStamped.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>
#include <limits>

namespace iana_move_base {

CostmapRos::CostmapRos(const std::string& name, ros::NodeHandle& nh, ros::NodeHandle& pnh, tf2_ros::Buffer* tf)
    : name_(name), tf_(tf) {
  ros::NodeHandle p(pnh, name);
  CostmapConfig c;
  p.param<std::string>("global_frame", global_frame_, name == "local_costmap" ? "odom" : "map");
  p.param<std::string>("robot_base_frame", robot_base_frame_, "base_footprint");
  p.param("rolling_window", rolling_window_, name == "local_costmap");
  p.param("static_map", use_static_map_, name != "local_costmap");
  p.param("static_prior", use_static_prior_, name == "local_costmap");
  p.param("track_unknown_space", c.track_unknown_space, !rolling_window_);
  p.param("transform_tolerance", transform_tolerance_, 0.3);
  p.param("robot_radius", robot_radius_, 0.18);
  p.param("footprint_clearing_radius", clearing_radius_, 0.16);
  if (!(clearing_radius_ >= 0.0) || clearing_radius_ > robot_radius_) {
    ROS_ERROR("%s: footprint_clearing_radius %.3f m must be in [0, robot_radius]; using robot_radius - 0.02",
              name.c_str(), clearing_radius_);
    clearing_radius_ = std::max(0.0, robot_radius_ - 0.02);
  }
  double padding = 0.04;
  p.param("footprint_padding", padding, padding);
  c.inflation.inscribed_radius = robot_radius_ + padding;
  p.param("inflation_layer/inflation_radius", c.inflation.inflation_radius, 0.55);
  p.param("inflation_layer/cost_scaling_factor", c.inflation.cost_scaling_factor, 5.0);
  p.param("obstacle_layer/enabled", c.use_obstacles, true);
  p.param("obstacle_layer/obstacle_range", c.obstacles.obstacle_range, 2.5);
  p.param("obstacle_layer/raytrace_range", c.obstacles.raytrace_range, 3.0);
  p.param("obstacle_layer/inf_is_valid", c.obstacles.inf_is_valid, true);
  p.param("static_layer/lethal_cost_threshold", c.lethal_threshold, 65);
  p.param("bumper_layer/enabled", use_contacts_, true);
  p.param("bumper_layer/keep_time", contact_keep_time_, 120.0);
  if (!(contact_keep_time_ > 0.0)) {
    ROS_ERROR("%s: bumper_layer/keep_time %.1f s must be > 0; using 120 s", name.c_str(), contact_keep_time_);
    contact_keep_time_ = 120.0;
  }
  c.use_static_map = use_static_map_;
  if (c.inflation.inflation_radius < c.inflation.inscribed_radius) {
    ROS_WARN("%s: inflation_radius %.2f m < inscribed radius %.2f m: no cost gradient outside the robot",
             name.c_str(), c.inflation.inflation_radius, c.inflation.inscribed_radius);
  }
  costmap_.reset(new LayeredCostmap(c));

  if (!use_static_map_) {
    GridGeometry g;
    double width = 5.0, height = 5.0;
    p.param("width", width, width);
    p.param("height", height, height);
    p.param("resolution", g.resolution, 0.05);
    g.width = std::max(3, static_cast<int>(std::lround(width / g.resolution)));
    g.height = std::max(3, static_cast<int>(std::lround(height / g.resolution)));
    double ox = 0.0, oy = 0.0;
    p.param("origin_x", ox, -0.5 * width);
    p.param("origin_y", oy, -0.5 * height);
    g.origin_x = rolling_window_ ? -0.5 * width : ox;
    g.origin_y = rolling_window_ ? -0.5 * height : oy;
    costmap_->Resize(g);
  } else {
    std::string map_topic;
    p.param<std::string>("static_layer/map_topic", map_topic, "map");
    map_sub_ = nh.subscribe(map_topic, 1, &CostmapRos::OnMap, this);
  }
  double publish_frequency = 0.5;
  p.param("publish_frequency", publish_frequency, publish_frequency);
  costmap_pub_ = p.advertise<nav_msgs::OccupancyGrid>("costmap", 1);
  if (publish_frequency > 0.0) {
    publish_timer_ = nh.createTimer(ros::Duration(1.0 / publish_frequency), &CostmapRos::Publish, this);
  }
}

void CostmapRos::OnMap(const nav_msgs::OccupancyGrid::ConstPtr& map) {
  const nav_msgs::MapMetaData& info = map->info;
  const std::string bad = CheckMapInfo(info.width, info.height, info.resolution, map->data.size(),
                                       tf2::getYaw(info.origin.orientation));
  if (!bad.empty()) {
    ROS_ERROR("%s: ignoring the map: %s", name_.c_str(), bad.c_str());
    return;
  }
  if (!map->header.frame_id.empty() && map->header.frame_id != global_frame_) {
    ROS_WARN_ONCE("%s: map is in frame '%s', costmap in '%s'; treating them as the same", name_.c_str(),
                  map->header.frame_id.c_str(), global_frame_.c_str());
  }
  GridGeometry g;
  g.resolution = info.resolution;
  g.origin_x = info.origin.position.x;
  g.origin_y = info.origin.position.y;
  g.width = static_cast<int>(info.width);
  g.height = static_cast<int>(info.height);
  const bool first = !costmap_->has_static_map();
  costmap_->SetStaticMap(g, map->data);
  dirty_ = static_dirty_ = true;
  if (first) {
    ROS_INFO("%s: got a %dx%d map at %.3f m/cell", name_.c_str(), g.width, g.height, g.resolution);
  }
}

const CostGrid& CostmapRos::Costs() {
  if (dirty_) {
    costmap_->Update();
    dirty_ = false;
  }
  return costmap_->costs();
}

const CostGrid& CostmapRos::StaticCosts() {
  if (static_dirty_) {
    static_costs_ = costmap_->StaticOnly();
    static_dirty_ = false;
  }
  return static_costs_;
}

void CostmapRos::ClearObstacles(double x, double y, double side) {
  costmap_->ClearObstaclesOutside(x, y, side);
  dirty_ = true;
}

void CostmapRos::AddScan(const sensor_msgs::LaserScan& scan) {
  if (costmap_->geometry().Size() == 0) return;
  geometry_msgs::TransformStamped sensor, robot;
  try {
    // The pose at the scan's stamp, or the latest if TF does not reach that far yet.
    if (tf_->canTransform(global_frame_, scan.header.frame_id, scan.header.stamp, ros::Duration(0.05))) {
      sensor = tf_->lookupTransform(global_frame_, scan.header.frame_id, scan.header.stamp);
      robot = tf_->lookupTransform(global_frame_, robot_base_frame_, scan.header.stamp);
    } else {
      sensor = tf_->lookupTransform(global_frame_, scan.header.frame_id, ros::Time(0));
      robot = tf_->lookupTransform(global_frame_, robot_base_frame_, ros::Time(0));
      if ((ros::Time::now() - sensor.header.stamp).toSec() > transform_tolerance_ && !sensor.header.stamp.isZero()) {
        ROS_WARN_THROTTLE(5.0, "%s: TF %s -> %s is %.2f s old; scan dropped", name_.c_str(), global_frame_.c_str(),
                          scan.header.frame_id.c_str(), (ros::Time::now() - sensor.header.stamp).toSec());
        return;
      }
    }
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "%s: no TF for the scan: %s", name_.c_str(), e.what());
    return;
  }
  tf2::Transform t;
  tf2::fromMsg(sensor.transform, t);
  if (rolling_window_) costmap_->Recentre(robot.transform.translation.x, robot.transform.translation.y);
  const ObstacleLayerConfig& oc = costmap_->config().obstacles;
  ScanInFrame in;
  in.origin_x = t.getOrigin().x();
  in.origin_y = t.getOrigin().y();
  in.end_x.reserve(scan.ranges.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  last_points_.assign(scan.ranges.size(), Point2{nan, nan});
  last_sensor_ = {in.origin_x, in.origin_y};
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const float r = scan.ranges[i];
    if (std::isnan(r) || r < scan.range_min) continue;  // no information (or a dropout)
    const bool hit = std::isfinite(r) && r <= scan.range_max;
    const double range = hit ? r : oc.raytrace_range;
    const double a = scan.angle_min + scan.angle_increment * i;
    const tf2::Vector3 p = t * tf2::Vector3(range * std::cos(a), range * std::sin(a), 0.0);
    in.end_x.push_back(p.x());
    in.end_y.push_back(p.y());
    in.hit.push_back(hit);
    if (hit) last_points_[i] = {p.x(), p.y()};
  }
  last_points_stamp_ = scan.header.stamp;
  costmap_->AddScan(in);
  // The robot's own body is never an obstacle (e.g. a beam grazing the robot's plates).
  costmap_->ClearFootprint(robot.transform.translation.x, robot.transform.translation.y, clearing_radius_);
  last_scan_ = scan.header.stamp;
  costmap_->ForgetContactsBefore(ros::Time::now().toSec() - contact_keep_time_);
  dirty_ = true;
}

int CostmapRos::AddContacts(const std::vector<Point2>& points) {
  if (!use_contacts_ || costmap_->geometry().Size() == 0) return 0;
  geometry_msgs::TransformStamped robot;
  try {
    robot = tf_->lookupTransform(global_frame_, robot_base_frame_, ros::Time(0));
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "%s: no TF for a bumper contact: %s", name_.c_str(), e.what());
    return 0;
  }
  tf2::Transform t;
  tf2::fromMsg(robot.transform, t);
  const double now = ros::Time::now().toSec();
  for (const Point2& p : points) {
    const tf2::Vector3 v = t * tf2::Vector3(p.x, p.y, 0.0);
    costmap_->AddContact(v.x(), v.y(), now);
  }
  dirty_ = true;
  return static_cast<int>(points.size());
}

void CostmapRos::ClearContacts() {
  costmap_->ClearContacts();
  dirty_ = true;
}

bool CostmapRos::SetPriorFrom(CostmapRos& source) {
  if (!source.ready() || costmap_->geometry().Size() == 0) return false;
  geometry_msgs::TransformStamped t, robot;
  try {
    t = tf_->lookupTransform(global_frame_, source.global_frame(), ros::Time(0));
    robot = tf_->lookupTransform(global_frame_, robot_base_frame_, ros::Time(0));
  } catch (const tf2::TransformException& e) {
    costmap_->ClearPrior();
    ROS_WARN_THROTTLE(5.0, "%s: no TF %s -> %s for the map prior: %s", name_.c_str(), source.global_frame().c_str(),
                      global_frame_.c_str(), e.what());
    return false;
  }
  costmap_->SetPrior(source.costmap(), t.transform.translation.x, t.transform.translation.y,
                     tf2::getYaw(t.transform.rotation), robot.transform.translation.x, robot.transform.translation.y,
                     clearing_radius_);
  dirty_ = true;
  return true;
}

void CostmapRos::Publish(const ros::TimerEvent&) {
  if (costmap_pub_.getNumSubscribers() == 0 || !ready()) return;
  const CostGrid& c = Costs();
  nav_msgs::OccupancyGrid msg;
  msg.header.stamp = ros::Time::now();
  msg.header.frame_id = global_frame_;
  msg.info.map_load_time = msg.header.stamp;
  msg.info.resolution = c.geometry.resolution;
  msg.info.width = c.geometry.width;
  msg.info.height = c.geometry.height;
  msg.info.origin.position.x = c.geometry.origin_x;
  msg.info.origin.position.y = c.geometry.origin_y;
  msg.info.origin.orientation.w = 1.0;
  msg.data = ToOccupancy(c.cost);
  costmap_pub_.publish(msg);
}

}  // namespace iana_move_base
