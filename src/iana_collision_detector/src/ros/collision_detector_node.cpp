// ROS wrapper of the frontal-sector distance: scan in, distance ahead and the considered beams out.
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Float32.h>
#include <tf2/utils.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <limits>
#include <string>

#include "iana_collision_detector/frontal_sector.h"

namespace iana_collision_detector {

class CollisionDetectorNode {
 public:
  CollisionDetectorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : tf_listener_(tf_buffer_) {
    pnh.param("sector_width", config_.sector_width, M_PI / 4.0);
    pnh.param("too_close_min_count", config_.too_close_min_count, 0);
    pnh.param<std::string>("base_frame", base_frame_, "base_link");
    // Without an explicit sensor_yaw the mount comes from TF (the URDF), so a changed mount needs no edit here.
    if (pnh.getParam("sensor_yaw", config_.sensor_yaw)) {
      have_sensor_yaw_ = true;
      ROS_INFO("collision_detector: sensor yaw %.3f rad from parameter", config_.sensor_yaw);
    }
    if (!(config_.sector_width > 0.0 && config_.sector_width <= 2.0 * M_PI)) {
      ROS_ERROR("collision_detector: sector_width %.3f rad outside (0, 2 pi], using pi/4", config_.sector_width);
      config_.sector_width = M_PI / 4.0;
    }
    distance_pub_ = nh.advertise<std_msgs::Float32>("iana/collision_detector/collision_ahead", 10);
    considered_pub_ = nh.advertise<sensor_msgs::LaserScan>("iana/collision_detector/considered_scan", 2);
    scan_sub_ = nh.subscribe("scan", 2, &CollisionDetectorNode::OnScan, this);
  }

 private:
  bool ResolveSensorYaw(const std::string& sensor_frame) {
    if (have_sensor_yaw_) return true;
    try {
      const geometry_msgs::TransformStamped t =
          tf_buffer_.lookupTransform(base_frame_, sensor_frame, ros::Time(0), ros::Duration(0.1));
      config_.sensor_yaw = tf2::getYaw(t.transform.rotation);
      have_sensor_yaw_ = true;
      ROS_INFO("collision_detector: %s is yawed %.1f deg in %s (from TF)", sensor_frame.c_str(),
               config_.sensor_yaw * 180.0 / M_PI, base_frame_.c_str());
      return true;
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(5.0, "collision_detector: waiting for TF %s -> %s: %s", base_frame_.c_str(),
                        sensor_frame.c_str(), e.what());
      return false;
    }
  }

  void OnScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    if (!ResolveSensorYaw(msg->header.frame_id)) return;
    RangeScan scan;
    scan.angle_min = msg->angle_min;
    scan.angle_increment = msg->angle_increment;
    scan.range_min = msg->range_min;
    scan.range_max = msg->range_max;
    scan.ranges = msg->ranges;
    const std::string error = ValidateScan(scan);
    if (!error.empty()) {
      ROS_ERROR_THROTTLE(5.0, "collision_detector: ignoring malformed scan: %s", error.c_str());
      return;
    }
    const FrontalSectorResult result = DistanceToClosestObstacleAhead(scan, config_);
    if (!result.valid) {
      ROS_WARN_THROTTLE(5.0, "collision_detector: no usable reading in the frontal sector, reporting 0 m");
    }
    std_msgs::Float32 distance;
    distance.data = result.distance;
    distance_pub_.publish(distance);
    if (considered_pub_.getNumSubscribers() > 0) {
      sensor_msgs::LaserScan considered = *msg;
      for (size_t i = 0; i < considered.ranges.size(); ++i) {
        if (!result.in_sector[i]) considered.ranges[i] = std::numeric_limits<float>::quiet_NaN();
      }
      if (considered.intensities.size() != considered.ranges.size()) considered.intensities.clear();
      considered_pub_.publish(considered);
    }
  }

  FrontalSectorConfig config_;
  bool have_sensor_yaw_ = false;
  std::string base_frame_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Publisher distance_pub_;
  ros::Publisher considered_pub_;
  ros::Subscriber scan_sub_;
};

}  // namespace iana_collision_detector

int main(int argc, char** argv) {
  ros::init(argc, argv, "collision_detector");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  iana_collision_detector::CollisionDetectorNode node(nh, pnh);
  ros::spin();
  return 0;
}
