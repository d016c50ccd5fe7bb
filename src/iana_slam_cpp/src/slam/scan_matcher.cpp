#include "iana_slam_cpp/slam/scan_matcher.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/Dense>

namespace iana_slam_cpp {
namespace slam {

namespace {

struct CellPoint {
  int x;
  int y;
};

// Points rotated by theta, translated by (tx, ty), as level-0 cell indices of the grid.
void ToCells(const Grid2D<uint8_t>& grid, const PointCloud2D& points, double tx, double ty, double theta,
             std::vector<CellPoint>* cells) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double inv_res = 1.0 / grid.resolution();
  cells->resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const double wx = tx + c * points[i].x() - s * points[i].y();
    const double wy = ty + s * points[i].x() + c * points[i].y();
    (*cells)[i].x = static_cast<int>(std::floor(wx * inv_res)) - grid.offset_x();
    (*cells)[i].y = static_cast<int>(std::floor(wy * inv_res)) - grid.offset_y();
  }
}

}  // namespace

double ScoreNearest(const LikelihoodField& field, const PointCloud2D& points, const Pose2& pose) {
  if (points.empty()) return 0.0;
  std::vector<CellPoint> cells;
  ToCells(field.grid(), points, pose.x, pose.y, pose.theta, &cells);
  long sum = 0;
  for (const auto& c : cells) sum += field.grid().Get(c.x, c.y);
  return sum / (255.0 * points.size());
}

double ScoreInterpolated(const LikelihoodField& field, const PointCloud2D& points, const Pose2& pose) {
  if (points.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector2d w = pose * Eigen::Vector2d(p.x(), p.y());
    sum += field.Value(w.x(), w.y());
  }
  return sum / points.size();
}

double CorrelativeSearch(const LikelihoodField& field, const PointCloud2D& points, const Pose2& initial,
                         const CorrelativeWindow& window, Pose2* best) {
  *best = initial;
  if (points.empty() || field.grid().empty()) return 0.0;
  const Grid2D<uint8_t>& grid = field.grid();
  const int n_lin = static_cast<int>(std::ceil(window.linear / grid.resolution()));
  const int n_ang = window.angular_step > 0.0 ? static_cast<int>(std::ceil(window.angular / window.angular_step)) : 0;
  std::vector<CellPoint> cells;
  long best_sum = -1;
  long best_dist = 0;
  for (int k = -n_ang; k <= n_ang; ++k) {
    const double theta = initial.theta + k * window.angular_step;
    ToCells(grid, points, initial.x, initial.y, theta, &cells);
    for (int dy = -n_lin; dy <= n_lin; ++dy) {
      for (int dx = -n_lin; dx <= n_lin; ++dx) {
        long sum = 0;
        for (const auto& c : cells) sum += grid.Get(c.x + dx, c.y + dy);
        const long dist = static_cast<long>(dx) * dx + static_cast<long>(dy) * dy + static_cast<long>(k) * k;
        if (sum > best_sum || (sum == best_sum && dist < best_dist)) {
          best_sum = sum;
          best_dist = dist;
          *best = Pose2(initial.x + dx * grid.resolution(), initial.y + dy * grid.resolution(), NormalizeAngle(theta));
        }
      }
    }
  }
  return best_sum / (255.0 * points.size());
}

namespace {

double RefineCost(const LikelihoodField& field, const PointCloud2D& points, const Pose2& pose, const Pose2& prior,
                  const RefineOptions& o, Eigen::Matrix3d* H, Eigen::Vector3d* g) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double inv_n = 1.0 / points.size();
  const double c2 = o.cauchy_scale * o.cauchy_scale, inv_c2 = 1.0 / c2;
  double cost = 0.0;
  if (H) H->setZero();
  if (g) g->setZero();
  for (const auto& p : points) {
    const double wx = pose.x + c * p.x() - s * p.y();
    const double wy = pose.y + s * p.x() + c * p.y();
    double gx, gy;
    const double f = field.ValueAndGradient(wx, wy, &gx, &gy);
    const double r = 1.0 - f;
    // Cauchy-weighted: points far from anything mapped (f near 0, r near 1) lie in the tails of
    // the kernels, at the edges of what the submap saw (range limit, occlusion shadows); in
    // plain least squares they dominate and drag the scan towards those edges.
    const double u = r * r * inv_c2;
    cost += c2 * std::log1p(u) * inv_n;
    if (H) {
      const double w = 1.0 / (1.0 + u);
      const double dth = gx * (-s * p.x() - c * p.y()) + gy * (c * p.x() - s * p.y());
      const Eigen::Vector3d J(-gx, -gy, -dth);
      *H += w * J * J.transpose() * inv_n;
      *g += w * J * r * inv_n;
    }
  }
  const double wt2 = o.translation_weight * o.translation_weight, wr2 = o.rotation_weight * o.rotation_weight;
  const double ex = pose.x - prior.x, ey = pose.y - prior.y, et = NormalizeAngle(pose.theta - prior.theta);
  cost += wt2 * (ex * ex + ey * ey) + wr2 * et * et;
  if (H) {
    (*H)(0, 0) += wt2;
    (*H)(1, 1) += wt2;
    (*H)(2, 2) += wr2;
    (*g)(0) += wt2 * ex;
    (*g)(1) += wt2 * ey;
    (*g)(2) += wr2 * et;
  }
  return cost;
}

}  // namespace

