#include "iana_move_base/planning/global_planner.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <utility>

namespace iana_move_base {

namespace {
constexpr double kSqrt2 = 1.4142135623730951;
constexpr double kLandmarkSlack = 0.05;
const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr float kUnreachable = 1e30f;  // finite, so that bounds never become inf - inf
constexpr double kNoBound = -1e30;     // d(L, goal) of a landmark that does not reach the goal

bool SameGeometry(const GridGeometry& a, const GridGeometry& b) {
  return a.width == b.width && a.height == b.height && a.resolution == b.resolution && a.origin_x == b.origin_x &&
         a.origin_y == b.origin_y;
}

double ThreadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

// Exact distances from `source` over the floor grid (step cost length * penalty[floor key of the cell
// entered]); false if cancelled. Writes d(source, i) rounded down to float at out[i * stride].
bool FloorDistances(const GridGeometry& g, const uint8_t* floor, const double* penalty, int connectivity, int source,
                    RadixHeap* open, std::vector<double>* dist, std::vector<uint8_t>* done, float* out, int stride,
                    const std::atomic<bool>* cancel) {
  const double inf = std::numeric_limits<double>::infinity();
  dist->assign(g.Size(), inf);
  done->assign(g.Size(), 0);
  double* d = dist->data();
  uint8_t* dn = done->data();
  const int w = g.width, neighbours = connectivity == 4 ? 4 : 8;
  const int offset[8] = {1, -1, w, -w, w + 1, -w + 1, w - 1, -w - 1};
  open->Reset(0.0);
  d[source] = 0.0;
  open->Push(0.0, source);
  int idx;
  size_t pops = 0;
  while (open->Pop(&idx)) {
    if (cancel && (++pops & 4095) == 0 && cancel->load(std::memory_order_relaxed)) return false;
    if (dn[idx]) continue;
    dn[idx] = 1;
    const int y = idx / w, x = idx - y * w;
    const bool border = x == 0 || y == 0 || x == w - 1 || y == g.height - 1;
    for (int k = 0; k < neighbours; ++k) {
      if (border && !g.Contains(x + kDx[k], y + kDy[k])) continue;
      const int n = idx + offset[k];
      const double p = penalty[floor[n]];
      if (p < 0.0 || dn[n]) continue;
      if (k >= 4 && (penalty[floor[idx + kDx[k]]] < 0.0 || penalty[floor[idx + kDy[k] * w]] < 0.0)) continue;
      const double cand = d[idx] + (k >= 4 ? kSqrt2 : 1.0) * p;
      if (cand < d[n]) {
        d[n] = cand;
        open->Push(cand, n);
      }
    }
  }
  for (size_t i = 0; i < dist->size(); ++i) {
    // Rounded down, so that the stored distance never exceeds the exact one.
    float f = kUnreachable;
    if (std::isfinite(d[i])) {
      f = static_cast<float>(d[i]);
      if (static_cast<double>(f) > d[i]) f = std::nextafter(f, 0.0f);
    }
    out[i * stride] = f;
  }
  return true;
}
}  // namespace

void RadixHeap::Reset(double first_key) {
  for (std::vector<Entry>& b : buckets_) b.clear();
  last_ = Bits(first_key);
  size_ = 0;
}

bool RadixHeap::Pop(int* index) {
  if (buckets_[0].empty()) {
    if (size_ == 0) return false;
    int b = 1;
    while (buckets_[b].empty()) ++b;
    std::vector<Entry>& from = buckets_[b];
    uint64_t m = from.front().key;
    for (const Entry& e : from) m = std::min(m, e.key);
    // Every key of bucket b agrees with the new minimum above bit b, so each lands in a lower bucket.
    last_ = m;
    for (const Entry& e : from) buckets_[Bucket(e.key)].push_back(e);
    from.clear();
  }
  *index = buckets_[0].back().index;
  buckets_[0].pop_back();
  --size_;
  return true;
}

double GlobalPlanner::CellPenalty(uint8_t c, bool escaping) const {
  if (c == kLethal) return -1.0;
  if (c == kUnknown) {
    return config_.allow_unknown ? config_.neutral_cost + config_.cost_factor * config_.unknown_cost : -1.0;
  }
  // A start inside the inscribed zone (robot pushed against a wall) may leave it, but no path may enter it.
  if (c == kInscribed && !escaping) return -1.0;
  return config_.neutral_cost + config_.cost_factor * c;
}

PlanResult GlobalPlanner::Plan(const CostGrid& grid, Point2 start, Point2 goal) {
  PlanResult result;
  const GridGeometry& g = grid.geometry;
  int sx, sy, gx, gy;
  if (!std::isfinite(start.x) || !std::isfinite(start.y) || !std::isfinite(goal.x) || !std::isfinite(goal.y)) {
    result.error = "start or goal is not finite";
    return result;
  }
  if (!g.WorldToMap(start.x, start.y, &sx, &sy)) {
    result.error = "the robot is outside the costmap";
    return result;
  }
  if (!g.WorldToMap(goal.x, goal.y, &gx, &gy)) {
    std::ostringstream s;
    s << "goal (" << goal.x << ", " << goal.y << ") is outside the map";
    result.error = s.str();
    return result;
  }
  if (CellPenalty(grid.At(gx, gy), false) < 0.0) {
    // Frontier goals often sit on unknown or occupied cells; a tolerance lets the caller accept a neighbour.
    const int r = static_cast<int>(std::floor(config_.goal_tolerance / g.resolution));
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int y = gy - r; y <= gy + r; ++y) {
      for (int x = gx - r; x <= gx + r; ++x) {
        if (!g.Contains(x, y) || CellPenalty(grid.At(x, y), false) < 0.0) continue;
        const double d = std::hypot(x - gx, y - gy);
        if (d <= r && d < best_d) {
          best_d = d;
          best = g.Index(x, y);
        }
      }
    }
    if (best < 0) {
      std::ostringstream s;
      const uint8_t c = grid.At(gx, gy);
      s << "goal (" << goal.x << ", " << goal.y << ") is "
        << (c == kUnknown ? "in unknown space" : (c == kLethal ? "in an obstacle" : "too close to an obstacle"))
        << " (cost " << static_cast<int>(c) << ")";
      result.error = s.str();
      return result;
    }
    gx = best % g.width;
    gy = best / g.width;
    g.MapToWorld(gx, gy, &goal.x, &goal.y);
  }

