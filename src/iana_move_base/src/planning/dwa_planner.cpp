#include "iana_move_base/planning/dwa_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace iana_move_base {

namespace {

// [m] within this of the target the goal distance is measured straight.
constexpr double kStraightGoalRange = 0.4;
// [m] added to the goal distance of points with no way to the target inside the local costmap.
constexpr double kDisconnectedPenalty = 20.0;
// [rad] heading steps of the rest of an in-place turn, and [m per rad] its cost (nearer headings win ties).
constexpr double kSweepStep = 0.1;
constexpr double kSweepPenalty = 0.05;
// [m] the in-place turn direction stays latched until the robot has moved this far (dwa's oscillation_reset_dist),
// and turning in place the other way meanwhile costs this much score.
constexpr double kTurnLatchReset = 0.05;
constexpr double kTurnBackPenalty = 1000.0;

double Wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// Distance [m] from p to the polyline plan[first..last].
double DistanceToPolyline(const std::vector<Point2>& plan, size_t first, size_t last, double px, double py) {
  double best = std::numeric_limits<double>::infinity();
  if (first == last) return std::hypot(plan[first].x - px, plan[first].y - py);
  for (size_t i = first; i < last; ++i) {
    const double ax = plan[i].x, ay = plan[i].y, bx = plan[i + 1].x, by = plan[i + 1].y;
    const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
    double t = l2 > 0.0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0.0;
    t = std::max(0.0, std::min(1.0, t));
    best = std::min(best, std::hypot(ax + t * dx - px, ay + t * dy - py));
  }
  return best;
}

}  // namespace

const std::vector<float>& DwaPlanner::GoalDistanceField(const CostGrid& costmap, const Point2& target) {
  const GridGeometry& g = costmap.geometry;
  const float inf = std::numeric_limits<float>::infinity();
  field_.assign(g.Size(), inf);
  int tx, ty;
  if (!g.WorldToMap(target.x, target.y, &tx, &ty)) {
    // The target is the last plan point inside the window, so this only happens with a degenerate window.
    tx = std::max(0, std::min(g.width - 1, static_cast<int>(std::floor((target.x - g.origin_x) / g.resolution))));
    ty = std::max(0, std::min(g.height - 1, static_cast<int>(std::floor((target.y - g.origin_y) / g.resolution))));
  }
  const float res = static_cast<float>(g.resolution);
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const float len[8] = {1.f, 1.f, 1.f, 1.f, 1.41421356f, 1.41421356f, 1.41421356f, 1.41421356f};
  auto greater = [](const std::pair<float, int>& a, const std::pair<float, int>& b) { return a.first > b.first; };
  heap_.clear();
  const int t = g.Index(tx, ty);
  field_[t] = 0.f;
  heap_.push_back({0.f, t});
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), greater);
    const std::pair<float, int> top = heap_.back();
    heap_.pop_back();
    if (top.first > field_[top.second]) continue;
    const int x = top.second % g.width, y = top.second / g.width;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (!g.Contains(nx, ny)) continue;
      const int n = g.Index(nx, ny);
      const uint8_t c = costmap.cost[n];
      if (c == kLethal || c == kUnknown) continue;
      // No squeezing diagonally between two lethal cells.
      if (k >= 4 && (costmap.At(nx, y) == kLethal || costmap.At(x, ny) == kLethal)) continue;
      const float step = len[k] * res * (c == kInscribed ? kInscribedDetour : 1.f);
      const float d = top.first + step;
      if (d < field_[n]) {
        field_[n] = d;
        heap_.push_back({d, n});
        std::push_heap(heap_.begin(), heap_.end(), greater);
      }
    }
  }
  return field_;
}

double DwaPlanner::GoalDistance(const CostGrid& costmap, const Point2& target, double x, double y) const {
  const double straight = std::hypot(target.x - x, target.y - y);
  // Close to the target the straight distance is exact (the field is quantised to cells and its octile steps
  // overestimate by up to 8 %), which the last few centimetres of a goal approach need.
  if (straight < kStraightGoalRange) return straight;
  int mx, my;
  const float f = costmap.geometry.WorldToMap(x, y, &mx, &my) ? field_[costmap.geometry.Index(mx, my)]
                                                                 : std::numeric_limits<float>::infinity();
  // Cut off from the target in the local costmap (a person across the corridor, a forward point inside an
  // obstacle): the straight distance plus a penalty larger than any detour within the window, so that such
  // points rank below every connected one but still among themselves.
  if (!std::isfinite(f)) return straight + kDisconnectedPenalty;
  return std::max(straight, static_cast<double>(f));
}

