#include "iana_slam_cpp/slam/range_scan.h"

#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace iana_slam_cpp {
namespace slam {

PointCloud2D ScanToPoints(const RangeScan& scan, const ScanFilterOptions& options) {
  PointCloud2D points;
  points.reserve(scan.ranges.size());
  const double lo = std::max(options.min_range, scan.range_min);
  const double hi = scan.range_max > 0.0 ? std::min(options.max_range, scan.range_max) : options.max_range;
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r <= 0.0 || r < lo || r >= hi) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    points.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)));
  }
  return points;
}

std::vector<float> NoReturnAngles(const RangeScan& scan, const ScanFilterOptions& options) {
  std::vector<float> angles;
  const double hi = scan.range_max > 0.0 ? std::min(options.max_range, scan.range_max) : options.max_range;
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (std::isnan(r) || !(r >= hi)) continue;  // +inf passes, -inf (too close) does not
    angles.push_back(static_cast<float>(scan.angle_min + static_cast<double>(i) * scan.angle_increment));
  }
  return angles;
}

PointCloud2D VoxelFilter(const PointCloud2D& points, double voxel_size) {
  if (voxel_size <= 0.0) return points;
  PointCloud2D out;
  out.reserve(points.size());
  std::unordered_set<uint64_t> seen;
  seen.reserve(points.size() * 2);
  for (const auto& p : points) {
    const int64_t ix = static_cast<int64_t>(std::floor(p.x() / voxel_size));
    const int64_t iy = static_cast<int64_t>(std::floor(p.y() / voxel_size));
    const uint64_t key = (static_cast<uint64_t>(ix) << 32) ^ static_cast<uint64_t>(iy & 0xffffffff);
    if (seen.insert(key).second) out.push_back(p);
  }
  return out;
}

PointCloud2D TransformPoints(const PointCloud2D& points, const Pose2& pose) {
  PointCloud2D out;
  out.reserve(points.size());
  const float c = static_cast<float>(std::cos(pose.theta)), s = static_cast<float>(std::sin(pose.theta));
  const float tx = static_cast<float>(pose.x), ty = static_cast<float>(pose.y);
  for (const auto& p : points) out.emplace_back(tx + c * p.x() - s * p.y(), ty + s * p.x() + c * p.y());
  return out;
}

}  // namespace slam
}  // namespace iana_slam_cpp
