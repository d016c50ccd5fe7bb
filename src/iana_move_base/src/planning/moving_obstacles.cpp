#include "iana_move_base/planning/moving_obstacles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace iana_move_base {

std::vector<MovingObstacleTracker::Cluster> MovingObstacleTracker::Clusters(const Point2& sensor,
                                                                            const std::vector<Point2>& points,
                                                                            const std::vector<bool>* on_map) const {
  if (on_map != nullptr && on_map->size() != points.size()) on_map = nullptr;
  struct Acc {
    double sx = 0.0, sy = 0.0, x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
    int n = 0, n_map = 0;
    size_t first = 0, last = 0;
    void Add(const Point2& p, size_t i, bool mapped) {
      n_map += mapped ? 1 : 0;
      if (n == 0) {
        x0 = x1 = p.x;
        y0 = y1 = p.y;
        first = i;
      }
      sx += p.x;
      sy += p.y;
      x0 = std::min(x0, p.x);
      x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y);
      y1 = std::max(y1, p.y);
      last = i;
      ++n;
    }
    void Merge(const Acc& o) {
      sx += o.sx;
      sy += o.sy;
      x0 = std::min(x0, o.x0);
      x1 = std::max(x1, o.x1);
      y0 = std::min(y0, o.y0);
      y1 = std::max(y1, o.y1);
      n += o.n;
      n_map += o.n_map;
    }
  };
  std::vector<Acc> accs;
  const Point2* prev = nullptr;
  const double gap2 = config_.cluster_gap * config_.cluster_gap;
  const double range2 = config_.max_range * config_.max_range;
  for (size_t i = 0; i < points.size(); ++i) {
    const Point2& p = points[i];
    const bool valid = std::isfinite(p.x) && std::isfinite(p.y) &&
                       (p.x - sensor.x) * (p.x - sensor.x) + (p.y - sensor.y) * (p.y - sensor.y) <= range2;
    if (!valid) {
      prev = nullptr;  // a beam without echo separates clusters
      continue;
    }
    if (prev == nullptr || (p.x - prev->x) * (p.x - prev->x) + (p.y - prev->y) * (p.y - prev->y) > gap2) {
      accs.emplace_back();
    }
    accs.back().Add(p, i, on_map != nullptr && (*on_map)[i]);
    prev = &p;
  }
  // A 360 degree scan closes on itself: the cluster at the last beam continues into the one at the first.
  if (accs.size() >= 2 && accs.front().first == 0 && accs.back().last + 1 == points.size()) {
    const Point2& a = points.front();
    const Point2& b = points.back();
    if ((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) <= gap2) {
      accs.front().Merge(accs.back());
      accs.pop_back();
    }
  }
  std::vector<Cluster> clusters;
  for (const Acc& a : accs) {
    const double extent = std::hypot(a.x1 - a.x0, a.y1 - a.y0);
    if (a.n < config_.min_cluster_points || extent > config_.max_cluster_extent) continue;
    clusters.push_back({a.sx / a.n, a.sy / a.n, extent, a.n_map >= config_.map_fraction * a.n && a.n_map > 0});
  }
  return clusters;
}

void MovingObstacleTracker::FitVelocity(Track* track) {
  const size_t n = track->obs.size();
  track->vx = track->vy = 0.0;
  if (n < 2) return;
  double mt = 0.0, mx = 0.0, my = 0.0;
  for (const Observation& o : track->obs) {
    mt += o.t;
    mx += o.x;
    my += o.y;
  }
  mt /= n;
  mx /= n;
  my /= n;
  double stt = 0.0, stx = 0.0, sty = 0.0;
  for (const Observation& o : track->obs) {
    stt += (o.t - mt) * (o.t - mt);
    stx += (o.t - mt) * (o.x - mx);
    sty += (o.t - mt) * (o.y - my);
  }
  if (stt <= 1e-9) return;
  track->vx = stx / stt;
  track->vy = sty / stt;
}