bool DwaPlanner::FacesAnObstacle(const CostGrid& costmap, double fx, double fy) const {
  int mx, my;
  return !costmap.geometry.WorldToMap(fx, fy, &mx, &my) || costmap.At(mx, my) >= kInscribed;
}

bool DwaPlanner::SimulateFor(double duration, const CostGrid& costmap, const Pose2& pose, const Velocity& vel,
                             std::vector<Pose2>* traj, int* max_cost) const {
  const GridGeometry& g = costmap.geometry;
  const double T = duration;
  // Check often enough in both distance (sim_granularity) and heading (0.1 rad, dwa's angular granularity).
  const int steps = std::max(1, static_cast<int>(std::ceil(std::max(std::fabs(vel.v) * T / config_.sim_granularity,
                                                                    std::fabs(vel.w) * T / 0.1))));
  const double dt = T / steps;
  Pose2 p = pose;
  traj->clear();
  traj->push_back(p);
  *max_cost = 0;
  int mx, my;
  if (!g.WorldToMap(p.x, p.y, &mx, &my)) return false;
  // Starting inside the inscribed zone (someone stepped up to the robot) must not freeze it: then the arc
  // may cross inscribed cells, but never lethal ones, and it must end outside the zone. Turning in place is
  // always allowed (it cannot bring a round robot closer to anything). Without the end condition the robot
  // could creep, cycle after cycle, from the edge of the zone into contact.
  const bool escaping = costmap.At(mx, my) >= kInscribed;
  // Inside the zone the inscribed cells say nothing about which way is closer to what: a yield or escape arc
  // that crossed them could sweep the body through a wall beside or behind the robot (imvs_office door jambs,
  // backing off from a person with the jamb in the lidar's dead angle). So, escaping, no pose may come closer to
  // any obstacle cell within the inscribed radius than the start pose was.
  const double start_x = p.x, start_y = p.y;
  const double r_in = config_.robot_radius;
  const int reach = static_cast<int>(std::ceil(r_in / g.resolution));
  auto approaches = [&](const Pose2& q) {
    int qx, qy;
    g.WorldToMap(q.x, q.y, &qx, &qy);
    for (int cy = qy - reach; cy <= qy + reach; ++cy) {
      for (int cx = qx - reach; cx <= qx + reach; ++cx) {
        if (!g.Contains(cx, cy) || costmap.At(cx, cy) != kLethal) continue;
        double wx, wy;
        g.MapToWorld(cx, cy, &wx, &wy);
        const double d = std::hypot(wx - q.x, wy - q.y);
        if (d < r_in && d < std::hypot(wx - start_x, wy - start_y) - 1e-3) return true;
      }
    }
    return false;
  };
  const bool check_observed = vel.v < 0.0 && observed_ != nullptr && observed_->size() == g.Size();
  for (int i = 0; i < steps; ++i) {
    // Exact arc integration, so that long steps do not cut corners.
    if (std::fabs(vel.w) > 1e-9) {
      const double r = vel.v / vel.w, yaw1 = p.yaw + vel.w * dt;
      p.x += r * (std::sin(yaw1) - std::sin(p.yaw));
      p.y -= r * (std::cos(yaw1) - std::cos(p.yaw));
      p.yaw = yaw1;
    } else {
      p.x += vel.v * dt * std::cos(p.yaw);
      p.y += vel.v * dt * std::sin(p.yaw);
    }
    traj->push_back(p);
    if (!g.WorldToMap(p.x, p.y, &mx, &my)) return false;
    const uint8_t c = costmap.At(mx, my);
    if (c == kLethal || c == kUnknown || (c == kInscribed && !escaping)) return false;
    if (escaping && c == kInscribed && approaches(p)) return false;
    if (check_observed && !(*observed_)[g.Index(mx, my)]) return false;
    *max_cost = std::max(*max_cost, static_cast<int>(c));
  }
  if (escaping && std::fabs(vel.v) > 1e-6) {
    g.WorldToMap(p.x, p.y, &mx, &my);
    if (costmap.At(mx, my) >= kInscribed) return false;
  }
  return true;
}

