// Global planner: cost-aware A* (or Dijkstra) on a costmap, 8-connected (Moore) or 4-connected
// (von Neumann, the thesis' global_planner baseline), with a cost-preserving any-angle smoothing pass.
#ifndef IANA_MOVE_BASE_PLANNING_GLOBAL_PLANNER_H_
#define IANA_MOVE_BASE_PLANNING_GLOBAL_PLANNER_H_

#include <string>
#include <vector>

#include "iana_move_base/costmap/grid.h"

namespace iana_move_base {

struct GlobalPlannerConfig {
  int connectivity = 8;        // 8 (Moore) or 4 (von Neumann)
  bool use_astar = true;       // false: Dijkstra (same result, more cells expanded)
  bool allow_unknown = false;  // true: plan through never-seen cells (frontier goals), at unknown_cost
  // Step cost = length [cells] * (neutral_cost + cost_factor * cell cost). neutral_cost is the price of
  // one free cell; cost_factor sets how hard the path keeps off walls where there is room.
  double neutral_cost = 50.0;
  double cost_factor = 0.8;
  int unknown_cost = 200;      // [0..252] cell cost assumed for unknown cells when allow_unknown
  bool smooth = true;          // shortcut the grid path where a straight line costs no more
  double goal_tolerance = 0.0; // [m] if the goal cell is blocked, accept the cheapest free cell this close
};

struct Point2 {
  double x = 0.0, y = 0.0;  // [m]
};

struct PlanResult {
  bool ok = false;
  std::string error;          // why there is no plan
  std::vector<Point2> path;   // world [m], start first, spaced about one cell
  double cost = 0.0;          // accumulated step cost of the (unsmoothed) grid path
  std::vector<int> cells;     // the grid path (cell indices) before smoothing
  size_t expanded = 0;        // cells taken off the open list (for benchmarks)
};

class GlobalPlanner {
 public:
  explicit GlobalPlanner(const GlobalPlannerConfig& config) : config_(config) {}
  // Plans from start to goal [m, grid frame] on `grid`.
  PlanResult Plan(const CostGrid& grid, Point2 start, Point2 goal);
  // Step cost into a cell of cost `c`, per cell length; negative if the cell cannot be entered.
  double CellPenalty(uint8_t c, bool escaping) const;
  const GlobalPlannerConfig& config() const { return config_; }

 private:
  std::vector<int> Smooth(const CostGrid& grid, const std::vector<int>& cells) const;
  double LineCost(const CostGrid& grid, int a, int b, bool* ok) const;

  GlobalPlannerConfig config_;
  std::vector<double> g_;       // reused between plans
  std::vector<int> parent_;
  std::vector<unsigned> stamp_;   // g_/parent_ valid for this run
  std::vector<unsigned> closed_;  // expanded in this run
  unsigned run_ = 0;
};

}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_PLANNING_GLOBAL_PLANNER_H_
