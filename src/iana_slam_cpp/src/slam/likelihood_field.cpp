#include "iana_slam_cpp/slam/likelihood_field.h"

#include <algorithm>
#include <cmath>

namespace iana_slam_cpp {
namespace slam {

LikelihoodField::LikelihoodField(double resolution, double sigma)
    : sigma_(sigma),
      // Three sigma: beyond that the kernel is below 1.1 %, lost in the 8-bit quantisation.
      radius_cells_(static_cast<int>(std::ceil(3.0 * sigma / resolution))),
      grid_(resolution, 0) {
  // A table over squared distance: 1/64 of a cell squared is far below the 8-bit resolution.
  lut_step_ = resolution * resolution / 64.0;
  const double max_d = (radius_cells_ + 1.5) * resolution;
  const size_t n = static_cast<size_t>(max_d * max_d / lut_step_) + 2;
  kernel_lut_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    kernel_lut_[i] = static_cast<uint8_t>(std::lround(255.0 * std::exp(-(i * lut_step_) / (2.0 * sigma * sigma))));
  }
}

uint8_t LikelihoodField::KernelValue(double d2) const {
  const size_t i = static_cast<size_t>(d2 / lut_step_ + 0.5);
  return i < kernel_lut_.size() ? kernel_lut_[i] : 0;
}

void LikelihoodField::AddScan(const PointCloud2D& pts, double max_gap) {
  if (pts.empty()) return;
  float min_x = pts[0].x(), max_x = min_x, min_y = pts[0].y(), max_y = min_y;
  for (const auto& p : pts) {
    min_x = std::min(min_x, p.x());
    max_x = std::max(max_x, p.x());
    min_y = std::min(min_y, p.y());
    max_y = std::max(max_y, p.y());
  }
  const double pad = (radius_cells_ + 2) * grid_.resolution();
  grid_.EnsureCovers(min_x - pad, min_y - pad, max_x + pad, max_y + pad);
  const float gap2 = static_cast<float>(max_gap * max_gap);
  for (size_t i = 0; i < pts.size(); ++i) {
    const bool join = i + 1 < pts.size() && (pts[i + 1] - pts[i]).squaredNorm() < gap2;
    AddSegment(pts[i], join ? pts[i + 1] : pts[i]);
  }
}

// Max-updates every cell near segment ab with the kernel of its distance to the segment.
void LikelihoodField::AddSegment(const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  const double res = grid_.resolution();
  const int x0 = grid_.CellX(std::min(a.x(), b.x())) - radius_cells_, x1 = grid_.CellX(std::max(a.x(), b.x())) + radius_cells_;
  const int y0 = grid_.CellY(std::min(a.y(), b.y())) - radius_cells_, y1 = grid_.CellY(std::max(a.y(), b.y())) + radius_cells_;
  const double ax = a.x(), ay = a.y(), dx = b.x() - ax, dy = b.y() - ay;
  const double len2 = dx * dx + dy * dy;
  for (int iy = y0; iy <= y1; ++iy) {
    const double cy = (iy + grid_.offset_y() + 0.5) * res;
    for (int ix = x0; ix <= x1; ++ix) {
      const double cx = (ix + grid_.offset_x() + 0.5) * res;
      double t = len2 > 0.0 ? ((cx - ax) * dx + (cy - ay) * dy) / len2 : 0.0;
      t = std::min(1.0, std::max(0.0, t));
      const double ex = ax + t * dx - cx, ey = ay + t * dy - cy;
      const uint8_t q = KernelValue(ex * ex + ey * ey);
      uint8_t& cell = grid_.At(ix, iy);
      if (q > cell) cell = q;
    }
  }
}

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

namespace {
// Catmull-Rom (cubic convolution, a = -0.5) weights and their derivatives for the nodes
// -1, 0, 1, 2 at fraction t in [0, 1). Bilinear interpolation would put every maximum on a
// cell centre and bias sub-cell matches by up to half a cell.
void CubicWeights(double t, double w[4], double dw[4]) {
  const double t2 = t * t, t3 = t2 * t;
  w[0] = 0.5 * (-t3 + 2.0 * t2 - t);
  w[1] = 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0);
  w[2] = 0.5 * (-3.0 * t3 + 4.0 * t2 + t);
  w[3] = 0.5 * (t3 - t2);
  dw[0] = 0.5 * (-3.0 * t2 + 4.0 * t - 1.0);
  dw[1] = 0.5 * (9.0 * t2 - 10.0 * t);
  dw[2] = 0.5 * (-9.0 * t2 + 8.0 * t + 1.0);
  dw[3] = 0.5 * (3.0 * t2 - 2.0 * t);
}
}  // namespace

double LikelihoodField::ValueAndGradient(double x, double y, double* dx, double* dy) const {
  const double res = grid_.resolution();
  // Cell centres are the interpolation nodes.
  const double gx = x / res - grid_.offset_x() - 0.5;
  const double gy = y / res - grid_.offset_y() - 0.5;
  const int ix = static_cast<int>(std::floor(gx)), iy = static_cast<int>(std::floor(gy));
  double wx[4], dwx[4], wy[4], dwy[4];
  CubicWeights(gx - ix, wx, dwx);
  CubicWeights(gy - iy, wy, dwy);
  double v = 0.0, vx = 0.0, vy = 0.0;
  for (int j = 0; j < 4; ++j) {
    double row = 0.0, row_dx = 0.0;
    for (int i = 0; i < 4; ++i) {
      const double c = grid_.Get(ix - 1 + i, iy - 1 + j);
      row += wx[i] * c;
      row_dx += dwx[i] * c;
    }
    v += wy[j] * row;
    vx += wy[j] * row_dx;
    vy += dwy[j] * row;
  }
  const double scale = 1.0 / 255.0;
  *dx = vx * scale / res;
  *dy = vy * scale / res;
  return v * scale;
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
