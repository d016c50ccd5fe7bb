#include "iana_move_base/planning/global_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <thread>

#include "iana_move_base/costmap/inflation.h"

namespace iana_move_base {
namespace {

constexpr double kSqrt2 = 1.4142135623730951;

CostGrid Grid(int w, int h, uint8_t fill = kFree) {
  CostGrid grid;
  GridGeometry g;
  g.width = w;
  g.height = h;
  g.resolution = 1.0;  // cell units make expected lengths readable
  grid.Reset(g, fill);
  return grid;
}

Point2 Centre(const CostGrid& grid, int x, int y) {
  Point2 p;
  grid.geometry.MapToWorld(x, y, &p.x, &p.y);
  return p;
}

// The planner's graph written out independently: enter a cell at length * (neutral + factor * cost);
// lethal/inscribed/unknown cells are walls; diagonal steps need both side cells open.
struct Edge {
  int from, to;
  double cost;
};
std::vector<Edge> BuildEdges(const CostGrid& grid, const GlobalPlannerConfig& c) {
  std::vector<Edge> edges;
  const int w = grid.geometry.width, h = grid.geometry.height;
  auto open = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && grid.At(x, y) < kInscribed; };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || !open(x + dx, y + dy)) continue;
          const bool diagonal = dx != 0 && dy != 0;
          if (diagonal && (c.connectivity == 4 || !open(x + dx, y) || !open(x, y + dy))) continue;
          const double len = diagonal ? kSqrt2 : 1.0;
          edges.push_back({y * w + x, (y + dy) * w + x + dx,
                           len * (c.neutral_cost + c.cost_factor * grid.At(x + dx, y + dy))});
        }
      }
    }
  }
  return edges;
}

// Bellman-Ford: relax every edge until nothing changes. Exhaustive, shares no code with the planner.
double BruteForceCost(const CostGrid& grid, const GlobalPlannerConfig& c, int start, int goal) {
  const std::vector<Edge> edges = BuildEdges(grid, c);
  std::vector<double> d(grid.cost.size(), std::numeric_limits<double>::infinity());
  d[start] = 0.0;
  for (bool changed = true; changed;) {
    changed = false;
    for (const Edge& e : edges) {
      if (d[e.from] + e.cost < d[e.to] - 1e-12) {
        d[e.to] = d[e.from] + e.cost;
        changed = true;
      }
    }
  }
  return d[goal];
}

// Enumerates every simple path on a tiny grid (depth-first), the most literal brute force.
void AllPaths(const std::vector<Edge>& edges, int at, int goal, double cost, std::vector<bool>* seen, double* best) {
  if (at == goal) {
    *best = std::min(*best, cost);
    return;
  }
  for (const Edge& e : edges) {
    if (e.from != at || (*seen)[e.to]) continue;
    (*seen)[e.to] = true;
    AllPaths(edges, e.to, goal, cost + e.cost, seen, best);
    (*seen)[e.to] = false;
  }
}

TEST(RadixHeap, PopsInExactKeyOrderWhileKeysOnlyGrow) {
  // Dijkstra-like use: every pushed key is at least the last popped one, many exact ties, keys spread over
  // several octaves (they cross the heap's bucket boundaries). The pops must come out sorted, none lost.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> step(0.0, 300.0);
  std::bernoulli_distribution tie(0.3);
  for (int trial = 0; trial < 20; ++trial) {
    RadixHeap heap;
    std::vector<double> key;
    heap.Reset(17.0);
    heap.Push(17.0, 0);
    key.push_back(17.0);
    std::vector<double> popped;
    int id;
    while (heap.Pop(&id)) {
      popped.push_back(key[id]);
      if (key.size() < 5000) {
        for (int c = 0; c < 3; ++c) {
          key.push_back(tie(rng) ? key[id] : key[id] + step(rng) * (trial + 1));
          heap.Push(key.back(), static_cast<int>(key.size()) - 1);
        }
      }
    }
    ASSERT_EQ(popped.size(), key.size());
    EXPECT_TRUE(std::is_sorted(popped.begin(), popped.end())) << "trial " << trial;
    EXPECT_EQ(heap.size(), 0u);
  }
  // A key an ulp below the last popped one (double rounding of a consistent heuristic) is not lost.
  RadixHeap heap;
  heap.Reset(100.0);
  heap.Push(100.0, 1);
  int id;
  ASSERT_TRUE(heap.Pop(&id));
  heap.Push(std::nextafter(100.0, 0.0), 2);
  heap.Push(250.0, 3);
  ASSERT_TRUE(heap.Pop(&id));
  EXPECT_EQ(id, 2);
  ASSERT_TRUE(heap.Pop(&id));
  EXPECT_EQ(id, 3);
  EXPECT_FALSE(heap.Pop(&id));
}

