// Reader for CARMEN logs (FLASER, ROBOTLASER1, ODOM, PARAM), plain or gzip-compressed.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "iana_slam_cpp/slam/pose2.h"
#include "iana_slam_cpp/slam/range_scan.h"

namespace iana_slam_cpp {
namespace io {

// One laser message with the odometry pose of the robot at the same instant.
struct LaserRecord {
  std::string ipc_timestamp;  // verbatim from the log, so outputs match the relation files
  double time = 0.0;          // the same as a number [s]
  slam::RangeScan scan;
  slam::Pose2 odom;           // robot pose in the odometry frame
  slam::Pose2 laser_offset;   // sensor pose in the robot frame
};

struct CarmenLogStats {
  size_t lines = 0;
  size_t lasers = 0;
  size_t odometry = 0;
  size_t params = 0;
  size_t malformed = 0;  // lines of a known type that could not be parsed (skipped)
};

// Parses one line; returns true and fills `record` for a laser message. PARAM lines update
// the front laser offset that later FLASER lines use.
class CarmenParser {
 public:
  bool ParseLine(const std::string& line, LaserRecord* record);
  const CarmenLogStats& stats() const { return stats_; }
  const std::vector<std::pair<std::string, slam::Pose2>>& odometry() const { return odometry_; }

 private:
  bool ParseFlaser(const std::vector<std::string>& t, LaserRecord* r);
  bool ParseRobotLaser(const std::vector<std::string>& t, LaserRecord* r);
  void ParseParam(const std::vector<std::string>& t);

  double front_offset_x_ = 0.0;  // m, PARAM robot_frontlaser_offset
  double front_offset_y_ = 0.0;  // m, PARAM robot_frontlaser_side_offset
  double front_offset_theta_ = 0.0;  // rad, PARAM robot_frontlaser_angular_offset
  bool have_offset_param_ = false;
  std::vector<std::pair<std::string, slam::Pose2>> odometry_;
  CarmenLogStats stats_;
};

// Reads a whole log (gzip or plain); calls `on_laser` for each laser message in order.
// Returns false with a message when the file cannot be opened.
bool ReadCarmenLog(const std::string& path, const std::function<void(const LaserRecord&)>& on_laser,
                   CarmenLogStats* stats, std::string* error);

}  // namespace io
}  // namespace iana_slam_cpp
