#include "iana_slam_cpp/slam/pose_graph.h"

#include <cmath>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

namespace iana_slam_cpp {
namespace slam {

namespace {

// Residual of an edge: the measured pose of `to` compared with the estimated one, in the
// frame of the measurement (Grisetti et al. 2010, "A tutorial on graph-based SLAM", eq. 30).
Eigen::Vector3d Residual(const Pose2& a, const Pose2& b, const Pose2& z, Eigen::Matrix3d* A, Eigen::Matrix3d* B) {
  const double ca = std::cos(a.theta), sa = std::sin(a.theta);
  const double cz = std::cos(z.theta), sz = std::sin(z.theta);
  const double dx = b.x - a.x, dy = b.y - a.y;
  // Ri^T (tj - ti)
  const double lx = ca * dx + sa * dy, ly = -sa * dx + ca * dy;
  const double ex = lx - z.x, ey = ly - z.y;
  Eigen::Vector3d e(cz * ex + sz * ey, -sz * ex + cz * ey, NormalizeAngle(b.theta - a.theta - z.theta));
  if (A) {
    Eigen::Matrix2d RzT;
    RzT << cz, sz, -sz, cz;
    Eigen::Matrix2d RaT;
    RaT << ca, sa, -sa, ca;
    Eigen::Vector2d dRaT_dt(-sa * dx + ca * dy, -ca * dx - sa * dy);
    A->setZero();
    A->block<2, 2>(0, 0) = -RzT * RaT;
    A->block<2, 1>(0, 2) = RzT * dRaT_dt;
    (*A)(2, 2) = -1.0;
    B->setZero();
    B->block<2, 2>(0, 0) = RzT * RaT;
    (*B)(2, 2) = 1.0;
  }
  return e;
}

double RobustWeight(double chi, double delta) { return chi <= delta ? 1.0 : delta / chi; }

double RobustCost(double chi2, bool robust, double delta) {
  if (!robust) return chi2;
  const double chi = std::sqrt(chi2);
  return chi <= delta ? chi2 : 2.0 * delta * chi - delta * delta;
}

}  // namespace

int PoseGraph::AddNode(const Pose2& initial) {
  nodes_.push_back(initial);
  return static_cast<int>(nodes_.size()) - 1;
}

void PoseGraph::AddEdge(const PoseGraphEdge& edge) { edges_.push_back(edge); }

void PoseGraph::Clear() {
  nodes_.clear();
  edges_.clear();
}

double PoseGraph::EdgeError(const PoseGraphEdge& e) const {
  const Eigen::Vector3d r = Residual(nodes_[e.from], nodes_[e.to], e.measurement, nullptr, nullptr);
  return std::sqrt(std::max(0.0, r.dot(e.information * r)));
}

double PoseGraph::Cost(const OptimizerOptions& o) const {
  double cost = 0.0;
  for (const auto& e : edges_) {
    if (!e.active) continue;
    const Eigen::Vector3d r = Residual(nodes_[e.from], nodes_[e.to], e.measurement, nullptr, nullptr);
    cost += RobustCost(r.dot(e.information * r), e.robust, o.huber_delta);
  }
  return cost;
}

int PoseGraph::num_active_edges() const {
  int n = 0;
  for (const auto& e : edges_) n += e.active ? 1 : 0;
  return n;
}

OptimizerSummary PoseGraph::Optimize(const OptimizerOptions& o) {
  OptimizerSummary summary = Solve(o);
  if (o.outlier_chi <= 0.0) return summary;
  int rejected = 0;
  for (auto& e : edges_) {
    if (e.active && e.robust && EdgeError(e) > o.outlier_chi) {
      e.active = false;
      ++rejected;
    }
  }
  if (rejected > 0) {
    const double initial = summary.initial_cost;
    const int iterations = summary.iterations;
    summary = Solve(o);
    summary.initial_cost = initial;
    summary.iterations += iterations;
  }
  summary.rejected_edges = rejected;
  return summary;
}

OptimizerSummary PoseGraph::Solve(const OptimizerOptions& o) {
  OptimizerSummary summary;
  const int n = num_nodes();
  summary.initial_cost = summary.final_cost = Cost(o);
  if (n < 2 || edges_.empty()) return summary;
  // Node 0 is the gauge: its block is dropped, so variable index = 3 * (node - 1).
  const int dim = 3 * (n - 1);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool analyzed = false;
  double lambda = 1e-6;
  double cost = summary.initial_cost;
  std::vector<Eigen::Triplet<double>> triplets;
  for (int it = 0; it < o.max_iterations; ++it) {
    triplets.clear();
    triplets.reserve(edges_.size() * 36 + dim);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(dim);
    for (const auto& e : edges_) {
      if (!e.active) continue;
      Eigen::Matrix3d A, B;
      const Eigen::Vector3d r = Residual(nodes_[e.from], nodes_[e.to], e.measurement, &A, &B);
      double w = 1.0;
      if (e.robust) w = RobustWeight(std::sqrt(std::max(0.0, r.dot(e.information * r))), o.huber_delta);
      const Eigen::Matrix3d omega = w * e.information;
      const int ia = 3 * (e.from - 1), ib = 3 * (e.to - 1);
      const Eigen::Matrix3d Haa = A.transpose() * omega * A, Hab = A.transpose() * omega * B,
                            Hbb = B.transpose() * omega * B;
      if (e.from > 0) b.segment<3>(ia) += A.transpose() * omega * r;
      if (e.to > 0) b.segment<3>(ib) += B.transpose() * omega * r;
      for (int r0 = 0; r0 < 3; ++r0) {
        for (int c0 = 0; c0 < 3; ++c0) {
          if (e.from > 0) triplets.emplace_back(ia + r0, ia + c0, Haa(r0, c0));
          if (e.to > 0) triplets.emplace_back(ib + r0, ib + c0, Hbb(r0, c0));
          if (e.from > 0 && e.to > 0) {
            triplets.emplace_back(ia + r0, ib + c0, Hab(r0, c0));
            triplets.emplace_back(ib + c0, ia + r0, Hab(r0, c0));
          }
        }
      }
    }
    // Levenberg-Marquardt loop: raise the damping until the step lowers the cost.
    bool improved = false;
    for (int attempt = 0; attempt < 8 && !improved; ++attempt) {
      std::vector<Eigen::Triplet<double>> damped = triplets;
      for (int i = 0; i < dim; ++i) damped.emplace_back(i, i, lambda + 1e-9);
      Eigen::SparseMatrix<double> H(dim, dim);
      H.setFromTriplets(damped.begin(), damped.end());
      if (!analyzed) {
        solver.analyzePattern(H);
        analyzed = true;
      }
      solver.factorize(H);
      if (solver.info() != Eigen::Success) {
        lambda *= 10.0;
        continue;
      }
      const Eigen::VectorXd dx = -solver.solve(b);
      if (!dx.allFinite()) {
        lambda *= 10.0;
        continue;
      }
      const std::vector<Pose2> backup = nodes_;
      for (int i = 1; i < n; ++i) {
        Pose2& p = nodes_[i];
        p.x += dx(3 * (i - 1));
        p.y += dx(3 * (i - 1) + 1);
        p.theta = NormalizeAngle(p.theta + dx(3 * (i - 1) + 2));
      }
      const double new_cost = Cost(o);
      if (new_cost < cost) {
        improved = true;
        const double decrease = (cost - new_cost) / std::max(cost, 1e-12);
        cost = new_cost;
        lambda = std::max(lambda * 0.1, 1e-9);
        summary.iterations = it + 1;
        if (decrease < o.stop_relative_decrease) it = o.max_iterations;
      } else {
        nodes_ = backup;
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  summary.final_cost = cost;
  return summary;
}

}  // namespace slam
}  // namespace iana_slam_cpp
