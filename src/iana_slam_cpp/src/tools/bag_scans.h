// Reads sensor_msgs/LaserScan messages and their odometry (from the bag's TF) out of a ROS 1
// bag, for slam_offline. Lives with the tools, not the core: it needs rosbag and tf2.
#pragma once

#include <string>
#include <vector>

#include "iana_slam_cpp/io/carmen_log.h"

namespace iana_slam_cpp {
namespace tools {

// Every scan on `scan_topic` whose stamp has odom -> base_frame and odom -> scan frame in the
// bag's /tf and /tf_static becomes a LaserRecord (timestamp printed with 9 decimals); scans
// without TF are counted in *skipped.
bool ReadBagScans(const std::string& path, const std::string& scan_topic, const std::string& odom_frame,
                  const std::string& base_frame, std::vector<io::LaserRecord>* records, size_t* skipped,
                  std::string* error);

}  // namespace tools
}  // namespace iana_slam_cpp