TEST(GlobalPlanner, OptimalAgainstBellmanFordOnRandomGrids) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> cost(0, 252);
  std::bernoulli_distribution wall(0.25);
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    CostGrid grid = Grid(12, 10);
    for (auto& c : grid.cost) c = wall(rng) ? kLethal : static_cast<uint8_t>(trial % 2 ? cost(rng) : 0);
    const int s = 0, g = static_cast<int>(grid.cost.size()) - 1;
    grid.cost[s] = grid.cost[g] = kFree;
    for (int connectivity : {4, 8}) {
      for (bool astar : {true, false}) {
        GlobalPlannerConfig c;
        c.connectivity = connectivity;
        c.use_astar = astar;
        c.smooth = false;
        GlobalPlanner planner(c);
        const PlanResult r = planner.Plan(grid, Centre(grid, 0, 0), Centre(grid, 11, 9));
        const double truth = BruteForceCost(grid, c, s, g);
        if (std::isinf(truth)) {
          EXPECT_FALSE(r.ok);
          EXPECT_FALSE(r.error.empty());
          continue;
        }
        ASSERT_TRUE(r.ok) << r.error;
        EXPECT_NEAR(r.cost, truth, 1e-6 * truth) << "trial " << trial << " conn " << connectivity;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 200);  // enough reachable cases were compared
}

TEST(GlobalPlanner, LandmarkHeuristicStaysOptimalAgainstBellmanFord) {
  // Landmarks computed on a lower-bound grid (the static map), plans on grids that add sensed obstacles and
  // cost on top of it (never less), random start/goal pairs.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> cost(0, 252), cell(0, 20 * 16 - 1);
  std::bernoulli_distribution wall(0.2), extra(0.1);
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    CostGrid lower = Grid(20, 16);
    for (auto& c : lower.cost) c = wall(rng) ? kLethal : static_cast<uint8_t>(trial % 2 ? cost(rng) : 0);
    for (int connectivity : {4, 8}) {
      GlobalPlannerConfig c;
      c.connectivity = connectivity;
      c.smooth = false;
      GlobalPlanner planner(c);
      planner.SetLandmarks(lower, 4);
      ASSERT_GT(planner.landmark_count(), 0u);
      for (int pair = 0; pair < 4; ++pair) {
        CostGrid grid = lower;
        for (auto& v : grid.cost) {
          if (v < kInscribed && extra(rng)) v = wall(rng) ? kLethal : static_cast<uint8_t>(std::max<int>(v, cost(rng)));
        }
        const int s = cell(rng), g = cell(rng);
        grid.cost[s] = std::min<uint8_t>(grid.cost[s], 100);
        grid.cost[g] = std::min<uint8_t>(grid.cost[g], 100);
        if (lower.cost[s] > grid.cost[s] || lower.cost[g] > grid.cost[g]) continue;  // keep lower a lower bound
        const int w = grid.geometry.width;
        const PlanResult r = planner.Plan(grid, Centre(grid, s % w, s / w), Centre(grid, g % w, g / w));
        const double truth = BruteForceCost(grid, c, s, g);
        if (std::isinf(truth)) {
          EXPECT_FALSE(r.ok);
          continue;
        }
        ASSERT_TRUE(r.ok) << r.error;
        EXPECT_NEAR(r.cost, truth, 1e-6 * truth) << "trial " << trial << " conn " << connectivity;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 150);
}

// Bellman-Ford on the planner's graph including escapes: from the start or an inscribed cell a step may
// also enter inscribed cells (never lethal ones), as a robot pushed against a wall must get out.
double BruteForceEscapeCost(const CostGrid& grid, const GlobalPlannerConfig& c, int start, int goal) {
  const int w = grid.geometry.width, h = grid.geometry.height;
  std::vector<double> d(grid.cost.size(), std::numeric_limits<double>::infinity());
  d[start] = 0.0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const int from = y * w + x;
        if (std::isinf(d[from])) continue;
        const bool escaping = from == start || grid.cost[from] >= kInscribed;
        auto open = [&](int ox, int oy) {
          if (ox < 0 || oy < 0 || ox >= w || oy >= h) return false;
          const uint8_t v = grid.At(ox, oy);
          return v < kInscribed || (escaping && v == kInscribed);
        };
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if ((dx == 0 && dy == 0) || !open(x + dx, y + dy)) continue;
            const bool diagonal = dx != 0 && dy != 0;
            if (diagonal && (!open(x + dx, y) || !open(x, y + dy))) continue;
            const int to = (y + dy) * w + x + dx;
            const double step = (diagonal ? kSqrt2 : 1.0) * (c.neutral_cost + c.cost_factor * grid.cost[to]);
            if (d[from] + step < d[to] - 1e-12) {
              d[to] = d[from] + step;
              changed = true;
            }
          }
        }
      }
    }
  }
  return d[goal];
}

