// ROS side of one LayeredCostmap: reads its parameters, feeds it map and scans through TF, publishes it.
#ifndef IANA_MOVE_BASE_ROS_COSTMAP_ROS_H_
#define IANA_MOVE_BASE_ROS_COSTMAP_ROS_H_

#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>

#include <memory>
#include <string>
#include <vector>

#include "iana_move_base/costmap/layered_costmap.h"
#include "iana_move_base/planning/global_planner.h"

namespace iana_move_base {

class CostmapRos {
 public:
  // `name` is the parameter namespace under ~ (global_costmap / local_costmap), as in move_base.
  CostmapRos(const std::string& name, ros::NodeHandle& nh, ros::NodeHandle& pnh, tf2_ros::Buffer* tf);

  // Latest costs, combined and inflated (lazily: only when something changed).
  const CostGrid& Costs();
  LayeredCostmap& costmap() { return *costmap_; }
  // The static layer alone, inflated; cached until the next map.
  const CostGrid& StaticCosts();
  const std::string& global_frame() const { return global_frame_; }
  bool ready() const { return !use_static_map_ || costmap_->has_static_map(); }
  double robot_radius() const { return robot_radius_; }
  ros::Time last_scan_time() const { return last_scan_; }
  // Forgets sensed obstacles outside the square of side `side` [m] around (x, y) in global_frame; 0 = all.
  void ClearObstacles(double x, double y, double side);
  // Feeds one scan (already validated) taken by a robot whose base is at `robot` in global_frame.
  void AddScan(const sensor_msgs::LaserScan& scan);
  // Copies `source`'s static-map obstacles into this costmap (see LayeredCostmap::SetPrior), through the TF
  // from source's frame to this one; keeps the robot's own disc free. False (prior dropped) without TF.
  bool SetPriorFrom(CostmapRos& source);
  bool use_static_prior() const { return use_static_prior_; }
  // Marks obstacles the bumpers felt: `points` [m] in robot_base_frame, through the latest TF. Number marked
  // (0 with bumper_layer/enabled false or without TF). They stay bumper_layer/keep_time [s].
  int AddContacts(const std::vector<Point2>& points);
  void ClearContacts();
  // The last scan's echoes in global_frame in beam order (NaN for beams without an echo) and the sensor's
  // position then: input of the moving-obstacle tracker. `last_points_stamp` is zero before the first scan.
  const std::vector<Point2>& last_points() const { return last_points_; }
  const Point2& last_sensor() const { return last_sensor_; }
  ros::Time last_points_stamp() const { return last_points_stamp_; }

 private:
  void OnMap(const nav_msgs::OccupancyGrid::ConstPtr& map);
  void Publish(const ros::TimerEvent&);

  std::string name_;
  std::string global_frame_, robot_base_frame_;
  bool rolling_window_ = false;
  bool use_static_map_ = true;
  bool use_static_prior_ = false;
  double robot_radius_ = 0.18;
  // [m] scan cells and map-prior cells this close to the robot's centre are dropped (the robot's own plates, a
  // localization error putting it into a wall). Smaller than robot_radius: with the whole disc cleared, a jamb
  // the body had reached vanished from the local costmap and nothing stopped the body going further in.
  double clearing_radius_ = 0.16;
  double transform_tolerance_ = 0.3;
  bool use_contacts_ = true;
  double contact_keep_time_ = 120.0;
  std::unique_ptr<LayeredCostmap> costmap_;
  bool dirty_ = true;
  bool static_dirty_ = true;
  CostGrid static_costs_;
  tf2_ros::Buffer* tf_;
  ros::Time last_scan_;
  std::vector<Point2> last_points_;
  Point2 last_sensor_;
  ros::Time last_points_stamp_;
  ros::Subscriber map_sub_;
  ros::Publisher costmap_pub_;
  ros::Timer publish_timer_;
};

}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_ROS_COSTMAP_ROS_H_
