#include "iana_slam_cpp/slam/likelihood_field.h"

#include <algorithm>
#include <cmath>

namespace iana_slam_cpp {
namespace slam {

LikelihoodField::LikelihoodField(double resolution, double sigma)
    : sigma_(sigma),
      // Three sigma: beyond that the kernel is below 1.1 %, lost in the 8-bit quantisation.
      radius_cells_(static_cast<int>(std::ceil(3.0 * sigma / resolution))),
      grid_(resolution, 0) {}

void LikelihoodField::AddHits(const PointCloud2D& world_points) {
  if (world_points.empty()) return;
  float min_x = world_points[0].x(), max_x = min_x, min_y = world_points[0].y(), max_y = min_y;
  for (const auto& p : world_points) {
    min_x = std::min(min_x, p.x());
    max_x = std::max(max_x, p.x());
    min_y = std::min(min_y, p.y());
    max_y = std::max(max_y, p.y());
  }
  const double pad = (radius_cells_ + 1) * grid_.resolution();
  grid_.EnsureCovers(min_x - pad, min_y - pad, max_x + pad, max_y + pad);
  for (const auto& p : world_points) AddHit(p.x(), p.y(), 1.0f);
}

void LikelihoodField::AddHit(float x, float y, float weight) {
  const double res = grid_.resolution();
  const double pad = (radius_cells_ + 1) * res;
  grid_.EnsureCovers(x - pad, y - pad, x + pad, y + pad);
  const int cx = grid_.CellX(x), cy = grid_.CellY(y);
  const double inv_two_sigma2 = 1.0 / (2.0 * sigma_ * sigma_);
  for (int iy = cy - radius_cells_; iy <= cy + radius_cells_; ++iy) {
    const double wy = (iy + grid_.offset_y() + 0.5) * res - y;
    for (int ix = cx - radius_cells_; ix <= cx + radius_cells_; ++ix) {
      const double wx = (ix + grid_.offset_x() + 0.5) * res - x;
      const double v = weight * std::exp(-(wx * wx + wy * wy) * inv_two_sigma2);
      const uint8_t q = static_cast<uint8_t>(std::lround(255.0 * v));
      uint8_t& cell = grid_.At(ix, iy);
      if (q > cell) cell = q;
    }
  }
}

double LikelihoodField::Value(double x, double y) const {
  double dx, dy;
  return ValueAndGradient(x, y, &dx, &dy);
}

double LikelihoodField::ValueAndGradient(double x, double y, double* dx, double* dy) const {
  const double res = grid_.resolution();
  // Cell centres are the interpolation nodes.
  const double gx = x / res - grid_.offset_x() - 0.5;
  const double gy = y / res - grid_.offset_y() - 0.5;
  const int ix = static_cast<int>(std::floor(gx)), iy = static_cast<int>(std::floor(gy));
  const double fx = gx - ix, fy = gy - iy;
  const double v00 = grid_.Get(ix, iy), v10 = grid_.Get(ix + 1, iy);
  const double v01 = grid_.Get(ix, iy + 1), v11 = grid_.Get(ix + 1, iy + 1);
  const double scale = 1.0 / 255.0;
  *dx = ((v10 - v00) * (1.0 - fy) + (v11 - v01) * fy) * scale / res;
  *dy = ((v01 - v00) * (1.0 - fx) + (v11 - v10) * fx) * scale / res;
  return ((v00 * (1.0 - fx) + v10 * fx) * (1.0 - fy) + (v01 * (1.0 - fx) + v11 * fx) * fy) * scale;
}

MaxPyramid::MaxPyramid(const Grid2D<uint8_t>& level0, int levels) {
  levels_.resize(std::max(levels, 1));
  Level& l0 = levels_[0];
  l0.width = level0.width();
  l0.height = level0.height();
  l0.data = level0.data();
  for (int l = 1; l < static_cast<int>(levels_.size()); ++l) {
    const Level& prev = levels_[l - 1];
    const int half = 1 << (l - 1);
    Level& cur = levels_[l];
    cur.shift = prev.shift + half;
    cur.width = prev.width + half;
    cur.height = prev.height + half;
    // Two passes of a 2-tap max with stride `half` double the block edge.
    std::vector<uint8_t> tmp(static_cast<size_t>(cur.width) * prev.height, 0);
    for (int y = 0; y < prev.height; ++y) {
      for (int x = 0; x < cur.width; ++x) {
        const int px0 = x - half, px1 = x;  // cur x maps to prev x - half (shift grew by half)
        uint8_t a = (px0 >= 0 && px0 < prev.width) ? prev.data[static_cast<size_t>(y) * prev.width + px0] : 0;
        uint8_t b = (px1 >= 0 && px1 < prev.width) ? prev.data[static_cast<size_t>(y) * prev.width + px1] : 0;
        tmp[static_cast<size_t>(y) * cur.width + x] = std::max(a, b);
      }
    }
    cur.data.assign(static_cast<size_t>(cur.width) * cur.height, 0);
    for (int y = 0; y < cur.height; ++y) {
      const int py0 = y - half, py1 = y;
      for (int x = 0; x < cur.width; ++x) {
        uint8_t a = (py0 >= 0 && py0 < prev.height) ? tmp[static_cast<size_t>(py0) * cur.width + x] : 0;
        uint8_t b = (py1 >= 0 && py1 < prev.height) ? tmp[static_cast<size_t>(py1) * cur.width + x] : 0;
        cur.data[static_cast<size_t>(y) * cur.width + x] = std::max(a, b);
      }
    }
  }
}

size_t MaxPyramid::MemoryBytes() const {
  size_t n = 0;
  for (const auto& l : levels_) n += l.data.size();
  return n;
}

}  // namespace slam
}  // namespace iana_slam_cpp
