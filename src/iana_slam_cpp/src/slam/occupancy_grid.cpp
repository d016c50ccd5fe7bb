#include "iana_slam_cpp/slam/occupancy_grid.h"

#include <cmath>
#include <cstdlib>
#include <limits>

namespace iana_slam_cpp {
namespace slam {

namespace {
float LogOdds(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }
}  // namespace

OccupancyGrid::OccupancyGrid(const OccupancyGridOptions& options)
    : options_(options),
      hit_(LogOdds(options.hit_probability)),
      miss_(LogOdds(options.miss_probability)),
      grid_(options.resolution, std::numeric_limits<float>::quiet_NaN()) {}

void OccupancyGrid::Clear() { grid_.Clear(); }

void OccupancyGrid::UpdateCell(int ix, int iy, float delta) {
  float& v = grid_.At(ix, iy);
  if (std::isnan(v)) v = 0.0f;
  v += delta;
  const float c = static_cast<float>(options_.clamp_log_odds);
  if (v > c) v = c;
  if (v < -c) v = -c;
}

// Bresenham line from (x0, y0) to (x1, y1); every cell but the last gets a miss.
void OccupancyGrid::Ray(int x0, int y0, int x1, int y1, bool mark_end) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  int x = x0, y = y0;
  while (x != x1 || y != y1) {
    UpdateCell(x, y, miss_);
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y += sy;
    }
  }
  UpdateCell(x1, y1, mark_end ? hit_ : miss_);
}

void OccupancyGrid::InsertScan(const Pose2& sensor_pose, const PointCloud2D& points) {
  if (points.empty()) return;
  const PointCloud2D world = TransformPoints(points, sensor_pose);
  double min_x = sensor_pose.x, max_x = min_x, min_y = sensor_pose.y, max_y = min_y;
  for (const auto& p : world) {
    min_x = std::min<double>(min_x, p.x());
    max_x = std::max<double>(max_x, p.x());
    min_y = std::min<double>(min_y, p.y());
    max_y = std::max<double>(max_y, p.y());
  }
  grid_.EnsureCovers(min_x, min_y, max_x, max_y);
  const int sx = grid_.CellX(sensor_pose.x), sy = grid_.CellY(sensor_pose.y);
  for (const auto& p : world) Ray(sx, sy, grid_.CellX(p.x()), grid_.CellY(p.y()), true);
}

void OccupancyGrid::InsertFreeRay(const Pose2& sensor_pose, double angle, double length) {
  const double a = sensor_pose.theta + angle;
  const double ex = sensor_pose.x + length * std::cos(a), ey = sensor_pose.y + length * std::sin(a);
  grid_.EnsureCovers(std::min(sensor_pose.x, ex), std::min(sensor_pose.y, ey), std::max(sensor_pose.x, ex),
                     std::max(sensor_pose.y, ey));
  Ray(grid_.CellX(sensor_pose.x), grid_.CellY(sensor_pose.y), grid_.CellX(ex), grid_.CellY(ey), false);
}

double OccupancyGrid::Probability(double x, double y) const {
  const float v = grid_.Get(grid_.CellX(x), grid_.CellY(y));
  if (std::isnan(v)) return 0.5;
  return 1.0 / (1.0 + std::exp(-v));
}

bool OccupancyGrid::IsKnown(double x, double y) const { return !std::isnan(grid_.Get(grid_.CellX(x), grid_.CellY(y))); }

OccupancyMap OccupancyGrid::ToMap() const {
  OccupancyMap map;
  map.resolution = grid_.resolution();
  map.origin_x = grid_.origin_x();
  map.origin_y = grid_.origin_y();
  map.width = grid_.width();
  map.height = grid_.height();
  map.data.assign(static_cast<size_t>(map.width) * map.height, -1);
  const float occ = LogOdds(options_.occupied_threshold), fr = LogOdds(options_.free_threshold);
  const auto& d = grid_.data();
  for (size_t i = 0; i < d.size(); ++i) {
    const float v = d[i];
    if (std::isnan(v)) continue;
    if (v > occ) map.data[i] = 100;
    else if (v < fr) map.data[i] = 0;
  }
  return map;
}

}  // namespace slam
}  // namespace iana_slam_cpp
