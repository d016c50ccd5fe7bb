// A planar laser scan in the core's own types, and the preprocessing that turns it into points.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "iana_slam_cpp/slam/pose2.h"

namespace iana_slam_cpp {
namespace slam {

// Ranges [m] at angles angle_min + i * angle_increment [rad] in the sensor frame.
struct RangeScan {
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_min = 0.0;  // readings below this (and 0) are "no measurement"
  double range_max = 0.0;  // readings at or above this are "no return"
  std::vector<float> ranges;
};

using PointCloud2D = std::vector<Eigen::Vector2f>;

struct ScanFilterOptions {
  double min_range = 0.1;    // m; closer returns are the robot itself or sensor noise
  double max_range = 30.0;   // m; farther returns are too sparse and noisy to match against
  double voxel_size = 0.05;  // m; one point per cell keeps the matcher cost bounded
};

// Returns the valid returns as points in the sensor frame; NaN, inf, zero, negative and
// out-of-range readings are dropped (a dead sector simply yields no points).
PointCloud2D ScanToPoints(const RangeScan& scan, const ScanFilterOptions& options);

// Sensor-frame angles [rad] of the beams that returned nothing within range: +inf (REP 117) or a reading
// at or beyond range_max (or the filter's max_range). NaN, 0, negative and too-close readings carry no
// information (dropouts, a shadowed sector) and are not listed.
std::vector<float> NoReturnAngles(const RangeScan& scan, const ScanFilterOptions& options);

// Keeps the first point that falls into each square voxel of edge voxel_size [m]; the order
// of the scan makes this deterministic, and one point per voxel bounds the matcher cost.
PointCloud2D VoxelFilter(const PointCloud2D& points, double voxel_size);

// Applies a rigid transform to every point.
PointCloud2D TransformPoints(const PointCloud2D& points, const Pose2& pose);

}  // namespace slam
}  // namespace iana_slam_cpp
