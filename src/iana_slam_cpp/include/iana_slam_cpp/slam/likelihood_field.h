// A matching grid: each cell holds how likely a laser return falls there, 0..255 standing for
// 0..1, built as the maximum of Gaussian kernels around observed hits (a smoothed occupancy
// likelihood that gives the scan matcher a wide, smooth basin), plus the max-pooled pyramid
// that bounds the branch-and-bound search.
#pragma once

#include <cstdint>
#include <vector>

#include "iana_slam_cpp/slam/grid2d.h"
#include "iana_slam_cpp/slam/range_scan.h"

namespace iana_slam_cpp {
namespace slam {

class LikelihoodField {
 public:
  // resolution [m] per cell; sigma [m] of the Gaussian around each hit.
  LikelihoodField(double resolution, double sigma);

  // Adds hits given in the field's (world) frame [m].
  void AddHits(const PointCloud2D& world_points);
  // Adds the returns of one scan, in beam order, in the field's frame [m]: neighbouring
  // returns closer than max_gap [m] are joined by a segment, so a wall is a continuous ridge
  // rather than a row of bumps (bumps pull matched points towards the old beams and bias
  // the rotation).
  void AddScan(const PointCloud2D& world_points_in_beam_order, double max_gap);
  // Adds one hit with a weight in [0, 1] scaling its kernel (used for loaded maps).
  void AddHit(float x, float y, float weight = 1.0f);

  // Bicubic (Catmull-Rom) value, about [0, 1], at (x, y) [m] and its gradient [1/m].
  double Value(double x, double y) const;
  double ValueAndGradient(double x, double y, double* dx, double* dy) const;

  const Grid2D<uint8_t>& grid() const { return grid_; }
  double resolution() const { return grid_.resolution(); }
  double sigma() const { return sigma_; }
  size_t MemoryBytes() const { return grid_.data().size(); }

 private:
  void AddSegment(const Eigen::Vector2f& a, const Eigen::Vector2f& b);
  uint8_t KernelValue(double squared_distance) const;

  double sigma_;
  int radius_cells_;
  std::vector<uint8_t> kernel_lut_;  // value by squared distance in steps of lut_step_
  double lut_step_;
  Grid2D<uint8_t> grid_;
};

// Level l holds, at level-0 cell (x, y), the maximum of level 0 over
// [x, x + 2^l) x [y, y + 2^l): an upper bound for every translation in that block.
class MaxPyramid {
 public:
  MaxPyramid() = default;
  MaxPyramid(const Grid2D<uint8_t>& level0, int levels);
  int levels() const { return static_cast<int>(levels_.size()); }
  // Level value at level-0 cell coordinates (may be out of range: returns 0).
  uint8_t Get(int level, int cx, int cy) const {
    const Level& l = levels_[level];
    const int x = cx + l.shift, y = cy + l.shift;
    if (x < 0 || y < 0 || x >= l.width || y >= l.height) return 0;
    return l.data[static_cast<size_t>(y) * l.width + x];
  }
  size_t MemoryBytes() const;

 private:
  struct Level {
    int shift = 0;  // level-0 cell cx is stored at cx + shift
    int width = 0;
    int height = 0;
    std::vector<uint8_t> data;
  };
  std::vector<Level> levels_;
};

}  // namespace slam
}  // namespace iana_slam_cpp
