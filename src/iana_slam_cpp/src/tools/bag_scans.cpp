#include "bag_scans.h"

#include <cstdio>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include "../ros/msg_conversion.h"

namespace iana_slam_cpp {
namespace tools {

bool ReadBagScans(const std::string& path, const std::string& scan_topic, const std::string& odom_frame,
                  const std::string& base_frame, std::vector<io::LaserRecord>* records, size_t* skipped,
                  std::string* error) {
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    *error = path + ": " + e.what();
    return false;
  }
  rosbag::View all(bag);
  const ros::Duration span = all.getEndTime() - all.getBeginTime();
  // The whole bag's TF in one buffer, so every scan can be looked up at its own stamp.
  tf2::BufferCore tf(span + ros::Duration(10.0));
  std::vector<sensor_msgs::LaserScan::ConstPtr> scans;
  for (const rosbag::MessageInstance& m : all) {
    if (m.getTopic() == "/tf" || m.getTopic() == "tf" || m.getTopic() == "/tf_static" || m.getTopic() == "tf_static") {
      const bool is_static = m.getTopic().find("static") != std::string::npos;
      if (auto msg = m.instantiate<tf2_msgs::TFMessage>()) {
        for (const auto& t : msg->transforms) tf.setTransform(t, "bag", is_static);
      }
    } else if (m.getTopic() == scan_topic || m.getTopic() == "/" + scan_topic) {
      if (auto s = m.instantiate<sensor_msgs::LaserScan>()) scans.push_back(s);
    }
  }
  *skipped = 0;
  for (const auto& s : scans) {
    try {
      const auto odom_base = tf.lookupTransform(odom_frame, base_frame, s->header.stamp);
      const auto odom_laser = tf.lookupTransform(odom_frame, s->header.frame_id, s->header.stamp);
      bool upside_down = false;
      io::LaserRecord r;
      r.odom = ros_conversion::ToPose2(odom_base.transform);
      const slam::Pose2 laser = ros_conversion::ToPose2(odom_laser.transform, &upside_down);
      r.laser_offset = slam::Between(r.odom, laser);
      r.scan = ros_conversion::ToRangeScan(*s, upside_down);
      r.time = s->header.stamp.toSec();
      char stamp[32];
      std::snprintf(stamp, sizeof(stamp), "%u.%09u", s->header.stamp.sec, s->header.stamp.nsec);
      r.ipc_timestamp = stamp;
      records->push_back(std::move(r));
    } catch (const tf2::TransformException&) {
      ++*skipped;
    }
  }
  return true;
}

}  // namespace tools
}  // namespace iana_slam_cpp