  const size_t n = g.Size();
  if (state_.size() != n || run_ >= 126) {
    g_.assign(n, 0.0);
    state_.assign(n, 0);
    parent_dir_.assign(n, 0);
    run_ = 0;
  }
  ++run_;
  const uint8_t open_stamp = static_cast<uint8_t>(2 * run_), closed_stamp = static_cast<uint8_t>(2 * run_ + 1);
  // Step penalties by cell cost, for normal cells and for the inscribed blob around a start by a wall.
  double penalty[256], escape_penalty[256];
  for (int c = 0; c < 256; ++c) {
    penalty[c] = CellPenalty(static_cast<uint8_t>(c), false);
    escape_penalty[c] = CellPenalty(static_cast<uint8_t>(c), true);
  }
  const int start_idx = g.Index(sx, sy), goal_idx = g.Index(gx, gy);
  const double h_scale = config_.use_astar ? config_.neutral_cost : 0.0;
  // Landmarks that reach the goal give the ALT bound d(L, goal) - d(L, n); the others say nothing.
  const std::shared_ptr<const Landmarks> lms = config_.use_astar ? LandmarksFor(grid, start_idx) : nullptr;
  const float* lm = nullptr;
  double lm_goal[kLandmarkStride];
  for (int l = 0; l < kLandmarkStride; ++l) lm_goal[l] = kNoBound;
  if (lms) {
    lm = lms->dist.data();
    for (int l = 0; l < lms->count; ++l) {
      const float d = lm[static_cast<size_t>(goal_idx) * kLandmarkStride + l];
      // The slack covers float rounding of the stored distances, so the bound stays below the truth.
      if (d < kUnreachable) lm_goal[l] = d - kLandmarkSlack * (1.0 + 1e-6 * d), ++result.landmarks;
    }
    if (result.landmarks == 0) lm = nullptr;
  }
  const uint8_t* cost = grid.cost.data();
  auto heuristic = [&](int x, int y) {
    const double dx = std::abs(x - gx), dy = std::abs(y - gy);
    if (config_.connectivity == 4 && !lm) return h_scale * (dx + dy);
    double h = config_.connectivity == 4 ? h_scale * (dx + dy)
                                         : h_scale * ((dx + dy) + (kSqrt2 - 2.0) * std::min(dx, dy));
    const int i = y * g.width + x;
    // The start and the inscribed cells around it may be left through cells no plan may enter (escaping),
    // which the floor's graph does not have: they keep the octile bound, which stays consistent with any
    // larger bound on the cells they lead to.
    if (lm && i != start_idx && (cost[i] < kInscribed || cost[i] == kUnknown)) {
      // One cache line holds all landmarks' distances to the cell. Unreachable cells and unused landmarks
      // give hugely negative, finite bounds.
      const float* d = lm + static_cast<size_t>(i) * kLandmarkStride;
      for (int l = 0; l < kLandmarkStride; ++l) h = std::max(h, lm_goal[l] - static_cast<double>(d[l]));
    }
    return h;
  };
  double* gv = g_.data();
  uint8_t* state = state_.data();
  uint8_t* parent = parent_dir_.data();
  gv[start_idx] = 0.0;
  state[start_idx] = open_stamp;
  open_.Reset(heuristic(sx, sy));
  open_.Push(heuristic(sx, sy), start_idx);
  const int neighbours = config_.connectivity == 4 ? 4 : 8;
  const int w = g.width;
  const int offset[8] = {1, -1, w, -w, w + 1, -w + 1, w - 1, -w - 1};
  bool found = false;
  int idx;
  while (open_.Pop(&idx)) {
    if (state[idx] == closed_stamp) continue;
    state[idx] = closed_stamp;
    ++result.expanded;
    if (idx == goal_idx) {
      found = true;
      break;
    }
    const int y = idx / w, x = idx - y * w;
    // Only the start and the inscribed/lethal blob around it escape; an unknown cell planned through does
    // not let a path into the inscribed zone.
    const double* pen = (idx == start_idx || cost[idx] == kInscribed || cost[idx] == kLethal) ? escape_penalty : penalty;
    const bool border = x == 0 || y == 0 || x == w - 1 || y == g.height - 1;
    const double g_cur = gv[idx];
    for (int k = 0; k < neighbours; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (border && !g.Contains(nx, ny)) continue;
      const int nidx = idx + offset[k];
      const uint8_t st = state[nidx];
      if (st == closed_stamp) continue;
      const double p = pen[cost[nidx]];
      if (p < 0.0) continue;
      // No corner cutting: a diagonal step needs both side cells enterable.
      if (k >= 4 && (pen[cost[idx + kDx[k]]] < 0.0 || pen[cost[idx + kDy[k] * w]] < 0.0)) continue;
      const double cand = g_cur + (k >= 4 ? kSqrt2 : 1.0) * p;
      if (st != open_stamp || cand < gv[nidx]) {
        gv[nidx] = cand;
        state[nidx] = open_stamp;
        parent[nidx] = static_cast<uint8_t>(k);
        open_.Push(cand + heuristic(nx, ny), nidx);
      }
    }
  }
  if (!found) {
    result.error = "no collision-free path to the goal";
    return result;
  }
  for (int c = goal_idx;; c -= offset[parent[c]]) {
    result.cells.push_back(c);
    if (c == start_idx) break;
  }
  std::reverse(result.cells.begin(), result.cells.end());
  result.cost = gv[goal_idx];
  const std::vector<int> corners = config_.smooth ? Smooth(grid, result.cells) : result.cells;

