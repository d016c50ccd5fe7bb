#include "iana_slam_cpp/slam/slam_system.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace iana_slam_cpp {
namespace slam {

namespace {
Eigen::Matrix3d Information(double sigma_xy, double sigma_theta) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  m(0, 0) = m(1, 1) = 1.0 / (sigma_xy * sigma_xy);
  m(2, 2) = 1.0 / (sigma_theta * sigma_theta);
  return m;
}
}  // namespace

SlamSystem::SlamSystem(const SlamOptions& options)
    : options_(options),
      odometry_information_(Information(options.odometry_sigma_xy, options.odometry_sigma_theta)),
      loop_information_(Information(options.loop_sigma_xy, options.loop_sigma_theta)) {}

void SlamSystem::Reset() {
  graph_.Clear();
  nodes_.clear();
  submaps_.clear();
  scans_.clear();
  have_last_ = false;
  nodes_since_optimization_ = loops_since_optimization_ = 0;
  map_to_odom_ = Pose2();
  stats_ = SlamStatistics();
}

Pose2 SlamSystem::AddScan(double time, const RangeScan& scan, const Pose2& odom, const Pose2& laser_offset) {
  ++stats_.scans;
  const PointCloud2D all_points = ScanToPoints(scan, options_.filter);
  PointCloud2D points = VoxelFilter(all_points, options_.filter.voxel_size);
  Pose2 local;
  if (!have_last_) {
    local = Pose2();
  } else {
    local = last_local_ * Between(last_odom_, odom);
  }
  const bool can_match = static_cast<int>(points.size()) >= options_.min_points;
  if (have_last_ && !submaps_.empty()) {
    // Match against the oldest active submap: it holds the most scans.
    const Submap* target = nullptr;
    for (const auto& s : submaps_) {
      if (!s->finished) {
        target = s.get();
        break;
      }
    }
    if (can_match && target != nullptr) {
      const Pose2 sensor_guess = local * laser_offset;
      Pose2 coarse, fine;
      CorrelativeSearch(target->field, points, sensor_guess, options_.frontend_window, &coarse);
      RefinePose(target->field, points, coarse, sensor_guess, options_.refine, &fine);
      local = fine * laser_offset.Inverse();
    } else {
      ++stats_.odometry_only_scans;
    }
  }
  bool make_node = !have_last_ || nodes_.empty();
  if (!make_node && can_match) {
    const Pose2 since = Between(nodes_.back().local, local);
    make_node = std::hypot(since.x, since.y) >= options_.keyframe_distance ||
                std::abs(since.theta) >= options_.keyframe_angle || time - last_node_time_ >= options_.keyframe_interval;
  }
  have_last_ = true;
  last_odom_ = odom;
  last_local_ = local;
  if (make_node) {
    AddNode(time, local, laser_offset, std::move(points), all_points, NoReturnAngles(scan, options_.filter));
    last_node_time_ = time;
  }
  const int node = static_cast<int>(nodes_.size()) - 1;
  scans_.push_back(ScanRecord{node, Between(nodes_[node].local, local)});
  const Pose2 map_pose = GlobalOf(node) * scans_.back().delta;
  map_to_odom_ = map_pose * odom.Inverse();
  return map_pose;
}

void SlamSystem::AddNode(double time, const Pose2& local, const Pose2& laser_offset, PointCloud2D points,
                         const PointCloud2D& all_points, std::vector<float> no_return) {
  const int id = static_cast<int>(nodes_.size());
  Pose2 global = local;
  if (id > 0) global = GlobalOf(id - 1) * Between(nodes_[id - 1].local, local);
  graph_.AddNode(global);
  nodes_.push_back(Node{time, local, laser_offset, std::move(points), std::move(no_return)});
  ++stats_.nodes;
  if (id > 0) {
    PoseGraphEdge e;
    e.from = id - 1;
    e.to = id;
    e.measurement = Between(nodes_[id - 1].local, local);
    e.information = odometry_information_;
    graph_.AddEdge(e);
  }
  // Start a new submap every submap_nodes nodes; two are active at a time.
  int active = 0;
  for (const auto& s : submaps_) active += s->finished ? 0 : 1;
  if (submaps_.empty() || (active < 2 && submaps_.back()->nodes.size() >= static_cast<size_t>(options_.submap_nodes))) {
    auto s = std::make_unique<Submap>(options_);
    s->anchor = id;
    submaps_.push_back(std::move(s));
    ++stats_.submaps;
  }
  const PointCloud2D world = TransformPoints(all_points, local * laser_offset);
  for (auto& s : submaps_) {
    if (s->finished) continue;
    s->field.AddScan(world, options_.field_max_gap);
    s->nodes.push_back(id);
    if (s->anchor != id) {
      PoseGraphEdge e;
      e.from = s->anchor;
      e.to = id;
      e.measurement = Between(nodes_[s->anchor].local, local);
      e.information = odometry_information_;
      graph_.AddEdge(e);
    }
    if (s->nodes.size() >= 2 * static_cast<size_t>(options_.submap_nodes)) {
      s->finished = true;
      s->matcher = std::make_unique<BranchAndBoundMatcher>(s->field, options_.loop_bnb_depth);
    }
  }
  if (id % options_.loop_node_stride == 0) SearchLoopClosures(id);
  ++nodes_since_optimization_;
  if (loops_since_optimization_ > 0 && nodes_since_optimization_ >= options_.optimize_every_n_nodes) {
    graph_.Optimize(options_.optimizer);
    ++stats_.optimizations;
    nodes_since_optimization_ = 0;
    loops_since_optimization_ = 0;
  }
}