double RefinePose(const LikelihoodField& field, const PointCloud2D& points, const Pose2& initial, const Pose2& prior,
                  const RefineOptions& options, Pose2* refined) {
  *refined = initial;
  if (points.empty() || field.grid().empty()) return 0.0;
  Pose2 pose = initial;
  Eigen::Matrix3d H;
  Eigen::Vector3d g;
  double cost = RefineCost(field, points, pose, prior, options, &H, &g);
  double lambda = 1e-4;
  for (int it = 0; it < options.max_iterations; ++it) {
    Eigen::Matrix3d A = H;
    A.diagonal() *= (1.0 + lambda);
    const Eigen::Vector3d step = -A.ldlt().solve(g);
    if (!step.allFinite()) break;
    const Pose2 candidate(pose.x + step(0), pose.y + step(1), NormalizeAngle(pose.theta + step(2)));
    Eigen::Matrix3d Hc;
    Eigen::Vector3d gc;
    const double cost_c = RefineCost(field, points, candidate, prior, options, &Hc, &gc);
    if (cost_c < cost) {
      pose = candidate;
      cost = cost_c;
      H = Hc;
      g = gc;
      lambda = std::max(lambda * 0.3, 1e-6);
      if (step.head<2>().norm() < 1e-4 && std::abs(step(2)) < 1e-4) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e3) break;
    }
  }
  *refined = pose;
  return ScoreInterpolated(field, points, pose);
}

BranchAndBoundMatcher::BranchAndBoundMatcher(const LikelihoodField& field, int depth)
    : field_(field), pyramid_(field.grid(), depth) {}

namespace {

struct Candidate {
  int angle_index;
  int ox;
  int oy;
  long score;
};

}  // namespace

bool BranchAndBoundMatcher::Match(const PointCloud2D& points, const Pose2& initial, double linear_window,
                                  double angular_window, double min_score, Pose2* best, double* score) const {
  const Grid2D<uint8_t>& grid = field_.grid();
  if (points.empty() || grid.empty()) return false;
  const double res = grid.resolution();
  double r_max = 0.0;
  for (const auto& p : points) r_max = std::max(r_max, static_cast<double>(p.norm()));
  // The angular step that moves the farthest point by about one cell (Hess et al. 2016,
  // eq. 7); capped at 10 m so that a few far returns do not multiply the work.
  r_max = std::min(std::max(r_max, 1.0), 10.0);
  const double d_theta = std::acos(std::max(-1.0, 1.0 - res * res / (2.0 * r_max * r_max)));
  const int n_ang = static_cast<int>(std::ceil(angular_window / d_theta));
  const int n_lin = static_cast<int>(std::ceil(linear_window / res));
  const int top = pyramid_.levels() - 1;
  const int top_step = 1 << top;

  std::vector<std::vector<CellPoint>> rotated(2 * n_ang + 1);
  for (int k = -n_ang; k <= n_ang; ++k) {
    ToCells(grid, points, initial.x, initial.y, initial.theta + k * d_theta, &rotated[k + n_ang]);
  }
  auto score_at = [&](int level, const Candidate& c) {
    long sum = 0;
    for (const auto& p : rotated[c.angle_index]) sum += pyramid_.Get(level, p.x + c.ox, p.y + c.oy);
    return sum;
  };

  std::vector<Candidate> candidates;
  for (int a = 0; a <= 2 * n_ang; ++a) {
    for (int oy = -n_lin; oy <= n_lin; oy += top_step) {
      for (int ox = -n_lin; ox <= n_lin; ox += top_step) {
        Candidate c{a, ox, oy, 0};
        c.score = score_at(top, c);
        candidates.push_back(c);
      }
    }
  }
  auto by_score = [](const Candidate& l, const Candidate& r) { return l.score > r.score; };
  std::sort(candidates.begin(), candidates.end(), by_score);

  long best_sum = static_cast<long>(std::ceil(min_score * 255.0 * points.size())) - 1;
  bool found = false;
  Candidate best_c{0, 0, 0, 0};
  // Depth-first, best child first: the first leaves found are good, which prunes the rest.
  std::function<void(const std::vector<Candidate>&, int)> search = [&](const std::vector<Candidate>& list,
                                                                       int level) {
    for (const Candidate& c : list) {
      if (c.score <= best_sum) break;
      if (level == 0) {
        best_sum = c.score;
        best_c = c;
        found = true;
        continue;
      }
      const int half = 1 << (level - 1);
      std::vector<Candidate> children;
      children.reserve(4);
      for (int by = 0; by < 2; ++by) {
        for (int bx = 0; bx < 2; ++bx) {
          Candidate child{c.angle_index, c.ox + bx * half, c.oy + by * half, 0};
          if (child.ox > n_lin || child.oy > n_lin) continue;
          child.score = score_at(level - 1, child);
          children.push_back(child);
        }
      }
      std::sort(children.begin(), children.end(), by_score);
      search(children, level - 1);
    }
  };
  search(candidates, top);
  if (!found) return false;
  *best = Pose2(initial.x + best_c.ox * res, initial.y + best_c.oy * res,
                NormalizeAngle(initial.theta + (best_c.angle_index - n_ang) * d_theta));
  *score = best_sum / (255.0 * points.size());
  return true;
}

}  // namespace slam
}  // namespace iana_slam_cpp