  // Densify the corner list to about one point per cell, starting at the exact start, ending at the goal.
  std::vector<Point2> pts;
  for (size_t i = 0; i < corners.size(); ++i) {
    Point2 p;
    g.MapToWorld(corners[i] % g.width, corners[i] / g.width, &p.x, &p.y);
    if (i == 0) p = start;
    if (i + 1 == corners.size()) p = goal;
    if (!pts.empty()) {
      const Point2 q = pts.back();
      const double len = std::hypot(p.x - q.x, p.y - q.y);
      const int steps = static_cast<int>(std::ceil(len / g.resolution));
      for (int s = 1; s < steps; ++s) {
        pts.push_back({q.x + (p.x - q.x) * s / steps, q.y + (p.y - q.y) * s / steps});
      }
    }
    pts.push_back(p);
  }
  result.path = pts;
  result.ok = true;
  return result;
}

GlobalPlanner::~GlobalPlanner() {
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

void GlobalPlanner::FloorKeys(const CostGrid& grid, bool allow_unknown, uint8_t* out) {
  // Unknown (255) wraps to 0; lethal (254) becomes 255. Branch-free, so the compiler vectorises it.
  const uint8_t unknown_key = allow_unknown ? 0 : 255;
  const uint8_t* c = grid.cost.data();
  const size_t n = grid.cost.size();
  for (size_t i = 0; i < n; ++i) {
    const uint8_t k = static_cast<uint8_t>(c[i] + 1);
    out[i] = k == 0 ? unknown_key : k;
  }
}

std::shared_ptr<GlobalPlanner::Landmarks> GlobalPlanner::ComputeLandmarks(const GlobalPlannerConfig& config,
                                                                          const GridGeometry& g,
                                                                          std::vector<uint8_t> floor, int count,
                                                                          int seed_hint,
                                                                          const std::atomic<bool>* cancel) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = ThreadCpuMs();
  auto set = std::make_shared<Landmarks>();
  set->geometry = g;
  set->floor = std::move(floor);
  count = std::max(0, std::min(count, kLandmarkStride));
  const size_t n = g.Size();
  if (count == 0 || n == 0 || set->floor.size() != n) return nullptr;
  // Floor key k: 0 unknown-as-free, 1..253 cost k - 1, 254 inscribed and 255 lethal are not entered (as in
  // Plan); the cheapest a later grid's cell can be.
  double penalty[256];
  for (int k = 0; k < 256; ++k) {
    penalty[k] = k >= 254 ? -1.0 : config.neutral_cost + config.cost_factor * (k == 0 ? 0 : k - 1);
  }
  const uint8_t* floor_keys = set->floor.data();
  // Farthest-first: start from the seed (the robot's cell: landmarks in its part of the map; else the
  // passable cell nearest the grid's centre), take the reachable cell farthest from it as the first
  // landmark, then each time the cell farthest from all landmarks chosen so far.
  int seed = seed_hint >= 0 && static_cast<size_t>(seed_hint) < n && floor_keys[seed_hint] < 254 ? seed_hint : -1;
  double seed_d = std::numeric_limits<double>::infinity();
  for (int y = 0; seed_hint < 0 && y < g.height; y += 4) {
    for (int x = 0; x < g.width; x += 4) {
      const double d = std::hypot(x - 0.5 * g.width, y - 0.5 * g.height);
      if (floor_keys[g.Index(x, y)] < 254 && d < seed_d) {
        seed_d = d;
        seed = g.Index(x, y);
      }
    }
  }
  if (seed < 0) return nullptr;
  RadixHeap open;
  std::vector<double> dist;
  std::vector<uint8_t> done;
  std::vector<float> nearest(n);  // distance to the closest landmark (or the seed at first)
  if (!FloorDistances(g, floor_keys, penalty, config.connectivity, seed, &open, &dist, &done, nearest.data(), 1,
                      cancel)) {
    return nullptr;
  }
  set->dist.assign(n * kLandmarkStride, kUnreachable);
  for (int l = 0; l < count; ++l) {
    int far = -1;
    float far_d = l == 0 ? -1.0f : 0.0f;  // the seed itself if nothing else is reachable from it
    for (size_t i = 0; i < n; ++i) {
      if (nearest[i] < kUnreachable && nearest[i] > far_d) {
        far_d = nearest[i];
        far = static_cast<int>(i);
      }
    }
    if (far < 0) break;
    float* out = set->dist.data() + l;
    if (!FloorDistances(g, floor_keys, penalty, config.connectivity, far, &open, &dist, &done, out, kLandmarkStride,
                        cancel)) {
      return nullptr;
    }
    for (size_t i = 0; i < n; ++i) nearest[i] = l == 0 ? out[i * kLandmarkStride] : std::min(nearest[i], out[i * kLandmarkStride]);
    set->count = l + 1;
  }
  set->cpu_ms = ThreadCpuMs() - cpu0;
  set->wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0).count();
  return set->count > 0 ? set : nullptr;
}

