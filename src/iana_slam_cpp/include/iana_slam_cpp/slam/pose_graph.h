// A 2D pose graph (nodes = robot poses, edges = measured relative poses) and its
// Levenberg-Marquardt optimiser with a sparse Cholesky solve and a Huber kernel on the edges
// that may be wrong (loop closures).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "iana_slam_cpp/slam/pose2.h"

namespace iana_slam_cpp {
namespace slam {

struct PoseGraphEdge {
  int from = 0;
  int to = 0;
  Pose2 measurement;            // pose of `to` in the frame of `from`
  Eigen::Matrix3d information;  // inverse covariance of (x [m], y [m], theta [rad])
  bool robust = false;          // Huber-weighted (loop closures may be outliers)
  bool active = true;           // false once rejected as an outlier
};

struct OptimizerOptions {
  int max_iterations = 20;
  double huber_delta = 1.0;      // sqrt(chi^2) beyond which a robust edge's weight decays
  double stop_relative_decrease = 1e-6;
  // After a solve, robust edges still violated by more than this many sigma are dropped and
  // the graph is solved again: Huber bounds an outlier's pull but does not remove it. 0 = off.
  double outlier_chi = 10.0;
};

struct OptimizerSummary {
  int iterations = 0;
  int rejected_edges = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
};

class PoseGraph {
 public:
  int AddNode(const Pose2& initial);
  void AddEdge(const PoseGraphEdge& edge);
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  const std::vector<PoseGraphEdge>& edges() const { return edges_; }
  const Pose2& node(int i) const { return nodes_[i]; }
  void SetNode(int i, const Pose2& p) { nodes_[i] = p; }
  void Clear();

  // Optimises all nodes; node 0 stays fixed (gauge).
  OptimizerSummary Optimize(const OptimizerOptions& options);
  int num_active_edges() const;
  // Total robustified cost of the current estimate.
  double Cost(const OptimizerOptions& options) const;
  // Mahalanobis distance sqrt(chi^2) of one edge at the current estimate.
  double EdgeError(const PoseGraphEdge& edge) const;

 private:
  OptimizerSummary Solve(const OptimizerOptions& options);

  std::vector<Pose2> nodes_;
  std::vector<PoseGraphEdge> edges_;
};

}  // namespace slam
}  // namespace iana_slam_cpp
