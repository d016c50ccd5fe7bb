// Scan-to-map matching on a LikelihoodField: an exhaustive correlative search over a small
// window (front end), a branch-and-bound correlative search over a large window (loop
// closure, relocalisation), and a Gauss-Newton refinement on the bicubic field.
// Poses are of the sensor in the field's frame; points are in the sensor frame [m].
#pragma once

#include "iana_slam_cpp/slam/likelihood_field.h"
#include "iana_slam_cpp/slam/pose2.h"
#include "iana_slam_cpp/slam/range_scan.h"

namespace iana_slam_cpp {
namespace slam {

// Mean field value [0, 1] of the points placed at `pose`, nearest-cell lookup.
double ScoreNearest(const LikelihoodField& field, const PointCloud2D& points, const Pose2& pose);
// Same with the field's bicubic interpolation.
double ScoreInterpolated(const LikelihoodField& field, const PointCloud2D& points, const Pose2& pose);

struct CorrelativeWindow {
  double linear = 0.15;       // m, half-width in x and y
  double angular = 0.1;       // rad, half-width
  double angular_step = 0.01; // rad
};

// Tries every cell-step translation and angular step in the window; returns the best score
// and writes its pose. Ties keep the candidate closest to `initial`.
double CorrelativeSearch(const LikelihoodField& field, const PointCloud2D& points, const Pose2& initial,
                         const CorrelativeWindow& window, Pose2* best);

struct RefineOptions {
  int max_iterations = 12;
  // Pull towards the initial guess, as sqrt of cost per m and per rad; keeps featureless
  // corridors from sliding along their axis.
  double translation_weight = 0.5;
  double rotation_weight = 0.5;
  double cauchy_scale = 0.15;  // residual 1 - f at which a point's weight halves
};

// Gauss-Newton from `initial` on sum(cauchy(1 - f(T p))) / N plus the pull towards `prior`;
// returns the final interpolated score. The prior should be the odometry prediction, not a
// grid-quantised search result, or the quantisation leaks into the estimate.
double RefinePose(const LikelihoodField& field, const PointCloud2D& points, const Pose2& initial, const Pose2& prior,
                  const RefineOptions& options, Pose2* refined);

// Branch-and-bound search over a large window using a precomputed max pyramid of the field.
class BranchAndBoundMatcher {
 public:
  // depth: pyramid levels; the coarsest block edge is 2^(depth-1) cells.
  BranchAndBoundMatcher(const LikelihoodField& field, int depth);
  // Returns true and the best pose if some pose in the window scores >= min_score.
  bool Match(const PointCloud2D& points, const Pose2& initial, double linear_window, double angular_window,
             double min_score, Pose2* best, double* score) const;
  size_t MemoryBytes() const { return pyramid_.MemoryBytes(); }
  const LikelihoodField& field() const { return field_; }

 private:
  const LikelihoodField& field_;
  MaxPyramid pyramid_;
};

}  // namespace slam
}  // namespace iana_slam_cpp