void GlobalPlanner::AdoptReady(bool wait) {
  if (!worker_running_ || (!wait && !worker_finished_.load())) return;
  worker_.join();
  worker_running_ = false;
  std::shared_ptr<const Landmarks> set;
  {
    std::lock_guard<std::mutex> lock(ready_mutex_);
    set.swap(ready_);
  }
  if (set) {
    landmarks_ = set;
    landmark_cpu_ms_ = set->cpu_ms;
    landmark_wall_ms_ = set->wall_ms;
    // Duty cycle: the next run may start only after 4x this one's duration (at most 20 % of a core).
    next_start_ = std::chrono::steady_clock::now() +
                  std::chrono::microseconds(static_cast<int64_t>(4000.0 * set->wall_ms));
  }
}

std::shared_ptr<const GlobalPlanner::Landmarks> GlobalPlanner::LandmarksFor(const CostGrid& grid, int start) {
  AdoptReady(false);
  const GridGeometry& g = grid.geometry;
  const size_t n = g.Size();
  if (landmarks_ && SameGeometry(landmarks_->geometry, g) && landmarks_->floor.size() == n) {
    // Valid while no cell is cheaper than in the floor the distances were computed on.
    const uint8_t unknown_key = config_.allow_unknown ? 0 : 255;
    const uint8_t* c = grid.cost.data();
    const uint8_t* f = landmarks_->floor.data();
    uint8_t below = 0;
    for (size_t i = 0; i < n; ++i) {
      const uint8_t k = static_cast<uint8_t>(c[i] + 1);
      below |= static_cast<uint8_t>((k == 0 ? unknown_key : k) < f[i]);
    }
    if (!below) return landmarks_;
  }
  if (config_.landmarks <= 0 || n == 0) return nullptr;
  // No valid set: fold this grid into the floor envelope and compute a new set in the background.
  if (!SameGeometry(envelope_geometry_, g) || envelope_.size() != n) {
    envelope_.resize(n);
    FloorKeys(grid, config_.allow_unknown, envelope_.data());
    envelope_geometry_ = g;
    plans_on_envelope_ = 0;
  } else {
    std::vector<uint8_t> keys(n);
    FloorKeys(grid, config_.allow_unknown, keys.data());
    for (size_t i = 0; i < n; ++i) envelope_[i] = std::min(envelope_[i], keys[i]);
  }
  ++plans_on_envelope_;
  if (plans_on_envelope_ >= 2 && !worker_running_ && std::chrono::steady_clock::now() >= next_start_) {
    worker_finished_ = false;
    worker_running_ = true;
    const GlobalPlannerConfig config = config_;
    const int count = config_.landmarks;
    std::vector<uint8_t> floor = envelope_;
    worker_ = std::thread([this, config, g, count, floor, start]() mutable {
      std::shared_ptr<const Landmarks> set = ComputeLandmarks(config, g, std::move(floor), count, start, &cancel_);
      {
        std::lock_guard<std::mutex> lock(ready_mutex_);
        ready_ = set;
      }
      worker_finished_ = true;
    });
  }
  return nullptr;
}