double DwaPlanner::MoverGap(const std::vector<Pose2>& traj, bool* rejected) const {
  *rejected = false;
  double best = std::numeric_limits<double>::infinity();
  if (movers_.empty() || traj.empty()) return best;
  const double T = config_.sim_time;
  const double step = traj.size() > 1 ? T / (traj.size() - 1) : T;
  const Pose2& end = traj.back();
  for (const MovingObstacle& m : movers_) {
    const double reach = config_.robot_radius + m.radius;
    const double start_gap = std::hypot(m.x - traj[0].x, m.y - traj[0].y) - reach;
    // Already closer than the clearance (the person came up to the robot): only getting even closer is refused.
    const double limit = std::min(config_.mover_clearance, start_gap - 1e-3);
    for (size_t i = 0; i < traj.size(); ++i) {
      const double t = i * step;
      if (std::hypot(m.x + m.vx * t - traj[i].x, m.y + m.vy * t - traj[i].y) - reach < limit) {
        *rejected = true;
        return best;
      }
    }
  }
  return LaneGap(end);
}

double DwaPlanner::LaneGap(const Pose2& end) const {
  double best = std::numeric_limits<double>::infinity();
  for (const MovingObstacle& m : movers_) {
    const double reach = config_.robot_radius + m.radius;
    std::vector<Point2> lane = {{m.x, m.y}, {m.x + m.vx * config_.mover_horizon, m.y + m.vy * config_.mover_horizon}};
    best = std::min(best, DistanceToPolyline(lane, 0, 1, end.x, end.y) - reach);
  }
  return best;
}

double DwaPlanner::PredictedGap(const std::vector<Pose2>& traj, double duration, double horizon) const {
  double best = std::numeric_limits<double>::infinity();
  if (movers_.empty() || traj.empty()) return best;
  const double step = traj.size() > 1 ? duration / (traj.size() - 1) : duration;
  constexpr double kDt = 0.05;  // [s] 4.5 cm of a person at 0.9 m/s
  const int n = static_cast<int>(std::ceil(horizon / kDt));
  for (const MovingObstacle& m : movers_) {
    const double reach = config_.robot_radius + m.radius;
    for (int k = 0; k <= n; ++k) {
      const double t = std::min(horizon, k * kDt);
      const size_t i = std::min(traj.size() - 1, static_cast<size_t>(std::lround(t / step)));
      best = std::min(best, std::hypot(m.x + m.vx * t - traj[i].x, m.y + m.vy * t - traj[i].y) - reach);
    }
  }
  return best;
}

