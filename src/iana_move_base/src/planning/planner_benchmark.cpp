// Prints planning and local-planner timings: global plans on a 60 m x 60 m map at 5 cm (the Willow Garage
// plan upsampled, or a synthetic office when no PGM is given) and DWA cycles on a 4 m x 4 m local costmap.
// A measurement, not a test. Usage: planner_benchmark [--only=0,4] [map.pgm resolution_m] [pairs]
// (--only: run just these planner variants, numbered as printed; the first is always run, as the reference.)
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "iana_move_base/costmap/inflation.h"
#include "iana_move_base/planning/dwa_planner.h"
#include "iana_move_base/planning/global_planner.h"

using namespace iana_move_base;
using Clock = std::chrono::steady_clock;

namespace {

double Ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

// CPU time of this thread [ms]: the machine is shared, so wall time alone would mostly measure the others.
double CpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

// Binary PGM (P5) as map_server reads it (negate 0, occupied 0.65, free 0.196), upsampled to 5 cm.
bool LoadPgm(const std::string& path, double resolution, CostGrid* grid) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  in >> magic;
  if (magic != "P5") return false;
  auto next_int = [&]() {
    while (in >> std::ws && in.peek() == '#') in.ignore(1 << 20, '\n');
    int v;
    in >> v;
    return v;
  };
  const int w = next_int(), h = next_int(), maxval = next_int();
  in.get();
  std::vector<unsigned char> px(static_cast<size_t>(w) * h);
  in.read(reinterpret_cast<char*>(px.data()), px.size());
  if (!in || maxval != 255) return false;
  const int f = std::max(1, static_cast<int>(std::lround(resolution / 0.05)));
  GridGeometry g;
  g.resolution = resolution / f;
  g.width = w * f;
  g.height = h * f;
  grid->Reset(g, kUnknown);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const double occ = (255.0 - px[static_cast<size_t>(h - 1 - y / f) * w + x / f]) / 255.0;  // image row 0 = top
      grid->cost[g.Index(x, y)] = occ > 0.65 ? kLethal : (occ < 0.196 ? kFree : kUnknown);
    }
  }
  return true;
}

// 60 m x 60 m at 5 cm: 6 m rooms with 0.1 m walls, 1 m doors, random furniture.
void SyntheticOffice(CostGrid* grid) {
  GridGeometry g;
  g.resolution = 0.05;
  g.width = g.height = 1200;
  grid->Reset(g, kFree);
  std::mt19937 rng(1);
  for (int i = 0; i <= 1200; i += 120) {
    for (int j = 0; j < 1200; ++j) {
      const bool door = (j % 120) >= 50 && (j % 120) < 70;
      for (int t = 0; t < 2; ++t) {
        if (i + t < 1200 && !door) grid->cost[g.Index(i + t, j)] = kLethal, grid->cost[g.Index(j, i + t)] = kLethal;
      }
    }
  }
  std::uniform_int_distribution<int> pos(0, 1199), size(4, 16);
  for (int k = 0; k < 400; ++k) {
    const int x = pos(rng), y = pos(rng), sx = size(rng), sy = size(rng);
    for (int yy = y; yy < std::min(1200, y + sy); ++yy)
      for (int xx = x; xx < std::min(1200, x + sx); ++xx) grid->cost[g.Index(xx, yy)] = kLethal;
  }
}

double PathLength(const std::vector<Point2>& p) {
  double l = 0.0;
  for (size_t i = 1; i < p.size(); ++i) l += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return l;
}

}  // namespace

