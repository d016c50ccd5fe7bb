// Graph SLAM: a front end that tracks every scan against the current submap, a pose graph of
// key scans with loop closures found by branch-and-bound matching against finished submaps,
// and the final occupancy map from the optimised key scans.
#pragma once

#include <memory>
#include <vector>

#include "iana_slam_cpp/slam/likelihood_field.h"
#include "iana_slam_cpp/slam/occupancy_grid.h"
#include "iana_slam_cpp/slam/pose_graph.h"
#include "iana_slam_cpp/slam/slam_options.h"

namespace iana_slam_cpp {
namespace slam {

struct SlamStatistics {
  size_t scans = 0;
  size_t nodes = 0;
  size_t submaps = 0;
  size_t loop_searches = 0;
  size_t loop_closures = 0;
  size_t optimizations = 0;
  size_t odometry_only_scans = 0;  // too few points or a failed match
};

class SlamSystem {
 public:
  explicit SlamSystem(const SlamOptions& options);

  // Processes one scan taken at `time` [s] while odometry said the robot was at `odom`;
  // `laser_offset` is the sensor pose in the robot frame. Returns the robot pose in the map.
  Pose2 AddScan(double time, const RangeScan& scan, const Pose2& odom, const Pose2& laser_offset);

  // Runs the final optimisation (call once after the last scan of a log).
  void Finish();

  // Robot pose in the map of the i-th scan passed to AddScan, with the latest optimisation.
  Pose2 ScanPose(size_t i) const;
  size_t num_scans() const { return scans_.size(); }
  // map -> odom transform implied by the latest scan (identity before the first scan).
  Pose2 MapToOdom() const { return map_to_odom_; }

  // Occupancy map from every node at its optimised pose: returns as hits (the rays to them as misses),
  // then beams without a return as misses up to no_return_ray_length inside the occupied cells' bounds.
  OccupancyMap BuildMap() const;
  const SlamStatistics& statistics() const { return stats_; }
  size_t SubmapMemoryBytes() const;
  void Reset();

 private:
  struct Node {
    double time;
    Pose2 local;          // robot pose in the front end's (drifting) frame
    Pose2 laser_offset;   // sensor in robot frame
    PointCloud2D points;  // filtered returns, sensor frame
    std::vector<float> no_return;  // sensor-frame angles [rad] of the beams without a return
  };
  struct Submap {
    explicit Submap(const SlamOptions& o) : field(o.field_resolution, o.field_sigma) {}
    int anchor = -1;  // node whose frame the submap is attached to in the graph
    std::vector<int> nodes;
    LikelihoodField field;  // in the front end's frame
    bool finished = false;
    std::unique_ptr<BranchAndBoundMatcher> matcher;
  };
  struct ScanRecord {
    int node;     // the latest node at the time of the scan
    Pose2 delta;  // robot pose relative to that node
  };

  void AddNode(double time, const Pose2& local, const Pose2& laser_offset, PointCloud2D points,
               const PointCloud2D& all_points, std::vector<float> no_return);
  void SearchLoopClosures(int node_id);
  Pose2 GlobalOf(int node_id) const { return graph_.node(node_id); }

  SlamOptions options_;
  Eigen::Matrix3d odometry_information_;
  Eigen::Matrix3d loop_information_;
  PoseGraph graph_;
  std::vector<Node> nodes_;
  std::vector<std::unique_ptr<Submap>> submaps_;
  std::vector<ScanRecord> scans_;
  bool have_last_ = false;
  Pose2 last_odom_;
  Pose2 last_local_;
  double last_node_time_ = 0.0;
  int nodes_since_optimization_ = 0;
  int loops_since_optimization_ = 0;
  Pose2 map_to_odom_;
  SlamStatistics stats_;
};

}  // namespace slam
}  // namespace iana_slam_cpp
