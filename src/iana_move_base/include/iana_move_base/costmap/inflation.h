// Inflation layer: turns lethal cells into a cost field that falls off with distance from obstacles.
#ifndef IANA_MOVE_BASE_COSTMAP_INFLATION_H_
#define IANA_MOVE_BASE_COSTMAP_INFLATION_H_

#include <vector>

#include "iana_move_base/costmap/grid.h"

namespace iana_move_base {

struct InflationConfig {
  // [m] robot radius 0.18 + 0.04 padding. The padding covers the discretisation: a robot anywhere in a cell
  // whose centre is 0.22 m from an obstacle point is at least 0.22 - 0.025·√2 = 0.185 m from it.
  double inscribed_radius = 0.22;
  double inflation_radius = 0.55;     // [m] cost is 0 beyond this distance from an obstacle
  double cost_scaling_factor = 5.0;   // [1/m] exponential decay rate of the cost outside the inscribed radius
  bool inflate_unknown = false;       // true: unknown cells near obstacles take the inflated cost too
};

// Cost of a cell whose centre is `distance` [m] from the nearest obstacle centre (costmap_2d's law):
// 254 at 0, 253 up to the inscribed radius, 252·exp(-k·(d - r_inscribed)) up to the inflation radius, 0 beyond.
uint8_t InflatedCost(double distance, const InflationConfig& config);

// Exact Euclidean distance [m] from every cell centre to the nearest cell with cost == kLethal
// (infinity where there is none). Two-pass separable transform, O(cells).
std::vector<float> DistanceToLethal(const CostGrid& grid);

// Writes max(own cost, inflated cost) into every cell; unknown cells stay unknown unless they fall within
// the inscribed radius (or inflate_unknown is set).
void Inflate(const InflationConfig& config, CostGrid* grid);

}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_COSTMAP_INFLATION_H_
