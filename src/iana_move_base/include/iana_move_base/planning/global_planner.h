// Global planner: cost-aware A* (or Dijkstra) on a costmap, 8-connected (Moore) or 4-connected
// (von Neumann, the thesis' global_planner baseline), with a cost-preserving any-angle smoothing pass.
#ifndef IANA_MOVE_BASE_PLANNING_GLOBAL_PLANNER_H_
#define IANA_MOVE_BASE_PLANNING_GLOBAL_PLANNER_H_

#include <cstdint>
#include <cstring>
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

// Open list for A*/Dijkstra with a consistent heuristic, whose popped keys never decrease: a radix heap
// (Ahuja, Mehlhorn, Orlin & Tarjan 1990) on the bit patterns of the non-negative double keys, which order
// like the keys. An entry sits in the bucket named by the highest bit in which its key differs from the
// last key popped; popping empties bucket 0 (keys equal to the last, most recently pushed first) and
// otherwise re-files the smallest non-empty bucket around its minimum. Pops come out in exact key order;
// push is O(1) and each entry is re-filed at most 64 times, without the sift-downs of the binary heap this
// replaces (38 % of the search in perf). Keys below the last popped one are filed as equal to it (a
// consistent heuristic never makes them; double rounding can, by an ulp); negative keys count as 0.
class RadixHeap {
 public:
  struct Entry {
    uint64_t key;
    int index;
  };
  // first_key: the smallest key that will be pushed.
  void Reset(double first_key);
  void Push(double key, int index) {
    uint64_t k = Bits(key);
    if (k < last_) k = last_;
    buckets_[Bucket(k)].push_back({k, index});
    ++size_;
  }
  // False when empty.
  bool Pop(int* index);
  size_t size() const { return size_; }

 private:
  static uint64_t Bits(double key) {
    uint64_t k = 0;
    if (key > 0.0) std::memcpy(&k, &key, sizeof k);
    return k;
  }
  int Bucket(uint64_t key) const { return key == last_ ? 0 : 64 - __builtin_clzll(key ^ last_); }
  uint64_t last_ = 0;
  size_t size_ = 0;
  std::vector<Entry> buckets_[65];  // kept between plans, so no allocation once warmed up
};

class GlobalPlanner {
 public:
  explicit GlobalPlanner(const GlobalPlannerConfig& config) : config_(config) {}
  // Plans from start to goal [m, grid frame] on `grid`.
  PlanResult Plan(const CostGrid& grid, Point2 start, Point2 goal);
  // Step cost into a cell of cost `c`, per cell length; negative if the cell cannot be entered.
  double CellPenalty(uint8_t c, bool escaping) const;
  // ALT heuristic (A*, landmarks, triangle inequality; Goldberg & Harrelson 2005): exact step-cost distances
  // from `count` landmarks (picked farthest-first) over `lower_bound`, a grid whose every cell costs no more
  // than in the grids planned on later (the static layer alone, when sensed obstacles only add cost). Then
  // d(n, goal) >= d(L, goal) - d(L, n) for every landmark L, a consistent bound that is far tighter than the
  // octile distance behind walls, where the octile heuristic makes A* flood whole wings of a building.
  // Plans use it only on grids of the same geometry; it stays valid while `lower_bound` is. Costs `count` + 1
  // Dijkstra runs over the grid. count 0 forgets the landmarks.
  void SetLandmarks(const CostGrid& lower_bound, int count);
  size_t landmark_count() const { return landmarks_.size(); }
  const GlobalPlannerConfig& config() const { return config_; }

 private:
  std::vector<int> Smooth(const CostGrid& grid, const std::vector<int>& cells) const;
  double LineCost(const CostGrid& grid, int a, int b, bool* ok) const;

  GlobalPlannerConfig config_;
  // Per-cell search state, reused between plans. The hot arrays are one byte per cell (1.4 MB for a
  // 60 m x 60 m map at 5 cm, mostly cache-resident), so closed or untouched neighbours never touch g_:
  // state_ == 2 run: g_/parent_dir_ valid (open), 2 run + 1: expanded; anything else: untouched this run.
  std::vector<double> g_;
  std::vector<uint8_t> state_;
  std::vector<uint8_t> parent_dir_;  // neighbour index k the cell was reached from
  // Exact distances over the whole grid from `source` (step costs as in Plan, no escaping); +inf unreachable.
  void DistancesFrom(const CostGrid& grid, int source, std::vector<float>* dist);

  RadixHeap open_;
  std::vector<std::vector<float>> landmarks_;  // distance from each landmark to every cell
  GridGeometry landmark_geometry_;
  unsigned run_ = 0;  // 1..126, state_ is cleared when it wraps
};

}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_PLANNING_GLOBAL_PLANNER_H_
