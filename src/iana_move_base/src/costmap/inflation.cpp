#include "iana_move_base/costmap/inflation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace iana_move_base {

uint8_t InflatedCost(double distance, const InflationConfig& config) {
  // 1 µm slack: distances come from float cell arithmetic, and a cell exactly at the radius must not flip.
  constexpr double kEps = 1e-6;
  if (distance <= kEps) return kLethal;
  if (distance <= config.inscribed_radius + kEps) return kInscribed;
  if (distance > config.inflation_radius + kEps) return kFree;
  const double c = (kInscribed - 1) * std::exp(-config.cost_scaling_factor * (distance - config.inscribed_radius));
  return static_cast<uint8_t>(std::max(0.0, std::min(static_cast<double>(kInscribed - 1), c)));
}

namespace {

// 1D squared-distance transform of a sampled function (Felzenszwalb & Huttenlocher 2012); f has n entries.
void Transform1D(const float* f, int n, float* d, int* v, float* z) {
  const float kInf = std::numeric_limits<float>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    if (f[q] == kInf) continue;
    if (f[v[k]] == kInf) {  // no finite parabola yet: this one replaces the placeholder
      v[k] = q;
      continue;
    }
    float s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0f * (q - v[k]));
    while (k > 0 && s <= z[k]) {
      --k;
      s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0f * (q - v[k]));
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  if (f[v[0]] == kInf) {
    std::fill(d, d + n, kInf);
    return;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const float dq = static_cast<float>(q - v[k]);
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

std::vector<float> DistanceToLethal(const CostGrid& grid) {
  const int w = grid.geometry.width, h = grid.geometry.height;
  const float kInf = std::numeric_limits<float>::infinity();
  std::vector<float> sq(grid.cost.size());
  for (size_t i = 0; i < sq.size(); ++i) sq[i] = grid.cost[i] == kLethal ? 0.0f : kInf;
  const int n = std::max(w, h);
  std::vector<float> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  for (int x = 0; x < w; ++x) {  // columns
    for (int y = 0; y < h; ++y) f[y] = sq[y * w + x];
    Transform1D(f.data(), h, d.data(), v.data(), z.data());
    for (int y = 0; y < h; ++y) sq[y * w + x] = d[y];
  }
  for (int y = 0; y < h; ++y) {  // rows
    Transform1D(&sq[y * w], w, d.data(), v.data(), z.data());
    std::copy(d.begin(), d.begin() + w, sq.begin() + y * w);
  }
  const float res = static_cast<float>(grid.geometry.resolution);
  for (float& s : sq) s = s == kInf ? kInf : std::sqrt(s) * res;
  return sq;
}

void Inflate(const InflationConfig& config, CostGrid* grid) {
  const std::vector<float> distance = DistanceToLethal(*grid);
  for (size_t i = 0; i < grid->cost.size(); ++i) {
    const uint8_t inflated = InflatedCost(distance[i], config);
    uint8_t& c = grid->cost[i];
    if (c == kUnknown) {
      if (inflated >= kInscribed || (config.inflate_unknown && inflated > kFree)) c = inflated;
    } else {
      c = std::max(c, inflated);
    }
  }
}

}  // namespace iana_move_base
