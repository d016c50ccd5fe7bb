// Localization on a fixed, loaded map: the robot pose is tracked by matching every scan
// against the map's likelihood field from the odometry prediction; the map is never changed.
// A relocalization request searches a large window around a pose guess with branch and bound.
#pragma once

#include <memory>

#include "iana_slam_cpp/slam/likelihood_field.h"
#include "iana_slam_cpp/slam/occupancy_grid.h"
#include "iana_slam_cpp/slam/scan_matcher.h"
#include "iana_slam_cpp/slam/slam_options.h"

namespace iana_slam_cpp {
namespace slam {

struct LocalizerOptions {
  double relocalize_linear_window = 2.0;   // m half-width around the guess
  double relocalize_angular_window = 0.6;  // rad (35 deg) half-width
  double relocalize_min_score = 0.5;       // below this the guess is kept and a warning raised
  double tracking_min_score = 0.35;        // below this the scan is not trusted: odometry only
};

struct LocalizationResult {
  Pose2 pose;          // robot in the map frame
  double score = 0.0;  // mean field value of the scan at `pose`
  bool matched = false;
  bool relocalized = false;       // a pending relocalization succeeded with this scan
  bool relocalize_failed = false; // a pending relocalization found nothing good enough
};

class Localizer {
 public:
  Localizer(const SlamOptions& slam_options, const LocalizerOptions& options, const OccupancyMap& map);

  // Asks the next scan to search around `guess` (robot pose in the map).
  void RequestRelocalization(const Pose2& guess);
  // Sets the pose directly (no search), e.g. after a reset.
  void SetPose(const Pose2& pose);

  LocalizationResult Track(const RangeScan& scan, const Pose2& odom, const Pose2& laser_offset);
  const OccupancyMap& map() const { return map_; }
  Pose2 MapToOdom() const { return map_to_odom_; }

 private:
  SlamOptions slam_options_;
  LocalizerOptions options_;
  OccupancyMap map_;
  LikelihoodField field_;
  std::unique_ptr<BranchAndBoundMatcher> matcher_;
  bool have_last_ = false;
  Pose2 last_odom_;
  Pose2 pose_;
  bool relocalize_pending_ = false;
  Pose2 guess_;
  Pose2 map_to_odom_;
};

}  // namespace slam
}  // namespace iana_slam_cpp