bool DwaPlanner::Yield(const CostGrid& costmap, const Pose2& pose, const Velocity& current, double gap_to_beat,
                       const Velocity& preferred, DwaResult* result) const {
  if (movers_.empty()) return false;
  const double horizon = config_.evade_horizon;
  const double stand_gap = PredictedGap({pose}, 0.0, horizon);
  if (stand_gap >= config_.mover_clearance) return false;  // nobody reaches the standing robot: waiting is safe
  // Target velocities the base reaches within half a second; each is simulated for the whole horizon at constant
  // velocity (the prediction of the movers is no better than that either).
  constexpr double kReach = 0.5;  // [s]
  auto clamp = [](double x, double lo, double hi) { return std::min(hi, std::max(lo, x)); };
  const double v_lo = clamp(current.v - config_.acc_lim_x * kReach, -config_.evade_vel_x, config_.max_vel_x);
  const double v_hi = clamp(current.v + config_.acc_lim_x * kReach, -config_.evade_vel_x, config_.max_vel_x);
  const double w_lo = clamp(current.w - config_.acc_lim_theta * kReach, -config_.max_vel_theta, config_.max_vel_theta);
  const double w_hi = clamp(current.w + config_.acc_lim_theta * kReach, -config_.max_vel_theta, config_.max_vel_theta);
  constexpr int kNv = 7, kNw = 11;
  // First keep mover_clearance over the horizon; among the motions that do, the gap (capped at mover_comfort: more
  // is all good enough) plus the end's gap to the movers' lanes (capped alike), as DWA's arc scoring measures it.
  // Without the lane, running ahead of a faster walker at max_vel_x keeps mover_comfort for the 3 s horizon, ties
  // with stepping out of his lane and wins the tie-break; he catches up after the horizon (imvs_office, session 5).
  // Then the least reversing and the motion closest to `preferred` (the best scored arc, or standing) win, by
  // centimetre-sized tie-breaks.
  const double comfort = config_.mover_comfort;
  auto tie_break = [this, &preferred](double v, double w) {
    return 0.1 * std::max(0.0, -v) + 0.02 * std::fabs(v - preferred.v) + 0.01 * std::fabs(w - preferred.w);
  };
  auto safety = [this, comfort](double gap, double lane) {
    if (gap < config_.mover_clearance) return gap - 2.0 * comfort - 1.0;  // below every motion that keeps clearance
    return std::min(gap, comfort) + std::min(lane, comfort);
  };
  // Standing (and the arc, `gap_to_beat`) fall short of the clearance here, so the lane does not count for them.
  double best_key = safety(std::max(stand_gap, gap_to_beat), LaneGap(pose)) + 0.01;
  bool found = false;
  std::vector<Pose2> traj;
  for (int iv = 0; iv < kNv; ++iv) {
    const double v = v_lo + (v_hi - v_lo) * iv / (kNv - 1);
    for (int iw = 0; iw <= kNw; ++iw) {
      const double w = iw == kNw ? 0.0 : w_lo + (w_hi - w_lo) * iw / (kNw - 1);
      if (std::fabs(v) < 1e-3 && std::fabs(w) < config_.min_in_place_vel_theta) continue;  // stalls the base
      int max_cost = 0;
      if (!SimulateFor(horizon, costmap, pose, {v, w}, &traj, &max_cost)) continue;
      const double k = safety(PredictedGap(traj, horizon, horizon), LaneGap(traj.back())) - tie_break(v, w);
      if (k > best_key) {
        best_key = k;
        found = true;
        result->cmd = {v, w};
        result->best_trajectory = traj;
      }
    }
  }
  if (!found) return false;
  result->ok = true;
  result->yielding = true;
  result->blocked_by_movers = true;
  result->error.clear();
  return true;
}