int main(int argc, char** argv) {
  std::string only;
  if (argc >= 2 && std::string(argv[1]).rfind("--only=", 0) == 0) {
    only = "," + std::string(argv[1]).substr(7) + ",";
    --argc;
    ++argv;
  }
  auto wanted = [&](size_t v) { return v == 0 || only.empty() || only.find("," + std::to_string(v) + ",") != std::string::npos; };
  CostGrid grid;
  std::string name = "synthetic office";
  if (argc >= 3 && LoadPgm(argv[1], std::stod(argv[2]), &grid)) {
    name = argv[1];
  } else {
    SyntheticOffice(&grid);
  }
  const int pairs = argc >= 4 ? std::stoi(argv[3]) : 50;
  const GridGeometry& g = grid.geometry;
  std::printf("map: %s, %d x %d cells at %.3f m (%.1f m x %.1f m)\n", name.c_str(), g.width, g.height, g.resolution,
              g.width * g.resolution, g.height * g.resolution);
  InflationConfig inflation;
  auto t0 = Clock::now();
  double c0 = CpuMs();
  Inflate(inflation, &grid);
  std::printf("inflation (exact EDT, r_inscribed %.2f m, radius %.2f m): CPU %.1f ms, wall %.1f ms\n",
              inflation.inscribed_radius, inflation.inflation_radius, CpuMs() - c0, Ms(t0, Clock::now()));

  // Random start/goal pairs on cheap cells, at least 20 m apart, reachable (checked by the first planner).
  std::mt19937 rng(33);
  std::uniform_int_distribution<int> rx(0, g.width - 1), ry(0, g.height - 1);
  struct Variant {
    const char* name;
    GlobalPlannerConfig config;
  };
  std::vector<Variant> variants(5);
  // Variant 0 is the node's default: A* with the background ALT landmarks, measured once they are ready.
  variants[0].name = "A* 8-conn + smoothing + ALT (IANA default)";
  variants[1].name = "Dijkstra 8-connected + smoothing";
  variants[1].config.use_astar = false;
  variants[2].name = "A* 8-connected + ALT, no smoothing";
  variants[2].config.smooth = false;
  variants[3].name = "A* 4-connected (thesis global_planner)";
  variants[3].config.connectivity = 4;
  variants[3].config.smooth = false;
  variants[3].config.landmarks = 0;
  variants[4].name = "A* 8-conn + smoothing, octile only (cfd42ed)";
  variants[4].config.landmarks = 0;
  if (getenv("PLANNER_BENCHMARK_LANDMARKS")) variants[0].config.landmarks = atoi(getenv("PLANNER_BENCHMARK_LANDMARKS"));
  std::vector<std::pair<Point2, Point2>> queries;
  GlobalPlannerConfig probe_config;
  probe_config.landmarks = 0;
  GlobalPlanner probe(probe_config);
  int attempts = 0;
  while (static_cast<int>(queries.size()) < pairs && attempts < 100000) {
    ++attempts;
    const int sx = rx(rng), sy = ry(rng), gx = rx(rng), gy = ry(rng);
    if (grid.At(sx, sy) >= 128 || grid.At(gx, gy) >= 128) continue;
    Point2 s, e;
    g.MapToWorld(sx, sy, &s.x, &s.y);
    g.MapToWorld(gx, gy, &e.x, &e.y);
    if (std::hypot(s.x - e.x, s.y - e.y) < 20.0) continue;
    if (!probe.Plan(grid, s, e).ok) continue;
    queries.push_back({s, e});
  }
  std::printf("%zu reachable start/goal pairs >= 20 m apart\n", queries.size());
  std::vector<double> base_len(queries.size(), 0.0), base_cost(queries.size(), 0.0);
  for (size_t v = 0; v < variants.size(); ++v) {
    if (!wanted(v)) continue;
    GlobalPlanner planner(variants[v].config);
    if (variants[v].config.use_astar && variants[v].config.landmarks > 0 && !queries.empty()) {
      // As in the node: the second plan on a grid starts the background computation; plans do not wait.
      planner.Plan(grid, queries[0].first, queries[0].second);
      planner.Plan(grid, queries[0].first, queries[0].second);
      const auto l0 = Clock::now();
      planner.WaitForLandmarks();
      std::printf("background landmarks: %zu (+ seed) Dijkstra runs, CPU %.0f ms, wall %.0f ms (%.0f ms waited)\n",
                  planner.landmark_count(), planner.landmark_cpu_ms(), planner.landmark_wall_ms(),
                  Ms(l0, Clock::now()));
    }
    double total = 0.0, worst = 0.0, len_ratio = 0.0, cpu_total = 0.0, cpu_worst = 0.0;
    size_t expanded = 0, worst_expanded = 0;
    double cost_diff = 0.0;  // largest relative difference of the grid path cost to variant 0's
    int used_landmarks = 0;
    for (size_t q = 0; q < queries.size(); ++q) {
      t0 = Clock::now();
      const double c0 = CpuMs();
      const PlanResult r = planner.Plan(grid, queries[q].first, queries[q].second);
      const double cpu = CpuMs() - c0;
      const double ms = Ms(t0, Clock::now());
      cpu_total += cpu;
      if (cpu > cpu_worst) worst_expanded = r.expanded;
      cpu_worst = std::max(cpu_worst, cpu);
      if (getenv("PLANNER_BENCHMARK_VERBOSE")) std::printf("  pair %zu: CPU %.1f ms, expanded %zu, cost %.1f\n", q, cpu, r.expanded, r.cost);
      total += ms;
      worst = std::max(worst, ms);
      expanded += r.expanded;
      used_landmarks = std::max(used_landmarks, r.landmarks);
      if (v == 0) base_cost[q] = r.cost;
      cost_diff = std::max(cost_diff, std::abs(r.cost - base_cost[q]) / base_cost[q]);
      const double len = PathLength(r.path);
      if (v == 0) base_len[q] = len;
      len_ratio += len / base_len[q];
    }
    const double n = static_cast<double>(queries.size());
    std::printf("%zu %-44s CPU mean %6.1f ms max %6.1f ms | wall mean %6.1f ms max %6.1f ms | expanded mean %7.0f"
                " (worst pair %zu) | length / IANA's %.3f | grid cost vs IANA's max rel. diff %.1e | landmarks %d\n",
                v, variants[v].name, cpu_total / n, cpu_worst, total / n, worst, expanded / n, worst_expanded,
                len_ratio / n, cost_diff, used_landmarks);
  }

  if (!only.empty()) return 0;  // planners only
  // DWA: one control cycle on a 4 m x 4 m local costmap with clutter, robot moving.
  CostGrid local;
  GridGeometry lg;
  lg.width = lg.height = 80;
  lg.resolution = 0.05;
  lg.origin_x = lg.origin_y = -2.0;
  local.Reset(lg, kFree);
  std::uniform_int_distribution<int> lc(0, 79);
  for (int k = 0; k < 60; ++k) local.cost[lg.Index(lc(rng), lc(rng))] = kLethal;
  for (int y = 0; y < 80; ++y) local.cost[lg.Index(75, y)] = kLethal;
  Inflate(inflation, &local);
  std::vector<Point2> plan;
  for (int i = 0; i <= 60; ++i) plan.push_back({-1.5 + 0.05 * i, 0.5 * std::sin(0.05 * i)});
  DwaPlanner dwa{DwaConfig()};
  const int cycles = 2000;
  int ok = 0;
  t0 = Clock::now();
  c0 = CpuMs();
  for (int i = 0; i < cycles; ++i) {
    Pose2 pose{-1.5 + 0.001 * (i % 100), 0.0, 0.01 * (i % 50)};
    ok += dwa.ComputeVelocity(local, pose, {0.3, 0.1}, plan, 0.0).ok;
  }
  const double us = (CpuMs() - c0) * 1000.0 / cycles;
  std::printf("DWA cycle (6 x 21 samples, sim_time 1.5 s, 80 x 80 costmap): CPU %.0f us (wall %.0f us) -> %.2f %% of"
              " one core at 10 Hz (%d/%d cycles found an arc)\n", us, Ms(t0, Clock::now()) * 1000.0 / cycles,
              us * 10.0 / 1e4, ok, cycles);
  c0 = CpuMs();
  for (int i = 0; i < 200; ++i) {
    CostGrid copy = local;
    Inflate(inflation, &copy);
  }
  std::printf("local costmap inflation (80 x 80): CPU %.3f ms\n", (CpuMs() - c0) / 200);
  return 0;
}