// Plans until the background landmarks are in use (each plan may start a computation; waiting adopts it).
PlanResult PlanWithLandmarks(GlobalPlanner* planner, const CostGrid& grid, Point2 s, Point2 g) {
  PlanResult r;
  for (int attempt = 0; attempt < 50; ++attempt) {
    r = planner->Plan(grid, s, g);
    if (r.landmarks > 0) break;
    planner->WaitForLandmarks();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));  // past the duty-cycle pause
  }
  return r;
}

TEST(GlobalPlanner, BackgroundLandmarksStayOptimalWhenTheGridChanges) {
  // The node's use: the same planner on a costmap that changes. Landmarks computed on one grid are used on
  // grids that only add cost, dropped (octile until recomputed) when a cell gets cheaper; every plan is
  // checked against Bellman-Ford (with escapes from the inscribed zone).
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> cost(0, 252), cell(0, 24 * 18 - 1);
  std::bernoulli_distribution wall(0.2), change(0.08), inscribed(0.05);
  int with_landmarks = 0, dropped = 0, compared = 0;
  for (int trial = 0; trial < 24; ++trial) {
    GlobalPlannerConfig c;
    c.smooth = false;
    c.connectivity = trial % 3 == 0 ? 4 : 8;
    c.allow_unknown = trial % 2 == 1;
    GlobalPlanner planner(c);
    CostGrid grid = Grid(24, 18);
    for (auto& v : grid.cost) {
      v = wall(rng) ? kLethal : (inscribed(rng) ? kInscribed : static_cast<uint8_t>(trial % 4 < 2 ? cost(rng) : 0));
      if (change(rng)) v = kUnknown;
    }
    for (int step = 0; step < 6; ++step) {
      const int s = cell(rng), g = cell(rng);
      if (grid.cost[s] == kLethal || grid.cost[g] >= kInscribed) continue;
      const int w = grid.geometry.width;
      const Point2 ps = Centre(grid, s % w, s / w), pg = Centre(grid, g % w, g / w);
      const PlanResult r = step == 0 ? PlanWithLandmarks(&planner, grid, ps, pg) : planner.Plan(grid, ps, pg);
      with_landmarks += r.landmarks > 0;
      if (c.allow_unknown) {
        // Bellman-Ford sees unknown cells at their planning cost.
        CostGrid known = grid;
        for (auto& v : known.cost) if (v == kUnknown) v = static_cast<uint8_t>(c.unknown_cost);
        const double truth = c.connectivity == 8 ? BruteForceEscapeCost(known, c, s, g) : BruteForceCost(known, c, s, g);
        if (std::isinf(truth) || (c.connectivity == 4 && grid.cost[s] >= kInscribed)) continue;
        ASSERT_TRUE(r.ok) << r.error;
        EXPECT_NEAR(r.cost, truth, 1e-6 * truth) << "trial " << trial << " step " << step;
      } else {
        const double truth = c.connectivity == 8 ? BruteForceEscapeCost(grid, c, s, g) : BruteForceCost(grid, c, s, g);
        if (c.connectivity == 4 && grid.cost[s] >= kInscribed) continue;
        if (std::isinf(truth)) {
          EXPECT_FALSE(r.ok);
          continue;
        }
        ASSERT_TRUE(r.ok) << r.error;
        EXPECT_NEAR(r.cost, truth, 1e-6 * truth) << "trial " << trial << " step " << step;
      }
      ++compared;
      // Change the grid: some cells more costly (kept landmarks), on odd steps some cheaper (dropped).
      const bool cheaper = step % 2 == 1;
      for (auto& v : grid.cost) {
        if (!change(rng)) continue;
        if (cheaper) v = static_cast<uint8_t>(cost(rng) / 2);
        else if (v < kInscribed) v = wall(rng) ? kLethal : static_cast<uint8_t>(std::max<int>(v, cost(rng)));
      }
      if (cheaper) {
        const PlanResult after = planner.Plan(grid, ps, pg);
        dropped += after.landmarks == 0;
      }
    }
  }
  EXPECT_GT(compared, 60);
  EXPECT_GT(with_landmarks, 24);  // the landmarks were really used
  EXPECT_GT(dropped, 10);         // and really dropped when a cell got cheaper
}

