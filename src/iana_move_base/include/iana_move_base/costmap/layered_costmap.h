// A costmap made of a static layer (from a map), an obstacle layer (from range scans, ray-traced clearing)
// and an inflation layer, optionally rolling with the robot (local costmap).
#ifndef IANA_MOVE_BASE_COSTMAP_LAYERED_COSTMAP_H_
#define IANA_MOVE_BASE_COSTMAP_LAYERED_COSTMAP_H_

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "iana_move_base/costmap/grid.h"
#include "iana_move_base/costmap/inflation.h"

namespace iana_move_base {

struct ObstacleLayerConfig {
  double obstacle_range = 2.5;  // [m] readings closer than this mark an obstacle
  double raytrace_range = 3.0;  // [m] free space is cleared along each beam up to this distance
  bool inf_is_valid = true;     // true: a beam with no echo (inf/over range) clears up to raytrace_range
};

struct CostmapConfig {
  InflationConfig inflation;
  ObstacleLayerConfig obstacles;
  bool track_unknown_space = true;  // false: never-seen cells count as free
  int lethal_threshold = 65;        // [occupancy %] map cells at or above this are obstacles
  bool use_static_map = true;
  bool use_obstacles = true;
};

// A scan already transformed into the costmap frame: sensor origin and beam end points [m].
struct ScanInFrame {
  double origin_x = 0.0, origin_y = 0.0;
  std::vector<double> end_x, end_y;
  std::vector<bool> hit;  // true: a real echo at the end point; false: no echo, clear only
};

class LayeredCostmap {
 public:
  explicit LayeredCostmap(const CostmapConfig& config) : config_(config) {}

  // Static layer from OccupancyGrid data (-1 unknown, 0..100 occupancy), resizing the costmap to the map.
  void SetStaticMap(const GridGeometry& geometry, const std::vector<int8_t>& occupancy);
  // Fixed-size costmap without a static map (the rolling local costmap).
  void Resize(const GridGeometry& geometry);
  // Moves a rolling costmap so that it is centred on (x, y) [m], keeping the obstacles still inside.
  void Recentre(double x, double y);

  // Ray-traces one scan: clears along every beam, then marks the echoes within obstacle_range.
  void AddScan(const ScanInFrame& scan);
  // Forgets the obstacle layer outside the axis-aligned square of side `side` [m] centred on (x, y);
  // side <= 0 forgets all of it (move_base's ClearCostmapRecovery semantics).
  void ClearObstaclesOutside(double x, double y, double side);
  // Marks the cells under a circular robot free in the obstacle layer (the robot is not an obstacle).
  void ClearFootprint(double x, double y, double radius);

  // Prior layer: the static-map obstacles of `source` (a costmap with a static map, e.g. the global one) copied
  // into this grid through the rigid transform p_here = R(yaw) p_source + (tx, ty). For the rolling local
  // costmap: walls the lidar cannot see (glass; a thin wall seen edge-on from a doorway, whose end the
  // ray-traced clearing erases) stay obstacles for the local planner. Cells within `keep_free` [m] of
  // (robot_x, robot_y) are left out, so that a localization error never puts the robot inside a wall.
  // Forgotten by Recentre (call again after it) and by ClearPrior.
  void SetPrior(const LayeredCostmap& source, double tx, double ty, double yaw, double robot_x, double robot_y,
                double keep_free);
  void ClearPrior() { prior_.clear(); }
  // True if a prior (static-map) obstacle cell's centre lies within `radius` [m] of (x, y).
  bool PriorNear(double x, double y, double radius) const;
  // Contact layer: obstacles the bumpers felt (glass, objects below the lidar plane) at (x, y) [m] in this
  // costmap's frame, felt at `stamp` [s]. The scan cannot clear them (its beams pass through what it cannot
  // see, so ray-traced clearing would erase the mark and the robot would push into the glass again) and the
  // recoveries' clearing keeps them; they expire by ForgetContactsBefore and go with ClearContacts.
  void AddContact(double x, double y, double stamp);
  // Drops the contacts felt before `stamp` [s]; true if any was dropped.
  bool ForgetContactsBefore(double stamp);
  void ClearContacts() { contacts_.clear(); }
  size_t contact_count() const { return contacts_.size(); }
  // Combines the layers and inflates; call before reading costs().
  void Update();
  const CostGrid& costs() const { return master_; }
  // Per cell of costs(), set by Update: 1 if a scan, the static map or the prior has ever said what is there.
  // With track_unknown_space false the costs call never-seen cells free; backing off must not trust that
  // (the lidar's dead angle behind the robot).
  const std::vector<uint8_t>& observed() const { return observed_; }
  const GridGeometry& geometry() const { return master_.geometry; }
  bool has_static_map() const { return has_static_; }
  const CostmapConfig& config() const { return config_; }
  // Static layer with inflation only (no sensor data): lets move_base tell "blocked now" from "unreachable".
  CostGrid StaticOnly() const;

 private:
  void ClearRay(double x0, double y0, double x1, double y1);

  CostmapConfig config_;
  bool has_static_ = false;
  std::vector<uint8_t> static_;    // kFree / kLethal / kUnknown
  std::vector<uint8_t> obstacle_;  // kUnknown = no observation, kFree = seen free, kLethal = seen obstacle
  std::vector<uint8_t> prior_;     // empty, or kFree / kLethal from another costmap's static map
  struct Contact {
    double x, y, stamp;
  };
  std::vector<Contact> contacts_;  // world coordinates, so that a rolling or regrown grid keeps them in place
  CostGrid master_;
  std::vector<uint8_t> observed_;
};

// Cost grid [0..255] to OccupancyGrid data: 0 -> 0, 1..252 -> 1..98, 253 -> 99, 254 -> 100, 255 -> -1.
std::vector<int8_t> ToOccupancy(const std::vector<uint8_t>& cost);

// Cells on the segment between two cells (Bresenham), both ends included.
template <typename Visit>
void TraceLine(int x0, int y0, int x1, int y1, Visit visit) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  while (true) {
    if (!visit(x0, y0)) return;
    if (x0 == x1 && y0 == y1) return;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_COSTMAP_LAYERED_COSTMAP_H_
