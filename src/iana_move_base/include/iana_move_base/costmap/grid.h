// A 2D cost grid with its placement in the world; the common currency of layers and planners.
#ifndef IANA_MOVE_BASE_COSTMAP_GRID_H_
#define IANA_MOVE_BASE_COSTMAP_GRID_H_

#include <cmath>
#include <cstdint>
#include <vector>

namespace iana_move_base {

// Cell costs as in costmap_2d, so OccupancyGrid conversions and tools behave as users expect.
constexpr uint8_t kFree = 0;
constexpr uint8_t kInscribed = 253;  // robot centre here means the footprint touches an obstacle
constexpr uint8_t kLethal = 254;     // an obstacle
constexpr uint8_t kUnknown = 255;    // never observed

// Placement of a grid: cell (0,0) has its lower-left corner at (origin_x, origin_y), axis-aligned.
struct GridGeometry {
  double resolution = 0.05;  // [m/cell]
  double origin_x = 0.0;     // [m]
  double origin_y = 0.0;     // [m]
  int width = 0;             // [cells]
  int height = 0;            // [cells]

  bool Contains(int mx, int my) const { return mx >= 0 && my >= 0 && mx < width && my < height; }
  // World [m] to cell; false if outside the grid.
  bool WorldToMap(double wx, double wy, int* mx, int* my) const {
    *mx = static_cast<int>(std::floor((wx - origin_x) / resolution));
    *my = static_cast<int>(std::floor((wy - origin_y) / resolution));
    return Contains(*mx, *my);
  }
  // Cell centre in the world [m].
  void MapToWorld(int mx, int my, double* wx, double* wy) const {
    *wx = origin_x + (mx + 0.5) * resolution;
    *wy = origin_y + (my + 0.5) * resolution;
  }
  int Index(int mx, int my) const { return my * width + mx; }
  size_t Size() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
};

struct CostGrid {
  GridGeometry geometry;
  std::vector<uint8_t> cost;  // row-major, size geometry.Size()

  uint8_t At(int mx, int my) const { return cost[geometry.Index(mx, my)]; }
  void Reset(const GridGeometry& g, uint8_t value) {
    geometry = g;
    cost.assign(g.Size(), value);
  }
};

}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_COSTMAP_GRID_H_
