// A dense 2D grid of cells that grows on demand; cell (i, j) covers
// [ (i + offset_x) * resolution, (i + 1 + offset_x) * resolution ) in x (same in y),
// so growing never moves existing cells relative to the world.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace iana_slam_cpp {
namespace slam {

template <typename T>
class Grid2D {
 public:
  Grid2D() = default;
  Grid2D(double resolution, T unknown_value) : resolution_(resolution), unknown_(unknown_value) {}

  double resolution() const { return resolution_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int offset_x() const { return offset_x_; }
  int offset_y() const { return offset_y_; }
  T unknown_value() const { return unknown_; }
  bool empty() const { return width_ == 0 || height_ == 0; }
  // World coordinates [m] of the lower-left corner of cell (0, 0).
  double origin_x() const { return offset_x_ * resolution_; }
  double origin_y() const { return offset_y_ * resolution_; }

  // Index of the cell containing world coordinate x [m] (may be outside the grid).
  int CellX(double x) const { return static_cast<int>(std::floor(x / resolution_)) - offset_x_; }
  int CellY(double y) const { return static_cast<int>(std::floor(y / resolution_)) - offset_y_; }

  bool Contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  T Get(int ix, int iy) const { return Contains(ix, iy) ? data_[Index(ix, iy)] : unknown_; }
  T& At(int ix, int iy) { return data_[Index(ix, iy)]; }
  const T& At(int ix, int iy) const { return data_[Index(ix, iy)]; }
  const std::vector<T>& data() const { return data_; }
  std::vector<T>& mutable_data() { return data_; }

  // Makes the grid cover the world box [min, max] [m]; grows by at least `margin` [m] on each
  // side that has to grow, so that a moving robot does not reallocate on every scan.
  void EnsureCovers(double min_x, double min_y, double max_x, double max_y, double margin = 4.0) {
    int lo_x = static_cast<int>(std::floor(min_x / resolution_));
    int lo_y = static_cast<int>(std::floor(min_y / resolution_));
    int hi_x = static_cast<int>(std::floor(max_x / resolution_));
    int hi_y = static_cast<int>(std::floor(max_y / resolution_));
    if (!empty() && lo_x >= offset_x_ && lo_y >= offset_y_ && hi_x < offset_x_ + width_ &&
        hi_y < offset_y_ + height_) {
      return;
    }
    const int m = static_cast<int>(std::ceil(margin / resolution_));
    int new_lo_x = lo_x, new_lo_y = lo_y, new_hi_x = hi_x, new_hi_y = hi_y;
    if (!empty()) {
      new_lo_x = lo_x < offset_x_ ? lo_x - m : offset_x_;
      new_lo_y = lo_y < offset_y_ ? lo_y - m : offset_y_;
      new_hi_x = hi_x >= offset_x_ + width_ ? hi_x + m : offset_x_ + width_ - 1;
      new_hi_y = hi_y >= offset_y_ + height_ ? hi_y + m : offset_y_ + height_ - 1;
    } else {
      new_lo_x -= m;
      new_lo_y -= m;
      new_hi_x += m;
      new_hi_y += m;
    }
    Resize(new_lo_x, new_lo_y, new_hi_x - new_lo_x + 1, new_hi_y - new_lo_y + 1);
  }

  // Sets the exact cell box (used when loading a map); cells keep their world position.
  void Resize(int new_offset_x, int new_offset_y, int new_width, int new_height) {
    std::vector<T> fresh(static_cast<size_t>(new_width) * new_height, unknown_);
    for (int iy = 0; iy < height_; ++iy) {
      const int ny = iy + offset_y_ - new_offset_y;
      if (ny < 0 || ny >= new_height) continue;
      for (int ix = 0; ix < width_; ++ix) {
        const int nx = ix + offset_x_ - new_offset_x;
        if (nx < 0 || nx >= new_width) continue;
        fresh[static_cast<size_t>(ny) * new_width + nx] = data_[Index(ix, iy)];
      }
    }
    data_.swap(fresh);
    offset_x_ = new_offset_x;
    offset_y_ = new_offset_y;
    width_ = new_width;
    height_ = new_height;
  }

  void Clear() {
    data_.clear();
    width_ = height_ = 0;
    offset_x_ = offset_y_ = 0;
  }

 private:
  size_t Index(int ix, int iy) const { return static_cast<size_t>(iy) * width_ + ix; }

  double resolution_ = 0.05;
  T unknown_{};
  int offset_x_ = 0;
  int offset_y_ = 0;
  int width_ = 0;
  int height_ = 0;
  std::vector<T> data_;
};

}  // namespace slam
}  // namespace iana_slam_cpp