TEST(GlobalPlanner, BackgroundLandmarksAreUsedAndCutTheSearch) {
  CostGrid grid = Grid(200, 120);
  for (int x = 0; x < 190; ++x) grid.cost[60 * 200 + x] = kLethal;
  GlobalPlannerConfig c;
  c.smooth = false;
  GlobalPlanner planner(c);
  const PlanResult a = planner.Plan(grid, Centre(grid, 20, 40), Centre(grid, 20, 80));  // octile, starts nothing
  EXPECT_EQ(a.landmarks, 0);
  const PlanResult b = PlanWithLandmarks(&planner, grid, Centre(grid, 20, 40), Centre(grid, 20, 80));
  ASSERT_TRUE(a.ok);
  ASSERT_TRUE(b.ok);
  EXPECT_EQ(b.landmarks, 8);
  EXPECT_GT(planner.landmark_cpu_ms(), 0.0);
  EXPECT_NEAR(a.cost, b.cost, 1e-6 * a.cost);
  EXPECT_LT(b.expanded * 2, a.expanded) << "octile " << a.expanded << ", landmarks " << b.expanded;
  // A different geometry gets no landmarks from the old one.
  CostGrid other = Grid(100, 120);
  EXPECT_EQ(planner.Plan(other, Centre(other, 5, 5), Centre(other, 90, 100)).landmarks, 0);
}

TEST(GlobalPlanner, OneOffPlannersStartNoBackgroundWorkAndDestructionStopsIt) {
  CostGrid grid = Grid(600, 600);
  GlobalPlannerConfig c;
  {
    GlobalPlanner once(c);
    EXPECT_TRUE(once.Plan(grid, Centre(grid, 1, 1), Centre(grid, 590, 590)).ok);
    EXPECT_EQ(once.landmark_count(), 0u);
  }
  GlobalPlanner planner(c);
  planner.Plan(grid, Centre(grid, 1, 1), Centre(grid, 590, 590));
  planner.Plan(grid, Centre(grid, 1, 1), Centre(grid, 590, 590));  // starts the computation
  // Leaving the scope cancels and joins it (a hang or crash here fails the test).
}

