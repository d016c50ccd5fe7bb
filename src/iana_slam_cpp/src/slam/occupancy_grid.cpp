#include "iana_slam_cpp/slam/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace iana_slam_cpp {
namespace slam {

namespace {
float LogOdds(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }
}  // namespace

bool ValidOccupancyGridOptions(const OccupancyGridOptions& o, std::string* error) {
  // Written as "!(inside)" so that NaN fails every test.
  const char* what = nullptr;
  if (!(o.hit_probability > 0.5 && o.hit_probability < 1.0)) what = "hit_probability must be in (0.5, 1)";
  else if (!(o.miss_probability > 0.0 && o.miss_probability < 0.5)) what = "miss_probability must be in (0, 0.5)";
  else if (!(o.free_threshold > 0.0 && o.free_threshold < 0.5)) what = "free_threshold must be in (0, 0.5)";
  else if (!(o.occupied_threshold > 0.5 && o.occupied_threshold < 1.0)) what = "occupied_threshold must be in (0.5, 1)";
  else if (!(o.resolution > 0.0)) what = "resolution must be > 0";
  else if (!(o.clamp_log_odds > 0.0)) what = "clamp_log_odds must be > 0";
  if (what != nullptr && error != nullptr) *error = what;
  return what == nullptr;
}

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

std::vector<Eigen::Vector2d> OccupancyGrid::OccupiedHull() const {
  const float occ = LogOdds(options_.occupied_threshold);
  const double r = grid_.resolution();
  // The outer corners of each row's first and last occupied cell hold the hull of all of them.
  std::vector<Eigen::Vector2d> corners;
  for (int iy = 0; iy < grid_.height(); ++iy) {
    int lo = -1, hi = -1;
    for (int ix = 0; ix < grid_.width(); ++ix) {
      if (!(grid_.At(ix, iy) > occ)) continue;  // NaN (never observed) is not occupied
      if (lo < 0) lo = ix;
      hi = ix;
    }
    if (lo < 0) continue;
    const double y0 = grid_.origin_y() + iy * r, y1 = y0 + r;
    const double x0 = grid_.origin_x() + lo * r, x1 = grid_.origin_x() + (hi + 1) * r;
    corners.insert(corners.end(), {{x0, y0}, {x0, y1}, {x1, y0}, {x1, y1}});
  }
  // Andrew's monotone chain.
  std::sort(corners.begin(), corners.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  if (corners.size() < 3) return {};
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> hull(2 * corners.size());
  size_t k = 0;
  for (size_t i = 0; i < corners.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], corners[i]) <= 0) --k;
    hull[k++] = corners[i];
  }
  for (size_t i = corners.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], corners[i - 1]) <= 0) --k;
    hull[k++] = corners[i - 1];
  }
  hull.resize(k - 1);
  if (hull.size() < 3) return {};
  return hull;
}

double ClipToConvexPolygon(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& origin,
                           const Eigen::Vector2d& direction, double max_length, double margin) {
  if (hull.size() < 3) return -1.0;
  double t = max_length;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d e = hull[(i + 1) % hull.size()] - hull[i];
    const double length = e.norm();
    if (!(length > 0.0)) continue;
    const Eigen::Vector2d w = origin - hull[i];
    // distance left of the edge beyond the margin, and how fast the ray loses it
    const double inside = (e.x() * w.y() - e.y() * w.x()) / length - margin;
    const double rate = (e.x() * direction.y() - e.y() * direction.x()) / length;
    if (inside < 0.0) return -1.0;
    if (rate < 0.0) t = std::min(t, inside / -rate);
  }
  return t;
}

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