void MovingObstacleTracker::Update(double stamp, const Point2& sensor, const std::vector<Point2>& points,
                                   const std::vector<bool>* on_map) {
  if (!std::isfinite(stamp)) return;
  if (stamp < last_stamp_) tracks_.clear();  // time went back (simulator or bag restarted)
  last_stamp_ = stamp;
  const std::vector<Cluster> clusters = Clusters(sensor, points, on_map);

  // Greedy nearest-neighbour association between predicted tracks and clusters, closest pairs first.
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t ti = 0; ti < tracks_.size(); ++ti) {
    const Track& tr = tracks_[ti];
    const Observation& last = tr.obs.back();
    const double age = stamp - last.t;
    const double px = last.x + tr.vx * age, py = last.y + tr.vy * age;
    const double gate = config_.max_speed * age + config_.association_slack;
    for (size_t ci = 0; ci < clusters.size(); ++ci) {
      const double d = std::hypot(clusters[ci].x - px, clusters[ci].y - py);
      if (d <= gate) pairs.emplace_back(d, ti, ci);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> track_used(tracks_.size(), false), cluster_used(clusters.size(), false);
  for (const auto& pr : pairs) {
    const size_t ti = std::get<1>(pr), ci = std::get<2>(pr);
    if (track_used[ti] || cluster_used[ci]) continue;
    track_used[ti] = cluster_used[ci] = true;
    Track& tr = tracks_[ti];
    tr.obs.push_back({stamp, clusters[ci].x, clusters[ci].y});
    while (tr.obs.size() > 2 && stamp - tr.obs.front().t > config_.history) tr.obs.pop_front();
    tr.radius = std::max(config_.min_radius, 0.5 * clusters[ci].extent);
    tr.on_map = clusters[ci].on_map;
    FitVelocity(&tr);
  }
  std::vector<Track> kept;
  kept.reserve(tracks_.size() + clusters.size());
  for (Track& tr : tracks_) {
    const Observation& last = tr.obs.back();
    const double age = stamp - last.t;
    bool keep = age <= config_.max_missing;
    if (!keep && age <= std::max(config_.max_coast, config_.max_coast_blind) && IsMover(tr)) {
      bool blind = false;
      keep = !SeenThrough(sensor, points, last.x + tr.vx * age, last.y + tr.vy * age, tr.radius, &blind) &&
             age <= (blind ? config_.max_coast_blind : config_.max_coast);
    }
    if (keep) kept.push_back(std::move(tr));
  }
  for (size_t ci = 0; ci < clusters.size(); ++ci) {
    if (cluster_used[ci]) continue;
    Track tr;
    tr.obs.push_back({stamp, clusters[ci].x, clusters[ci].y});
    tr.radius = std::max(config_.min_radius, 0.5 * clusters[ci].extent);
    tr.on_map = clusters[ci].on_map;
    kept.push_back(std::move(tr));
  }
  tracks_.swap(kept);
}

bool MovingObstacleTracker::IsMover(const Track& tr) const {
  return !tr.on_map && static_cast<int>(tr.obs.size()) >= config_.min_observations &&
         std::hypot(tr.vx, tr.vy) >= config_.min_speed;
}

bool MovingObstacleTracker::SeenThrough(const Point2& sensor, const std::vector<Point2>& points, double x, double y,
                                        double radius, bool* blind) {
  if (blind != nullptr) *blind = false;
  const double dist = std::hypot(x - sensor.x, y - sensor.y);
  if (dist <= radius) return false;  // the sensor is inside the predicted disc: no beam can pass it
  const double bearing = std::atan2(y - sensor.y, x - sensor.x);
  const double half_width = std::asin(radius / dist);
  bool any_echo = false;
  for (const Point2& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const double a = std::atan2(p.y - sensor.y, p.x - sensor.x) - bearing;
    if (std::fabs(std::atan2(std::sin(a), std::cos(a))) > half_width) continue;
    any_echo = true;
    if (std::hypot(p.x - sensor.x, p.y - sensor.y) > dist + radius) return true;
  }
  if (blind != nullptr) *blind = !any_echo;
  return false;
}

std::vector<MovingObstacle> MovingObstacleTracker::Movers() const {
  std::vector<MovingObstacle> movers;
  for (const Track& tr : tracks_) {
    if (!IsMover(tr)) continue;
    const Observation& last = tr.obs.back();
    const double age = last_stamp_ - last.t;  // a track missed in the last scan is carried forward
    movers.push_back({last.x + tr.vx * age, last.y + tr.vy * age, tr.vx, tr.vy, tr.radius});
  }
  return movers;
}

std::vector<Point2> ContactsNotOnMovers(const std::vector<Point2>& points, const std::vector<MovingObstacle>& movers,
                                        double margin) {
  std::vector<Point2> kept;
  for (const Point2& p : points) {
    bool explained = false;
    for (const MovingObstacle& m : movers) {
      if (std::hypot(p.x - m.x, p.y - m.y) <= m.radius + margin) {
        explained = true;
        break;
      }
    }
    if (!explained) kept.push_back(p);
  }
  return kept;
}

std::vector<Point2> ContactsNotSeen(const std::vector<Point2>& points, const std::vector<Point2>& echoes, double margin) {
  std::vector<Point2> kept;
  for (const Point2& p : points) {
    bool seen = false;
    for (const Point2& e : echoes) {
      if (std::isfinite(e.x) && std::isfinite(e.y) && std::hypot(p.x - e.x, p.y - e.y) <= margin) {
        seen = true;
        break;
      }
    }
    if (!seen) kept.push_back(p);
  }
  return kept;
}

}  // namespace iana_move_base