TEST(GlobalPlanner, LandmarksCutTheSearchBehindAWall) {
  // A long wall between start and goal with a gap at its far end: the octile heuristic floods the whole
  // near side before going round; the landmark bound knows the detour.
  CostGrid grid = Grid(200, 120);
  for (int x = 0; x < 190; ++x) grid.cost[60 * 200 + x] = kLethal;
  GlobalPlannerConfig c;
  c.smooth = false;
  GlobalPlanner octile(c), alt(c);
  alt.SetLandmarks(grid, 4);
  const PlanResult a = octile.Plan(grid, Centre(grid, 20, 40), Centre(grid, 20, 80));
  const PlanResult b = alt.Plan(grid, Centre(grid, 20, 40), Centre(grid, 20, 80));
  ASSERT_TRUE(a.ok);
  ASSERT_TRUE(b.ok);
  EXPECT_NEAR(a.cost, b.cost, 1e-6 * a.cost);
  EXPECT_LT(b.expanded * 2, a.expanded) << "octile " << a.expanded << ", landmarks " << b.expanded;
}

TEST(GlobalPlanner, OptimalAgainstAllSimplePathsOnTinyGrids) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> cost(0, 252);
  for (int trial = 0; trial < 30; ++trial) {
    CostGrid grid = Grid(4, 3);
    for (auto& c : grid.cost) c = static_cast<uint8_t>(cost(rng));
    grid.cost[5] = kLethal;
    GlobalPlannerConfig c;
    c.smooth = false;
    GlobalPlanner planner(c);
    const PlanResult r = planner.Plan(grid, Centre(grid, 0, 0), Centre(grid, 3, 2));
    ASSERT_TRUE(r.ok);
    std::vector<bool> seen(grid.cost.size(), false);
    seen[0] = true;
    double best = std::numeric_limits<double>::infinity();
    AllPaths(BuildEdges(grid, c), 0, 11, 0.0, &seen, &best);
    EXPECT_NEAR(r.cost, best, 1e-9);
  }
}

TEST(GlobalPlanner, EightConnectedBeatsFourConnectedOnTheDiagonal) {
  const CostGrid grid = Grid(30, 30);
  GlobalPlannerConfig c8, c4;
  c4.connectivity = 4;
  c8.smooth = c4.smooth = false;
  GlobalPlanner p8(c8), p4(c4);
  const PlanResult r8 = p8.Plan(grid, Centre(grid, 0, 0), Centre(grid, 29, 29));
  const PlanResult r4 = p4.Plan(grid, Centre(grid, 0, 0), Centre(grid, 29, 29));
  ASSERT_TRUE(r8.ok && r4.ok);
  EXPECT_NEAR(r8.cost, 29 * kSqrt2 * 50.0, 1e-6);
  EXPECT_NEAR(r4.cost, 58 * 50.0, 1e-6);
}

double Length(const std::vector<Point2>& path) {
  double len = 0.0;
  for (size_t i = 1; i < path.size(); ++i) len += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  return len;
}

TEST(GlobalPlanner, SmoothingGivesAnyAngleStraightLinesInFreeSpace) {
  const CostGrid grid = Grid(40, 40);
  GlobalPlannerConfig c;
  GlobalPlanner planner(c);
  const Point2 s = Centre(grid, 1, 1), g = Centre(grid, 38, 15);  // not a multiple of 45°
  const PlanResult r = planner.Plan(grid, s, g);
  ASSERT_TRUE(r.ok);
  const double straight = std::hypot(g.x - s.x, g.y - s.y);
  EXPECT_LT(Length(r.path), straight * 1.01);
  c.smooth = false;
  GlobalPlanner raw(c);
  EXPECT_GT(Length(raw.Plan(grid, s, g).path), straight * 1.03);  // the 8-connected zig-zag
}

TEST(GlobalPlanner, KeepsOffWallsWhenThereIsRoom) {
  // A 2 m wide corridor at 5 cm: the cost-aware path runs along the middle.
  CostGrid grid;
  GridGeometry g;
  g.width = 100;
  g.height = 40;
  g.resolution = 0.05;
  grid.Reset(g, kFree);
  for (int x = 0; x < g.width; ++x) grid.cost[g.Index(x, 0)] = grid.cost[g.Index(x, 39)] = kLethal;
  Inflate(InflationConfig(), &grid);
  GlobalPlanner planner{GlobalPlannerConfig()};
  const PlanResult r = planner.Plan(grid, {0.5, 0.35}, {4.5, 0.35});  // both ends near the lower wall
  ASSERT_TRUE(r.ok) << r.error;
  double max_y = 0.0;
  for (const Point2& p : r.path) max_y = std::max(max_y, p.y);
  EXPECT_GT(max_y, 0.6);  // moved away from the wall (cost 0 beyond 0.55 m + wall at 0.025 m)
  // Every path point is outside the inscribed zone.
  for (const Point2& p : r.path) {
    int mx, my;
    ASSERT_TRUE(g.WorldToMap(p.x, p.y, &mx, &my));
    EXPECT_LT(grid.At(mx, my), kInscribed);
  }
}

