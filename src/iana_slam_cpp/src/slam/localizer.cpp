#include "iana_slam_cpp/slam/localizer.h"

namespace iana_slam_cpp {
namespace slam {

Localizer::Localizer(const SlamOptions& slam_options, const LocalizerOptions& options, const OccupancyMap& map)
    : slam_options_(slam_options),
      options_(options),
      map_(map),
      field_(map.resolution, slam_options.field_sigma) {
  // Occupied cells become hits at their centres (the map's own resolution sets the field's).
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      if (map.data[static_cast<size_t>(y) * map.width + x] != 100) continue;
      field_.AddHit(static_cast<float>(map.origin_x + (x + 0.5) * map.resolution),
                    static_cast<float>(map.origin_y + (y + 0.5) * map.resolution));
    }
  }
  matcher_ = std::make_unique<BranchAndBoundMatcher>(field_, slam_options.loop_bnb_depth);
}

void Localizer::RequestRelocalization(const Pose2& guess) {
  relocalize_pending_ = true;
  guess_ = guess;
}

void Localizer::SetPose(const Pose2& pose) {
  pose_ = pose;
  relocalize_pending_ = false;
  if (have_last_) map_to_odom_ = pose_ * last_odom_.Inverse();
}

LocalizationResult Localizer::Track(const RangeScan& scan, const Pose2& odom, const Pose2& laser_offset) {
  LocalizationResult result;
  Pose2 predicted = have_last_ ? pose_ * Between(last_odom_, odom) : pose_;
  have_last_ = true;
  last_odom_ = odom;
  const PointCloud2D points =
      VoxelFilter(ScanToPoints(scan, slam_options_.filter), slam_options_.filter.voxel_size);
  const bool usable = static_cast<int>(points.size()) >= slam_options_.min_points;
  if (relocalize_pending_) {
    relocalize_pending_ = false;
    Pose2 found;
    double score = 0.0;
    if (usable && matcher_->Match(points, guess_ * laser_offset, options_.relocalize_linear_window,
                                  options_.relocalize_angular_window, options_.relocalize_min_score, &found, &score)) {
      predicted = found * laser_offset.Inverse();
      result.relocalized = true;
    } else {
      predicted = guess_;
      result.relocalize_failed = true;
    }
  }
  pose_ = predicted;
  if (usable) {
    const Pose2 sensor_guess = predicted * laser_offset;
    Pose2 coarse, fine;
    CorrelativeSearch(field_, points, sensor_guess, slam_options_.frontend_window, &coarse);
    const double score = RefinePose(field_, points, coarse, sensor_guess, slam_options_.refine, &fine);
    result.score = score;
    if (score >= options_.tracking_min_score) {
      pose_ = fine * laser_offset.Inverse();
      result.matched = true;
    }
  }
  result.pose = pose_;
  map_to_odom_ = pose_ * odom.Inverse();
  return result;
}

}  // namespace slam
}  // namespace iana_slam_cpp
