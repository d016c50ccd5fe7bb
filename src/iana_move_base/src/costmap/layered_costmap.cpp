#include "iana_move_base/costmap/layered_costmap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdlib>

namespace iana_move_base {

void LayeredCostmap::SetStaticMap(const GridGeometry& geometry, const std::vector<int8_t>& occupancy) {
  const bool same = has_static_ && geometry.width == master_.geometry.width &&
                    geometry.height == master_.geometry.height &&
                    std::fabs(geometry.origin_x - master_.geometry.origin_x) < 1e-9 &&
                    std::fabs(geometry.origin_y - master_.geometry.origin_y) < 1e-9 &&
                    std::fabs(geometry.resolution - master_.geometry.resolution) < 1e-12;
  if (!same) {
    // A grown SLAM map keeps its obstacle observations where the new grid still covers them.
    std::vector<uint8_t> old_obstacle = obstacle_;
    const GridGeometry old = master_.geometry;
    master_.Reset(geometry, kUnknown);
    obstacle_.assign(geometry.Size(), kUnknown);
    if (!old_obstacle.empty() && std::fabs(old.resolution - geometry.resolution) < 1e-12) {
      for (int y = 0; y < old.height; ++y) {
        for (int x = 0; x < old.width; ++x) {
          double wx, wy;
          int nx, ny;
          old.MapToWorld(x, y, &wx, &wy);
          if (geometry.WorldToMap(wx, wy, &nx, &ny)) obstacle_[geometry.Index(nx, ny)] = old_obstacle[old.Index(x, y)];
        }
      }
    }
  }
  static_.resize(geometry.Size());
  const uint8_t unknown = config_.track_unknown_space ? kUnknown : kFree;
  for (size_t i = 0; i < static_.size() && i < occupancy.size(); ++i) {
    const int8_t o = occupancy[i];
    static_[i] = o < 0 ? unknown : (o >= config_.lethal_threshold ? kLethal : kFree);
  }
  has_static_ = true;
}

void LayeredCostmap::Resize(const GridGeometry& geometry) {
  master_.Reset(geometry, kFree);
  obstacle_.assign(geometry.Size(), kUnknown);
  static_.clear();
  has_static_ = false;
}

void LayeredCostmap::Recentre(double x, double y) {
  GridGeometry& g = master_.geometry;
  // Snap the origin to whole cells so that kept cells keep their exact world positions.
  const int shift_x = static_cast<int>(std::floor((x - 0.5 * g.width * g.resolution - g.origin_x) / g.resolution));
  const int shift_y = static_cast<int>(std::floor((y - 0.5 * g.height * g.resolution - g.origin_y) / g.resolution));
  if (shift_x == 0 && shift_y == 0) return;
  std::vector<uint8_t> moved(obstacle_.size(), kUnknown);
  for (int my = 0; my < g.height; ++my) {
    const int oy = my + shift_y;
    if (oy < 0 || oy >= g.height) continue;
    for (int mx = 0; mx < g.width; ++mx) {
      const int ox = mx + shift_x;
      if (ox < 0 || ox >= g.width) continue;
      moved[g.Index(mx, my)] = obstacle_[g.Index(ox, oy)];
    }
  }
  obstacle_.swap(moved);
  prior_.clear();
  g.origin_x += shift_x * g.resolution;
  g.origin_y += shift_y * g.resolution;
}

void LayeredCostmap::ClearRay(double x0, double y0, double x1, double y1) {
  const GridGeometry& g = master_.geometry;
  // Clip the ray to the grid so that long beams from a robot near the edge still clear what lies inside.
  const double len = std::hypot(x1 - x0, y1 - y0);
  if (len <= 0.0) return;
  int cx0, cy0, cx1, cy1;
  if (!g.WorldToMap(x0, y0, &cx0, &cy0)) return;
  double t_max = 1.0;
  const double min_x = g.origin_x, max_x = g.origin_x + g.width * g.resolution - 1e-6;
  const double min_y = g.origin_y, max_y = g.origin_y + g.height * g.resolution - 1e-6;
  if (x1 < min_x) t_max = std::min(t_max, (min_x - x0) / (x1 - x0));
  if (x1 > max_x) t_max = std::min(t_max, (max_x - x0) / (x1 - x0));
  if (y1 < min_y) t_max = std::min(t_max, (min_y - y0) / (y1 - y0));
  if (y1 > max_y) t_max = std::min(t_max, (max_y - y0) / (y1 - y0));
  g.WorldToMap(x0 + t_max * (x1 - x0), y0 + t_max * (y1 - y0), &cx1, &cy1);
  cx1 = std::max(0, std::min(g.width - 1, cx1));
  cy1 = std::max(0, std::min(g.height - 1, cy1));
  TraceLine(cx0, cy0, cx1, cy1, [&](int mx, int my) {
    obstacle_[g.Index(mx, my)] = kFree;
    return true;
  });
}

void LayeredCostmap::AddScan(const ScanInFrame& scan) {
  const GridGeometry& g = master_.geometry;
  if (g.Size() == 0) return;
  const ObstacleLayerConfig& c = config_.obstacles;
  const size_t n = std::min(scan.end_x.size(), std::min(scan.end_y.size(), scan.hit.size()));
  for (size_t i = 0; i < n; ++i) {
    double dx = scan.end_x[i] - scan.origin_x, dy = scan.end_y[i] - scan.origin_y;
    const double r = std::hypot(dx, dy);
    if (!std::isfinite(r) || r <= 0.0) continue;
    if (!scan.hit[i] && !c.inf_is_valid) continue;
    // Stop the clearing one cell short of an echo, so that the echo's own cell is never cleared.
    const double clear_to = scan.hit[i] ? std::min(r - g.resolution, c.raytrace_range) : c.raytrace_range;
    if (clear_to > 0.0) {
      ClearRay(scan.origin_x, scan.origin_y, scan.origin_x + dx / r * clear_to, scan.origin_y + dy / r * clear_to);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    if (!scan.hit[i]) continue;
    const double r = std::hypot(scan.end_x[i] - scan.origin_x, scan.end_y[i] - scan.origin_y);
    if (!(r < c.obstacle_range)) continue;
    int mx, my;
    if (g.WorldToMap(scan.end_x[i], scan.end_y[i], &mx, &my)) obstacle_[g.Index(mx, my)] = kLethal;
  }
}

void LayeredCostmap::ClearObstaclesOutside(double x, double y, double side) {
  const GridGeometry& g = master_.geometry;
  const double half = 0.5 * side;
  for (int my = 0; my < g.height; ++my) {
    for (int mx = 0; mx < g.width; ++mx) {
      double wx, wy;
      g.MapToWorld(mx, my, &wx, &wy);
      if (side <= 0.0 || std::fabs(wx - x) > half || std::fabs(wy - y) > half) obstacle_[g.Index(mx, my)] = kUnknown;
    }
  }
}

void LayeredCostmap::ClearFootprint(double x, double y, double radius) {
  const GridGeometry& g = master_.geometry;
  int cx, cy;
  g.WorldToMap(x, y, &cx, &cy);
  const int r = static_cast<int>(std::ceil(radius / g.resolution));
  for (int my = cy - r; my <= cy + r; ++my) {
    for (int mx = cx - r; mx <= cx + r; ++mx) {
      if (!g.Contains(mx, my)) continue;
      double wx, wy;
      g.MapToWorld(mx, my, &wx, &wy);
      if (std::hypot(wx - x, wy - y) <= radius) obstacle_[g.Index(mx, my)] = kFree;
    }
  }
}

void LayeredCostmap::SetPrior(const LayeredCostmap& source, double tx, double ty, double yaw, double robot_x,
                              double robot_y, double keep_free) {
  const GridGeometry& g = master_.geometry;
  const GridGeometry& sg = source.master_.geometry;
  prior_.assign(g.Size(), kFree);
  if (!source.has_static_ || source.static_.size() != sg.Size() || g.Size() == 0) return;
  const double c = std::cos(yaw), s = std::sin(yaw);
  // The source cells that can land in this grid: this grid's corners mapped back into the source frame.
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (int k = 0; k < 4; ++k) {
    const double px = g.origin_x + (k & 1 ? g.width : 0) * g.resolution - tx;
    const double py = g.origin_y + (k & 2 ? g.height : 0) * g.resolution - ty;
    const double sx = c * px + s * py, sy = -s * px + c * py;
    x0 = std::min(x0, sx);
    x1 = std::max(x1, sx);
    y0 = std::min(y0, sy);
    y1 = std::max(y1, sy);
  }
  const int mx0 = std::max(0, static_cast<int>(std::floor((x0 - sg.origin_x) / sg.resolution)) - 1);
  const int my0 = std::max(0, static_cast<int>(std::floor((y0 - sg.origin_y) / sg.resolution)) - 1);
  const int mx1 = std::min(sg.width - 1, static_cast<int>(std::floor((x1 - sg.origin_x) / sg.resolution)) + 1);
  const int my1 = std::min(sg.height - 1, static_cast<int>(std::floor((y1 - sg.origin_y) / sg.resolution)) + 1);
  // Forward mapping of every lethal source cell, at its centre and at its four half-cell corners, so that a
  // one-cell wall stays closed when the grids are rotated or offset against each other.
  const double h = 0.5 * sg.resolution;
  const double keep2 = keep_free * keep_free;
  for (int my = my0; my <= my1; ++my) {
    for (int mx = mx0; mx <= mx1; ++mx) {
      if (source.static_[sg.Index(mx, my)] != kLethal) continue;
      double wx, wy;
      sg.MapToWorld(mx, my, &wx, &wy);
      const double ox[5] = {0.0, -h, h, -h, h}, oy[5] = {0.0, -h, -h, h, h};
      for (int k = 0; k < 5; ++k) {
        const double px = wx + 0.99 * ox[k], py = wy + 0.99 * oy[k];
        const double lx = c * px - s * py + tx, ly = s * px + c * py + ty;
        if ((lx - robot_x) * (lx - robot_x) + (ly - robot_y) * (ly - robot_y) < keep2) continue;
        int cx, cy;
        if (g.WorldToMap(lx, ly, &cx, &cy)) prior_[g.Index(cx, cy)] = kLethal;
      }
    }
  }
}

bool LayeredCostmap::PriorNear(double x, double y, double radius) const {
  const GridGeometry& g = master_.geometry;
  if (prior_.size() != g.Size() || g.Size() == 0) return false;
  int cx, cy;
  g.WorldToMap(x, y, &cx, &cy);
  const int r = static_cast<int>(std::ceil(radius / g.resolution));
  for (int my = cy - r; my <= cy + r; ++my) {
    for (int mx = cx - r; mx <= cx + r; ++mx) {
      if (!g.Contains(mx, my) || prior_[g.Index(mx, my)] != kLethal) continue;
      double wx, wy;
      g.MapToWorld(mx, my, &wx, &wy);
      if (std::hypot(wx - x, wy - y) <= radius) return true;
    }
  }
  return false;
}

void LayeredCostmap::AddContact(double x, double y, double stamp) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(stamp)) return;
  contacts_.push_back({x, y, stamp});
}

