// Global planner: cost-aware A* (or Dijkstra) on a costmap, 8-connected (Moore) or 4-connected
// (von Neumann, the thesis' global_planner baseline), with a cost-preserving any-angle smoothing pass.
#ifndef IANA_MOVE_BASE_PLANNING_GLOBAL_PLANNER_H_
#define IANA_MOVE_BASE_PLANNING_GLOBAL_PLANNER_H_

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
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
  // ALT landmarks (see GlobalPlanner) computed in a background thread from the grids this planner is given;
  // 0: octile heuristic only. The paths are the same optimum; only the number of cells expanded changes.
  int landmarks = 8;           // [0..8]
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
  int landmarks = 0;          // landmarks whose bound the search used (0: octile heuristic alone)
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

// A* (or Dijkstra) on a CostGrid. With config.landmarks > 0 the A* heuristic is max(octile, ALT bound):
// ALT (A*, landmarks, triangle inequality; Goldberg & Harrelson 2005) takes exact distances d(L, .) from a
// few landmarks L (picked farthest-first) over a "floor" grid and uses d(n, goal) >= d(L, goal) - d(L, n),
// a consistent bound far tighter than the octile distance behind walls, where the octile heuristic makes A*
// flood whole wings of a building. The bound holds on every grid in which no cell is cheaper than in the
// floor (then every step of the planned graph exists in the floor's graph at no higher cost); Plan checks
// that in one pass over the grid and otherwise plans with the octile heuristic alone. The floor is the
// cell-wise minimum of the grids seen since the geometry last changed (so people walking about stop
// invalidating it once their cells have been seen free), with unknown cells as free when unknown space may
// be planned through. The start and inscribed cells (which a start by a wall may escape through, a step the
// floor's graph lacks) keep the octile bound.
// It is computed in a background thread (count + 1 Dijkstra runs; at most one at a time, started from the
// second plan on a geometry so that one-off planners never start it, and idle for at least 4x its own
// duration between runs); Plan never waits for it.
class GlobalPlanner {
 public:
  explicit GlobalPlanner(const GlobalPlannerConfig& config) : config_(config) {}
  ~GlobalPlanner();
  GlobalPlanner(const GlobalPlanner&) = delete;
  GlobalPlanner& operator=(const GlobalPlanner&) = delete;
  // Plans from start to goal [m, grid frame] on `grid`.
  PlanResult Plan(const CostGrid& grid, Point2 start, Point2 goal);
  // Step cost into a cell of cost `c`, per cell length; negative if the cell cannot be entered.
  double CellPenalty(uint8_t c, bool escaping) const;
  // Computes `count` landmarks now, with `lower_bound` (cell-wise no more costly than the grids planned on
  // later) as the floor, replacing any landmarks. count 0 forgets the landmarks.
  void SetLandmarks(const CostGrid& lower_bound, int count);
  // Landmarks in the set Plan would adopt next (0: none yet).
  size_t landmark_count();
  // Waits for the background landmark computation, if one runs, and adopts its result (tests, benchmarks).
  void WaitForLandmarks();
  // CPU and wall time of the last landmark computation [ms].
  double landmark_cpu_ms() const { return landmark_cpu_ms_; }
  double landmark_wall_ms() const { return landmark_wall_ms_; }
  const GlobalPlannerConfig& config() const { return config_; }

 private:
  struct Landmarks {
    GridGeometry geometry;
    std::vector<uint8_t> floor;  // FloorKey per cell of the grid the distances were computed on
    int count = 0;
    std::vector<float> dist;     // d(L, cell) at [cell * kLandmarkStride + L], rounded down; 1e30 unreachable
    double cpu_ms = 0.0, wall_ms = 0.0;
  };
  static constexpr int kLandmarkStride = 8;
  // Cell cost -> floor key, monotone in what a cell costs to enter: 0 unknown (if it may be planned
  // through), 1..254 for costs 0..253 (253 inscribed), 255 lethal (and unknown if it may not be entered).
  static void FloorKeys(const CostGrid& grid, bool allow_unknown, uint8_t* out);
  static std::shared_ptr<Landmarks> ComputeLandmarks(const GlobalPlannerConfig& config, const GridGeometry& geometry,
                                                     std::vector<uint8_t> floor, int count, int seed_hint,
                                                     const std::atomic<bool>* cancel);
  // The landmark set valid on `grid`, or null; starts a background computation when there is none, with
  // landmarks in the part of the map the robot (`start` cell) is in.
  std::shared_ptr<const Landmarks> LandmarksFor(const CostGrid& grid, int start);
  // Takes over a finished background result (waits for a running one if `wait`).
  void AdoptReady(bool wait);
  std::vector<int> Smooth(const CostGrid& grid, const std::vector<int>& cells) const;
  double LineCost(const CostGrid& grid, int a, int b, bool* ok) const;

  GlobalPlannerConfig config_;
  // Per-cell search state, reused between plans. The hot arrays are one byte per cell (1.4 MB for a
  // 60 m x 60 m map at 5 cm, mostly cache-resident), so closed or untouched neighbours never touch g_:
  // state_ == 2 run: g_/parent_dir_ valid (open), 2 run + 1: expanded; anything else: untouched this run.
  std::vector<double> g_;
  std::vector<uint8_t> state_;
  std::vector<uint8_t> parent_dir_;  // neighbour index k the cell was reached from
  RadixHeap open_;
  unsigned run_ = 0;  // 1..126, state_ is cleared when it wraps

  std::shared_ptr<const Landmarks> landmarks_;  // the set in use (planning thread only)
  std::vector<uint8_t> envelope_;               // cell-wise minimum floor key since the geometry changed
  GridGeometry envelope_geometry_;
  int plans_on_envelope_ = 0;
  std::chrono::steady_clock::time_point next_start_;  // the background computation's duty cycle
  std::thread worker_;
  std::atomic<bool> cancel_{false};
  std::mutex ready_mutex_;
  std::shared_ptr<const Landmarks> ready_;      // handed over by the worker under ready_mutex_
  bool worker_running_ = false;                 // planning thread's view: worker_ started, not yet joined
  std::atomic<bool> worker_finished_{false};
  double landmark_cpu_ms_ = 0.0, landmark_wall_ms_ = 0.0;
};

}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_PLANNING_GLOBAL_PLANNER_H_
