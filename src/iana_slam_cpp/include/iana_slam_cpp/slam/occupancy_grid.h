// Log-odds occupancy grid that grows with the mapped area, filled by ray casting scans, and
// its trinary export (the nav_msgs/OccupancyGrid convention: -1 unknown, 0 free, 100 occupied).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "iana_slam_cpp/slam/grid2d.h"
#include "iana_slam_cpp/slam/pose2.h"
#include "iana_slam_cpp/slam/range_scan.h"

namespace iana_slam_cpp {
namespace slam {

// A finished map in ROS layout: row-major, row 0 at the lowest y, origin = lower-left corner.
struct OccupancyMap {
  double resolution = 0.05;  // m per cell
  double origin_x = 0.0;     // m
  double origin_y = 0.0;     // m
  double origin_yaw = 0.0;   // rad
  int width = 0;
  int height = 0;
  std::vector<int8_t> data;  // -1 unknown, 0 free, 100 occupied
};

struct OccupancyGridOptions {
  double resolution = 0.05;      // m
  double hit_probability = 0.7;  // P(occupied | hit); Cartographer and GMapping use ~0.55-0.7
  double miss_probability = 0.4; // P(occupied | beam passed through)
  double clamp_log_odds = 6.0;   // keeps a cell able to change within a handful of scans
  double occupied_threshold = 0.65;  // same thresholds as map_server, so PGM and topic agree
  double free_threshold = 0.196;
};

// False (and why in *error) unless 0.5 < hit_probability < 1, 0 < miss_probability < 0.5,
// 0 < free_threshold < 0.5 < occupied_threshold < 1, resolution > 0 and clamp_log_odds > 0 (NaN fails).
bool ValidOccupancyGridOptions(const OccupancyGridOptions& options, std::string* error);

// Largest t in [0, max_length] such that origin + s * direction (unit) lies inside the convex polygon
// `hull` (counter-clockwise) shrunk by `margin` [m] (every edge moved inwards) for all s in [0, t];
// -1 if origin lies outside it (Cyrus-Beck clipping).
double ClipToConvexPolygon(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& origin,
                           const Eigen::Vector2d& direction, double max_length, double margin = 0.0);

class OccupancyGrid {
 public:
  explicit OccupancyGrid(const OccupancyGridOptions& options = OccupancyGridOptions());

  // Ray casts `points` (sensor frame [m], valid returns only) from `sensor_pose`: cells along
  // each ray get a miss, the end cell a hit.
  void InsertScan(const Pose2& sensor_pose, const PointCloud2D& points);
  // A no-return beam at `angle` [rad] (sensor frame) clears cells up to `length` [m].
  void InsertFreeRay(const Pose2& sensor_pose, double angle, double length);

  // Probability of occupancy of the cell at world (x, y) [m]; 0.5 when unknown.
  double Probability(double x, double y) const;
  bool IsKnown(double x, double y) const;

  // Convex hull [m] (counter-clockwise, outer cell corners) of the cells above occupied_threshold;
  // empty if fewer than three corners span an area.
  std::vector<Eigen::Vector2d> OccupiedHull() const;

  OccupancyMap ToMap() const;
  void Clear();
  const Grid2D<float>& log_odds() const { return grid_; }
  const OccupancyGridOptions& options() const { return options_; }

 private:
  void UpdateCell(int ix, int iy, float delta);
  void Ray(int x0, int y0, int x1, int y1, bool mark_end);

  OccupancyGridOptions options_;
  float hit_;
  float miss_;
  Grid2D<float> grid_;  // log-odds, NaN = never observed
};

}  // namespace slam
}  // namespace iana_slam_cpp