bool LayeredCostmap::ForgetContactsBefore(double stamp) {
  const size_t before = contacts_.size();
  contacts_.erase(std::remove_if(contacts_.begin(), contacts_.end(), [stamp](const Contact& c) { return c.stamp < stamp; }),
                  contacts_.end());
  return contacts_.size() != before;
}

void LayeredCostmap::Update() {
  const size_t n = master_.geometry.Size();
  const uint8_t unknown = config_.track_unknown_space ? kUnknown : kFree;
  observed_.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    uint8_t c = has_static_ && config_.use_static_map ? static_[i] : unknown;
    const uint8_t o = config_.use_obstacles ? obstacle_[i] : kUnknown;
    observed_[i] = (o != kUnknown || (has_static_ && config_.use_static_map && static_[i] != kUnknown) ||
                    (prior_.size() == n && prior_[i] == kLethal)) ? 1 : 0;
    // costmap_2d's updateWithMax: an observation overrides "unknown" and can only raise a known cost.
    if (o != kUnknown && (c == kUnknown || o > c)) c = o;
    if (prior_.size() == n && prior_[i] == kLethal) c = kLethal;
    master_.cost[i] = c;
  }
  for (const Contact& contact : contacts_) {
    int mx, my;
    if (!master_.geometry.WorldToMap(contact.x, contact.y, &mx, &my)) continue;
    const size_t i = master_.geometry.Index(mx, my);
    master_.cost[i] = kLethal;
    observed_[i] = 1;
  }
  Inflate(config_.inflation, &master_);
}

CostGrid LayeredCostmap::StaticOnly() const {
  CostGrid grid;
  const uint8_t unknown = config_.track_unknown_space ? kUnknown : kFree;
  grid.Reset(master_.geometry, unknown);
  if (has_static_) grid.cost = static_;
  Inflate(config_.inflation, &grid);
  return grid;
}

std::vector<int8_t> ToOccupancy(const std::vector<uint8_t>& cost) {
  std::vector<int8_t> out(cost.size());
  for (size_t i = 0; i < cost.size(); ++i) {
    const uint8_t c = cost[i];
    if (c == kUnknown) out[i] = -1;
    else if (c == kLethal) out[i] = 100;
    else if (c == kInscribed) out[i] = 99;
    else if (c == kFree) out[i] = 0;
    else out[i] = static_cast<int8_t>(1 + (97 * (c - 1)) / 251);
  }
  return out;
}

}  // namespace iana_move_base