DwaResult DwaPlanner::ComputeVelocity(const CostGrid& costmap, const Pose2& pose, const Velocity& current,
                                      const std::vector<Point2>& plan, double goal_yaw) {
  DwaResult result;
  if (plan.empty()) {
    result.error = "empty plan";
    return result;
  }
  const Point2 goal = plan.back();
  const double dt = config_.control_period;
  if (turn_latch_ != 0 && std::hypot(pose.x - turn_latch_pose_.x, pose.y - turn_latch_pose_.y) > kTurnLatchReset) {
    turn_latch_ = 0;
  }
  const double goal_dist = std::hypot(goal.x - pose.x, goal.y - pose.y);
  if (goal_dist <= config_.xy_goal_tolerance) xy_reached_ = true;  // latched: no re-approach on drift

  if (xy_reached_ && Yield(costmap, pose, current, -std::numeric_limits<double>::infinity(), Velocity(), &result)) {
    xy_reached_ = false;  // pushed off the goal: approach it again once the person has passed
    return result;
  }
  if (xy_reached_) {
    result.ok = true;
    result.rotating_to_goal = true;
    if (std::fabs(current.v) > config_.stopped_vel_trans) {
      result.cmd.v = std::max(0.0, std::fabs(current.v) - config_.acc_lim_x * dt);  // brake first
      return result;
    }
    const double err = Wrap(goal_yaw - pose.yaw);
    if (std::fabs(err) <= config_.yaw_goal_tolerance) {
      // Brake the turn first and judge the yaw where the robot has stopped (it turns back if it overshot).
      if (std::fabs(current.w) <= config_.stopped_vel_rot) result.goal_reached = true;
      return result;
    }
    // Fastest turn that can still stop at the goal yaw: w = sqrt(2 a |err|), not overshooting in one period.
    double w = std::sqrt(2.0 * config_.acc_lim_theta * std::fabs(err));
    w = std::min(w, std::fabs(err) / dt);  // no overshoot within one control period
    w = std::min(w, config_.max_vel_theta);
    const double reachable = (current.w * err > 0.0 ? std::fabs(current.w) : 0.0) + config_.acc_lim_theta * dt;
    w = std::min(w, std::max(reachable, config_.min_in_place_vel_theta));
    w = std::max(w, config_.min_in_place_vel_theta);
    result.cmd.w = err > 0 ? w : -w;
    return result;
  }

  // The part of the plan the local planner works on: from the closest point to the first point that
  // leaves the local costmap.
  size_t closest = 0;
  double closest_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < plan.size(); ++i) {
    const double d = std::hypot(plan[i].x - pose.x, plan[i].y - pose.y);
    if (d < closest_d) {
      closest_d = d;
      closest = i;
    }
  }
  size_t local_goal = closest;
  const double margin = 2.0 * costmap.geometry.resolution;
  for (size_t i = closest; i < plan.size(); ++i) {
    int mx, my;
    GridGeometry inner = costmap.geometry;
    inner.origin_x += margin;
    inner.origin_y += margin;
    inner.width -= 4;
    inner.height -= 4;
    if (!inner.WorldToMap(plan[i].x, plan[i].y, &mx, &my)) break;
    local_goal = i;
  }
  const Point2 lg = plan[local_goal];
  const bool goal_is_local = local_goal + 1 == plan.size();
  // The goal distance is measured around obstacles. A straight-line distance to a local goal behind an
  // obstacle corner rewards facing the corner: next to a box the robot then turned towards it, found every
  // forward arc blocked, turned away, and back again, for ever (test_room_obstacles, seen in the benchmark).
  GoalDistanceField(costmap, lg);

  // Both window ends are clamped into the limits: measured odometry faster than max_vel_x (a push, a slope,
  // encoder noise) would otherwise put the lower end above the upper one and sample speeds above the limit.
  auto clamp = [](double x, double lo, double hi) { return std::min(hi, std::max(lo, x)); };
  const double v_lo = clamp(current.v - config_.acc_lim_x * dt, config_.min_vel_x, config_.max_vel_x);
  const double v_hi = clamp(current.v + config_.acc_lim_x * dt, config_.min_vel_x, config_.max_vel_x);
  const double w_lo = clamp(current.w - config_.acc_lim_theta * dt, -config_.max_vel_theta, config_.max_vel_theta);
  const double w_hi = clamp(current.w + config_.acc_lim_theta * dt, -config_.max_vel_theta, config_.max_vel_theta);
  const int nv = std::max(1, config_.vx_samples), nw = std::max(1, config_.vth_samples);
  double best_score = std::numeric_limits<double>::infinity();
  int blocked_by_movers = 0;
  std::vector<Pose2> traj;
  for (int iv = 0; iv < nv; ++iv) {
    const double v = nv == 1 ? v_hi : v_lo + (v_hi - v_lo) * iv / (nv - 1);
    for (int iw = 0; iw <= nw; ++iw) {
      // The extra sample iw == nw is w = 0: driving straight must always be a candidate.
      double w = iw == nw ? 0.0 : (nw == 1 ? w_hi : w_lo + (w_hi - w_lo) * iw / (nw - 1));
      if (iw == nw && (w_lo > 0.0 || w_hi < 0.0)) continue;
      if (std::fabs(v) < 1e-3) {
        if (std::fabs(w) < 1e-3) continue;  // standing still makes no progress
        // An in-place turn slower than min_in_place_vel_theta stalls the Kobuki, and from standstill the window
        // holds only slower ones: turning would then never start, and a robot facing a wall would be stuck.
        // So the turn is commanded at the minimum speed the base can turn at.
        if (std::fabs(w) < config_.min_in_place_vel_theta) w = std::copysign(config_.min_in_place_vel_theta, w);
      }
      ++result.evaluated;
      int max_cost = 0;
      if (!Simulate(costmap, pose, {v, w}, &traj, &max_cost)) continue;
      bool mover_hit = false;
      const double mover_gap = MoverGap(traj, &mover_hit);
      if (mover_hit) {
        ++blocked_by_movers;
        continue;
      }
      ++result.collision_free;
      const Pose2& end = traj.back();
      const double d_path = DistanceToPolyline(plan, closest, local_goal, end.x, end.y);
      // Scoring the goal distance a little ahead of the robot rewards facing the path; near the final goal
      // it would reward overshooting, so there the end point itself is used. A forward point in the
      // inscribed zone of an obstacle pays the detour factor for its depth there, so facing a corner is not
      // rewarded, while facing a wall's end nearer the goal still is.
      double fx = end.x, fy = end.y;
      if (!(goal_is_local && std::hypot(lg.x - end.x, lg.y - end.y) < config_.forward_point_distance)) {
        fx += config_.forward_point_distance * std::cos(end.yaw);
        fy += config_.forward_point_distance * std::sin(end.yaw);
      }
      double d_goal = GoalDistance(costmap, lg, fx, fy);
      if (std::fabs(v) < 1e-3 && std::fabs(w) > 1e-3 && FacesAnObstacle(costmap, fx, fy)) {
        // An in-place turn whose forward point is still in an obstacle's inscribed zone (the robot starts facing
        // the side of a box) is judged by where it is going: the best forward point on the rest of its half turn.
        // Otherwise the first 0.6 rad of the turn towards the plan, deeper along the box, looked worse than a turn
        // the other way, and the robot crept along the box's other side into its far corner (test_room_obstacles,
        // start yaw 0.82).
        const double dir = w > 0.0 ? 1.0 : -1.0;
        const double turned = std::fabs(Wrap(end.yaw - pose.yaw));
        for (double extra = kSweepStep; turned + extra <= M_PI + 1e-9; extra += kSweepStep) {
          const double yaw = end.yaw + dir * extra;
          const double sx = end.x + config_.forward_point_distance * std::cos(yaw);
          const double sy = end.y + config_.forward_point_distance * std::sin(yaw);
          d_goal = std::min(d_goal, GoalDistance(costmap, lg, sx, sy) + kSweepPenalty * extra);
        }
      }
      // Turning back the way the robot has just turned in place, without having moved since, is the oscillation
      // of a robot between two headings whose forward points each look better from the other one (ROS
      // dwa_local_planner's oscillation costs do the same): only if nothing else is left.
      const bool turns_back = std::fabs(v) < 1e-3 && turn_latch_ != 0 && (w > 0.0 ? 1 : -1) != turn_latch_;
      const double score = config_.path_distance_bias * d_path + config_.goal_distance_bias * d_goal +
                           config_.occdist_scale * max_cost +
                           config_.mover_scale * std::max(0.0, config_.mover_comfort - mover_gap) +
                           (turns_back ? kTurnBackPenalty : 0.0);
      if (score < best_score) {
        best_score = score;
        result.cmd = {v, w};
        result.best_trajectory = traj;
      }
    }
  }
  if (!std::isfinite(best_score)) {
    // Also when the costmap alone blocks every arc: a person's own echoes can (thinner inflation, a robot still
    // moving: imvs_office with the thesis' configuration, walked into while stopped "for an obstacle ahead").
    const double no_gap = -std::numeric_limits<double>::infinity();
    if (Yield(costmap, pose, current, no_gap, Velocity(), &result)) {
      return result;
    }
    result.blocked_by_movers = blocked_by_movers > 0;
    result.error = result.blocked_by_movers ? "every free trajectory meets a moving obstacle (waiting)"
                                            : "no collision-free trajectory (obstacle ahead)";
    result.cmd = {};
    return result;
  }
  // The best arc clears the movers within sim_time, but standing at its end someone may still walk into the
  // robot (a slow arc in a lane, a person catching up from behind): then yield if that keeps a larger gap.
  if (!movers_.empty()) {
    const double arc_gap = PredictedGap(result.best_trajectory, config_.sim_time, config_.evade_horizon);
    if (arc_gap < config_.mover_clearance) {
      DwaResult yielding = result;
      if (Yield(costmap, pose, current, arc_gap, result.cmd, &yielding)) return yielding;
    }
  }
  if (std::fabs(result.cmd.v) < 1e-3 && std::fabs(result.cmd.w) > 1e-3) {
    if (turn_latch_ == 0) turn_latch_pose_ = pose;
    turn_latch_ = result.cmd.w > 0.0 ? 1 : -1;
  }
  result.ok = true;
  return result;
}

}  // namespace iana_move_base