void GlobalPlanner::WaitForLandmarks() { AdoptReady(true); }

void GlobalPlanner::SetLandmarks(const CostGrid& lower_bound, int count) {
  landmarks_.reset();
  if (count <= 0) return;
  std::vector<uint8_t> floor(lower_bound.cost.size());
  FloorKeys(lower_bound, config_.allow_unknown, floor.data());
  std::shared_ptr<const Landmarks> set = ComputeLandmarks(config_, lower_bound.geometry, std::move(floor), count, -1, nullptr);
  landmarks_ = set;
  if (set) {
    landmark_cpu_ms_ = set->cpu_ms;
    landmark_wall_ms_ = set->wall_ms;
  }
}

size_t GlobalPlanner::landmark_count() {
  AdoptReady(false);
  return landmarks_ ? static_cast<size_t>(landmarks_->count) : 0u;
}

double GlobalPlanner::LineCost(const CostGrid& grid, int a, int b, bool* ok) const {
  const GridGeometry& g = grid.geometry;
  const double ax = a % g.width + 0.5, ay = a / g.width + 0.5;
  const double bx = b % g.width + 0.5, by = b / g.width + 0.5;
  const double len = std::hypot(bx - ax, by - ay);
  const int samples = std::max(1, static_cast<int>(std::ceil(len * 2.0)));  // two per cell crossed
  const bool escaping = grid.cost[a] == kInscribed || grid.cost[a] == kLethal;
  double cost = 0.0;
  *ok = true;
  for (int s = 1; s <= samples; ++s) {
    const double t = (s - 0.5) / samples;
    const int x = static_cast<int>(ax + t * (bx - ax)), y = static_cast<int>(ay + t * (by - ay));
    const double p = CellPenalty(grid.At(x, y), escaping && grid.At(x, y) >= kInscribed);
    if (p < 0.0) {
      *ok = false;
      return 0.0;
    }
    cost += p * len / samples;
  }
  return cost;
}

