#include "iana_collision_detector/frontal_sector.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace iana_collision_detector {

double NormalizeAngle(double angle) {
  angle = std::fmod(angle, 2.0 * M_PI);
  if (angle > M_PI) angle -= 2.0 * M_PI;
  if (angle <= -M_PI) angle += 2.0 * M_PI;
  return angle;
}

std::string ValidateScan(const RangeScan& scan) {
  std::ostringstream err;
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment) || scan.angle_increment == 0.0) {
    err << "angle_min/angle_increment not finite or increment zero";
  } else if (!std::isfinite(scan.range_min) || !std::isfinite(scan.range_max) || scan.range_max <= 0.0 ||
             scan.range_min < 0.0 || scan.range_min >= scan.range_max) {
    err << "range_min " << scan.range_min << " / range_max " << scan.range_max << " invalid";
  } else if (scan.ranges.empty()) {
    err << "no ranges";
  } else if (std::fabs(scan.angle_increment) * (scan.ranges.size() - 1) > 2.0 * M_PI + 1e-3) {
    err << scan.ranges.size() << " beams at " << scan.angle_increment << " rad span more than one turn";
  }
  return err.str();
}

FrontalSectorResult DistanceToClosestObstacleAhead(const RangeScan& scan, const FrontalSectorConfig& config) {
  FrontalSectorResult result;
  result.in_sector.assign(scan.ranges.size(), false);
  const double half_width = 0.5 * config.sector_width;
  float closest = std::numeric_limits<float>::infinity();
  int too_close = 0;
  bool any_usable = false;
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double angle_in_robot =
        NormalizeAngle(scan.angle_min + scan.angle_increment * static_cast<double>(i) + config.sensor_yaw);
    if (std::fabs(angle_in_robot) > half_width) continue;
    result.in_sector[i] = true;
    ++result.beams_in_sector;
    const float r = scan.ranges[i];
    if (std::isnan(r)) continue;  // no information in either direction
    if (r < scan.range_min) {
      ++too_close;
      continue;
    }
    any_usable = true;
    // +inf and beyond-range readings say "free up to range_max", never more.
    closest = std::min(closest, std::min(r, static_cast<float>(scan.range_max)));
  }
  if (config.too_close_min_count > 0 && too_close >= config.too_close_min_count) {
    result.too_close = true;
    result.valid = true;
    result.distance = 0.0f;
    return result;
  }
  result.valid = any_usable;
  result.distance = any_usable ? closest : 0.0f;
  return result;
}

}  // namespace iana_collision_detector