void SlamSystem::SearchLoopClosures(int node_id) {
  const Node& node = nodes_[node_id];
  if (static_cast<int>(node.points.size()) < options_.min_points) return;
  const Pose2 node_global = GlobalOf(node_id);
  // The search only has to land in the refinement's basin: a thinner cloud does.
  const PointCloud2D search_points = VoxelFilter(node.points, options_.loop_search_voxel_size);
  struct Candidate {
    const Submap* submap = nullptr;
    Pose2 guess;  // sensor pose in the submap's (front-end) frame
    bool found = false;
    Pose2 measurement;
  };
  std::vector<Candidate> candidates;
  for (const auto& s : submaps_) {
    if (!s->finished) continue;
    // Submap centre in the map: the mean of its nodes, carried by its anchor.
    const Pose2 anchor_global = GlobalOf(s->anchor);
    const Pose2& anchor_local = nodes_[s->anchor].local;
    double cx = 0.0, cy = 0.0;
    for (int n : s->nodes) {
      cx += nodes_[n].local.x;
      cy += nodes_[n].local.y;
    }
    cx /= s->nodes.size();
    cy /= s->nodes.size();
    const Eigen::Vector2d centre = anchor_global * (anchor_local.Inverse() * Eigen::Vector2d(cx, cy));
    if ((centre - node_global.Translation()).norm() > options_.loop_max_distance) continue;
    const Pose2 robot_in_submap = anchor_local * Between(anchor_global, node_global);
    Candidate c;
    c.submap = s.get();
    c.guess = robot_in_submap * node.laser_offset;
    candidates.push_back(c);
  }
  stats_.loop_searches += candidates.size();
  auto match = [&](size_t begin, size_t step) {
    RefineOptions refine = options_.refine;
    refine.translation_weight = refine.rotation_weight = 0.0;  // the search result is no prior
    for (size_t i = begin; i < candidates.size(); i += step) {
      Candidate& c = candidates[i];
      Pose2 found, refined;
      double score = 0.0;
      if (!c.submap->matcher->Match(search_points, c.guess, options_.loop_linear_window, options_.loop_angular_window,
                                    options_.loop_min_score, &found, &score)) {
        continue;
      }
      if (RefinePose(c.submap->field, node.points, found, found, refine, &refined) < options_.loop_min_score) continue;
      c.found = true;
      c.measurement = Between(nodes_[c.submap->anchor].local, refined * node.laser_offset.Inverse());
    }
  };
  // Candidates are independent (read-only submaps): split them over threads, then add the
  // edges in candidate order so the result does not depend on the thread count.
  const size_t threads = std::max<size_t>(1, std::min<size_t>(options_.loop_search_threads, candidates.size()));
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(match, t, threads);
  match(0, threads);
  for (auto& th : pool) th.join();
  for (const Candidate& c : candidates) {
    if (!c.found) continue;
    PoseGraphEdge e;
    e.from = c.submap->anchor;
    e.to = node_id;
    e.measurement = c.measurement;
    e.information = loop_information_;
    e.robust = true;
    graph_.AddEdge(e);
    ++stats_.loop_closures;
    ++loops_since_optimization_;
  }
}

void SlamSystem::Finish() {
  if (graph_.num_nodes() < 2) return;
  OptimizerOptions o = options_.optimizer;
  o.max_iterations = std::max(o.max_iterations, 50);
  graph_.Optimize(o);
  ++stats_.optimizations;
  nodes_since_optimization_ = loops_since_optimization_ = 0;
  if (!scans_.empty()) {
    // Keep map -> odom consistent with the final estimate of the last scan.
    const ScanRecord& r = scans_.back();
    const Pose2 map_pose = GlobalOf(r.node) * r.delta;
    map_to_odom_ = map_pose * last_odom_.Inverse();
  }
}

Pose2 SlamSystem::ScanPose(size_t i) const {
  const ScanRecord& r = scans_[i];
  return GlobalOf(r.node) * r.delta;
}

OccupancyMap SlamSystem::BuildMap() const {
  OccupancyGrid grid(options_.map);
  for (size_t i = 0; i < nodes_.size(); ++i) {
    grid.InsertScan(GlobalOf(static_cast<int>(i)) * nodes_[i].laser_offset, nodes_[i].points);
  }
  if (options_.no_return_ray_length > 0.0) {
    const std::vector<Eigen::Vector2d> hull = grid.OccupiedHull();
    // At least half a cell inside the hull: its edges run along the outermost walls' cells.
    const double margin = std::max(options_.no_return_hull_margin, 0.5 * options_.map.resolution);
    for (size_t i = 0; i < nodes_.size() && !hull.empty(); ++i) {
      const Pose2 sensor = GlobalOf(static_cast<int>(i)) * nodes_[i].laser_offset;
      for (const float angle : nodes_[i].no_return) {
        const double a = sensor.theta + angle;
        const double length = ClipToConvexPolygon(hull, sensor.Translation(), Eigen::Vector2d(std::cos(a), std::sin(a)),
                                                  options_.no_return_ray_length, margin);
        if (length < 0.0) break;  // the sensor stands outside the shrunk hull: none of its rays
        if (length > 0.0) grid.InsertFreeRay(sensor, angle, length);
      }
    }
  }
  return grid.ToMap();
}

size_t SlamSystem::SubmapMemoryBytes() const {
  size_t n = 0;
  for (const auto& s : submaps_) n += s->field.MemoryBytes() + (s->matcher ? s->matcher->MemoryBytes() : 0);
  return n;
}

}  // namespace slam
}  // namespace iana_slam_cpp
