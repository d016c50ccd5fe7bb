// Distance to the closest obstacle in front of the robot from one planar range scan (thesis §3.7).
#ifndef IANA_COLLISION_DETECTOR_FRONTAL_SECTOR_H_
#define IANA_COLLISION_DETECTOR_FRONTAL_SECTOR_H_

#include <string>
#include <vector>

namespace iana_collision_detector {

// The geometry of one scan, as in sensor_msgs/LaserScan but free of ROS.
struct RangeScan {
  double angle_min = 0.0;        // [rad] angle of ranges[0] in the sensor frame
  double angle_increment = 0.0;  // [rad] between consecutive beams
  double range_min = 0.0;        // [m] shorter readings are not measurements
  double range_max = 0.0;        // [m] longer readings (and +inf) mean "nothing within range_max"
  std::vector<float> ranges;     // [m]
};

struct FrontalSectorConfig {
  // [rad] full opening angle of the sector, centred on the robot's +x axis.
  double sector_width = 0.785398;
  // [rad] yaw of the sensor frame in the robot frame (pi for IANA's lidar, which is mounted backwards).
  double sensor_yaw = 0.0;
  // Limited-FOV depth sensors (Kinect One, ZED) cannot see objects closer than range_min; when at least
  // this many beams of the sector read below range_min, an object is assumed right in front (distance 0).
  // 0 disables the rule (360° lidar: a short reading there is a dropout, not an obstacle).
  int too_close_min_count = 0;
};

struct FrontalSectorResult {
  // [m] closest obstacle in the sector; range_max if the sector is free; 0 if too close (see above) or
  // if the sector held no usable reading at all (fail-safe: a blind sensor must not look like free space).
  float distance = 0.0f;
  bool valid = false;             // false: no usable beam in the sector (distance is then 0)
  bool too_close = false;         // true: the too-close rule fired
  int beams_in_sector = 0;
  std::vector<bool> in_sector;    // per beam: considered (true) or outside the sector
};

// Returns an error message for scans that cannot be interpreted, empty if the scan is well formed.
std::string ValidateScan(const RangeScan& scan);

// Closest obstacle ahead. The scan must pass ValidateScan.
FrontalSectorResult DistanceToClosestObstacleAhead(const RangeScan& scan, const FrontalSectorConfig& config);

// Wraps an angle to (-pi, pi]. [rad]
double NormalizeAngle(double angle);

}  // namespace iana_collision_detector

#endif  // IANA_COLLISION_DETECTOR_FRONTAL_SECTOR_H_