TEST(GlobalPlanner, ExplainsWhyThereIsNoPlan) {
  CostGrid grid = Grid(20, 20);
  for (int y = 0; y < 20; ++y) grid.cost[grid.geometry.Index(10, y)] = kLethal;  // a closed wall
  grid.cost[grid.geometry.Index(15, 15)] = kLethal;
  GlobalPlanner planner{GlobalPlannerConfig()};
  PlanResult r = planner.Plan(grid, Centre(grid, 2, 2), Centre(grid, 18, 2));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("no collision-free path"), std::string::npos);
  r = planner.Plan(grid, Centre(grid, 2, 2), Centre(grid, 15, 15));
  EXPECT_NE(r.error.find("in an obstacle"), std::string::npos);
  r = planner.Plan(grid, Centre(grid, 2, 2), {50.0, 3.0});
  EXPECT_NE(r.error.find("outside the map"), std::string::npos);
  r = planner.Plan(grid, Centre(grid, 2, 2), {std::nan(""), 3.0});
  EXPECT_NE(r.error.find("not finite"), std::string::npos);
}

TEST(GlobalPlanner, UnknownSpaceOnlyWhenAllowed) {
  CostGrid grid = Grid(20, 5);
  for (int y = 0; y < 5; ++y) grid.cost[grid.geometry.Index(10, y)] = kUnknown;
  GlobalPlannerConfig c;
  GlobalPlanner strict(c);
  EXPECT_FALSE(strict.Plan(grid, Centre(grid, 1, 2), Centre(grid, 18, 2)).ok);
  c.allow_unknown = true;
  GlobalPlanner explorer(c);
  EXPECT_TRUE(explorer.Plan(grid, Centre(grid, 1, 2), Centre(grid, 18, 2)).ok);
  // A frontier goal on the unknown cell itself is fine then.
  EXPECT_TRUE(explorer.Plan(grid, Centre(grid, 1, 2), Centre(grid, 10, 2)).ok);
}

TEST(GlobalPlanner, GoalToleranceFindsTheNearestFreeCell) {
  CostGrid grid = Grid(20, 20);
  grid.cost[grid.geometry.Index(10, 10)] = kLethal;
  GlobalPlannerConfig c;
  c.goal_tolerance = 1.5;
  GlobalPlanner planner(c);
  const PlanResult r = planner.Plan(grid, Centre(grid, 2, 2), Centre(grid, 10, 10));
  ASSERT_TRUE(r.ok);
  EXPECT_LE(std::hypot(r.path.back().x - 10.5, r.path.back().y - 10.5), 1.5);
}

TEST(GlobalPlanner, StartInsideInscribedZoneCanLeaveIt) {
  CostGrid grid = Grid(20, 20);
  for (int x = 0; x < 20; ++x) grid.cost[grid.geometry.Index(x, 0)] = kLethal;
  for (int x = 0; x < 20; ++x) grid.cost[grid.geometry.Index(x, 1)] = kInscribed;
  GlobalPlanner planner{GlobalPlannerConfig()};
  EXPECT_TRUE(planner.Plan(grid, Centre(grid, 3, 1), Centre(grid, 15, 10)).ok);
  // ... but a path may not run through an inscribed band from free space.
  for (int y = 0; y < 20; ++y) grid.cost[grid.geometry.Index(10, y)] = kInscribed;
  EXPECT_FALSE(planner.Plan(grid, Centre(grid, 3, 8), Centre(grid, 15, 10)).ok);
}

}  // namespace
}  // namespace iana_move_base