std::vector<int> GlobalPlanner::Smooth(const CostGrid& grid, const std::vector<int>& cells) const {
  // The grid path's cost up to each cell is its g (exact prefix sums of the optimal path). A shortcut is taken
  // only if its straight line costs no more than the stretch it replaces, so smoothing never trades wall
  // clearance for length.
  std::vector<int> out;
  if (cells.empty()) return out;
  out.push_back(cells.front());
  // Shortcuts span at most kMaxShortcut cells: longer straight stretches just get collinear vertices.
  constexpr size_t kMaxShortcut = 256;
  auto shortcut_ok = [&](size_t i, size_t j) {
    bool ok = false;
    const double line = LineCost(grid, cells[i], cells[j], &ok);
    // 1 % slack absorbs the difference between sampling a line and summing whole cells.
    return ok && line <= 1.01 * (g_[cells[j]] - g_[cells[i]]) + 1e-6;
  };
  size_t i = 0;
  const size_t last = cells.size() - 1;
  while (i < last) {
    // Galloping search for the farthest acceptable shortcut (step doubling, then bisection): O(log L) line
    // checks per vertex instead of L. It may stop short of the true farthest point; the path stays valid.
    size_t good = i + 1, step = 2;
    size_t bad = std::min(last, i + kMaxShortcut) + 1;
    while (i + step < bad && i + step <= last) {
      if (!shortcut_ok(i, i + step)) {
        bad = i + step;
        break;
      }
      good = i + step;
      step *= 2;
    }
    if (bad == std::min(last, i + kMaxShortcut) + 1 && good < bad - 1 && shortcut_ok(i, bad - 1)) good = bad - 1;
    while (bad - good > 1) {
      const size_t mid = (good + bad) / 2;
      if (shortcut_ok(i, mid)) good = mid;
      else bad = mid;
    }
    out.push_back(cells[good]);
    i = good;
  }
  return out;
}

}  // namespace iana_move_base
