// slam_node: wraps the SLAM core for ROS. Scans (with odom -> base TF) are queued for a
// worker thread that runs matching and optimisation; a timer publishes map -> odom at a fixed
// rate from the latest estimate, so TF never waits for the matcher.
#include <ros/ros.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <time.h>

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <iana_msgs/PoseGraphNodes.h>
#include <iana_msgs/Relocalize.h>
#include <map_msgs/SaveMap.h>
#include <nav_msgs/MapMetaData.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include "iana_slam_cpp/slam/localizer.h"
#include "iana_slam_cpp/slam/map_io.h"
#include "iana_slam_cpp/slam/slam_system.h"
#include "iana_slam_cpp/slam/time_jump.h"
#include "msg_conversion.h"

namespace iana_slam_cpp {

namespace conv = ros_conversion;

struct NodeConfig {
  std::string mode = "mapping";  // mapping | localization
  std::string map_file;          // YAML to load in localization mode
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_footprint";
  std::string map_save_prefix;
  double tf_publish_rate = 30.0;       // Hz
  double transform_tolerance = 0.1;    // s
  double map_update_interval = 2.0;    // s
  double tf_wait_timeout = 0.1;        // s
  double tf_max_lag = 0.2;             // s
  double time_jump_tolerance = 1.0;    // s
  int max_queued_scans = 3;
};

// A length parameter (m, finite, >= 0); anything else keeps *value (the default) with a logged error.
void ReadLength(const ros::NodeHandle& p, const std::string& name, double* value) {
  double read = *value;
  p.param(name, read, read);
  if (read >= 0.0 && std::isfinite(read)) {
    *value = read;
  } else {
    ROS_ERROR("slam_node: %s %g is not a length >= 0 m; using the default %g m", name.c_str(), read, *value);
  }
}

struct QueuedScan {
  ros::Time stamp;
  slam::RangeScan scan;
  slam::Pose2 odom;
  slam::Pose2 laser_offset;
};

class SlamNode {
 public:
  SlamNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh), tf_listener_(tf_buffer_) {
    ReadParameters(pnh);
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
    metadata_pub_ = nh_.advertise<nav_msgs::MapMetaData>("map_metadata", 1, true);
    pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("slam/pose", 10);
    // Latched: the door-sign mapper anchors labels to nodes and may start after SLAM.
    graph_nodes_pub_ = nh_.advertise<iana_msgs::PoseGraphNodes>("slam/graph_nodes", 1, true);
    if (config_.mode == "localization") {
      slam::OccupancyMap map;
      std::string error;
      if (config_.map_file.empty() || !slam::LoadMap(config_.map_file, &map, &error)) {
        ROS_ERROR("slam_node: localization mode needs a loadable ~map_file (%s); falling back to mapping",
                  config_.map_file.empty() ? "parameter is empty" : error.c_str());
        config_.mode = "mapping";
      } else {
        localizer_ = std::make_unique<slam::Localizer>(slam_options_, localizer_options_, map);
        PublishMap(map, ros::Time::now());
        ROS_INFO("slam_node: localization on %s (%d x %d cells)", config_.map_file.c_str(), map.width, map.height);
      }
    }
    if (config_.mode != "localization") {
      config_.mode = "mapping";
      mapper_ = std::make_unique<slam::SlamSystem>(slam_options_);
    }
    scan_sub_ = nh_.subscribe("scan", 5, &SlamNode::HandleScan, this);
    save_srv_ = nh_.advertiseService("slam/save_map", &SlamNode::HandleSaveMap, this);
    reset_srv_ = nh_.advertiseService("slam/reset", &SlamNode::HandleReset, this);
    relocalize_srv_ = nh_.advertiseService("slam/relocalize", &SlamNode::HandleRelocalize, this);
    tf_timer_ = nh_.createTimer(ros::Duration(1.0 / config_.tf_publish_rate), &SlamNode::PublishTf, this);
    worker_ = std::thread(&SlamNode::WorkerLoop, this);
  }

  ~SlamNode() {
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      stop_ = true;
    }
    queue_cv_.notify_all();
    if (worker_.joinable()) worker_.join();
    if (processed_scans_ > 0) {
      ROS_INFO("slam_node: processed %zu scans, mean %.2f ms per scan (%.2f ms CPU of the worker thread)",
               processed_scans_, 1e3 * processing_seconds_ / processed_scans_,
               1e3 * processing_cpu_seconds_ / processed_scans_);
    }
  }

 private:
  void ReadParameters(ros::NodeHandle& p) {
    p.param("mode", config_.mode, config_.mode);
    p.param("map_file", config_.map_file, config_.map_file);
    p.param("map_frame", config_.map_frame, config_.map_frame);
    p.param("odom_frame", config_.odom_frame, config_.odom_frame);
    p.param("base_frame", config_.base_frame, config_.base_frame);
    const char* home = std::getenv("ROS_HOME");
    const std::string default_prefix =
        (home ? std::string(home) : std::string(std::getenv("HOME") ? std::getenv("HOME") : ".") + "/.ros") + "/iana_map";
    p.param("map_save_prefix", config_.map_save_prefix, default_prefix);
    p.param("tf_publish_rate", config_.tf_publish_rate, config_.tf_publish_rate);
    p.param("transform_tolerance", config_.transform_tolerance, config_.transform_tolerance);
    p.param("map_update_interval", config_.map_update_interval, config_.map_update_interval);
    p.param("tf_wait_timeout", config_.tf_wait_timeout, config_.tf_wait_timeout);
    p.param("tf_max_lag", config_.tf_max_lag, config_.tf_max_lag);
    p.param("time_jump_tolerance", config_.time_jump_tolerance, config_.time_jump_tolerance);
    p.param("max_queued_scans", config_.max_queued_scans, config_.max_queued_scans);
    if (!(config_.tf_publish_rate > 0.0)) config_.tf_publish_rate = 30.0;
    time_jump_ = slam::TimeJumpDetector(config_.time_jump_tolerance);
    auto& o = slam_options_;
    p.param("min_range", o.filter.min_range, o.filter.min_range);
    p.param("max_range", o.filter.max_range, o.filter.max_range);
    p.param("voxel_size", o.filter.voxel_size, o.filter.voxel_size);
    p.param("resolution", o.field_resolution, o.field_resolution);
    o.map.resolution = o.field_resolution;
    // Checked on their own (the other rendering options are the defaults here), so the error names them.
    slam::OccupancyGridOptions rendering;
    p.param("map_hit_probability", rendering.hit_probability, o.map.hit_probability);
    p.param("map_miss_probability", rendering.miss_probability, o.map.miss_probability);
    std::string invalid;
    if (slam::ValidOccupancyGridOptions(rendering, &invalid)) {
      o.map.hit_probability = rendering.hit_probability;
      o.map.miss_probability = rendering.miss_probability;
    } else {
      ROS_ERROR("slam_node: map_hit_probability %g / map_miss_probability %g: %s; using the defaults %g / %g",
                rendering.hit_probability, rendering.miss_probability, invalid.c_str(), o.map.hit_probability,
                o.map.miss_probability);
    }
    ReadLength(p, "no_return_ray_length", &o.no_return_ray_length);
    ReadLength(p, "no_return_hull_margin", &o.no_return_hull_margin);
    p.param("keyframe_distance", o.keyframe_distance, o.keyframe_distance);
    p.param("keyframe_angle", o.keyframe_angle, o.keyframe_angle);
    p.param("submap_nodes", o.submap_nodes, o.submap_nodes);
    p.param("loop_max_distance", o.loop_max_distance, o.loop_max_distance);
    p.param("loop_linear_window", o.loop_linear_window, o.loop_linear_window);
    p.param("loop_angular_window", o.loop_angular_window, o.loop_angular_window);
    p.param("loop_min_score", o.loop_min_score, o.loop_min_score);
    p.param("relocalize_linear_window", localizer_options_.relocalize_linear_window,
            localizer_options_.relocalize_linear_window);
    p.param("relocalize_angular_window", localizer_options_.relocalize_angular_window,
            localizer_options_.relocalize_angular_window);
    p.param("relocalize_min_score", localizer_options_.relocalize_min_score, localizer_options_.relocalize_min_score);
    p.param("tracking_min_score", localizer_options_.tracking_min_score, localizer_options_.tracking_min_score);
  }

  // Runs in a spinner thread: converts and queues; never matches.
  void HandleScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    if (msg->ranges.empty() || !(std::abs(msg->angle_increment) > 0.0) || msg->header.frame_id.empty()) {
      ROS_WARN_THROTTLE(5.0, "slam_node: ignoring malformed scan (%zu ranges, increment %g, frame '%s')",
                        msg->ranges.size(), msg->angle_increment, msg->header.frame_id.c_str());
      return;
    }
    const ros::Time stamp = msg->header.stamp;
    const double jump = time_jump_.Update(stamp.toSec());
    if (jump > 0.0) {
      ROS_WARN("slam_node: time jumped back by %.2f s (bag loop?); resetting", jump);
      tf_buffer_.clear();
      RequestReset();
      return;
    }
    geometry_msgs::TransformStamped odom_base, odom_laser;
    std::string error;
    ros::Time lookup_time = stamp;
    if (!tf_buffer_.canTransform(config_.odom_frame, config_.base_frame, stamp, ros::Duration(config_.tf_wait_timeout),
                                 &error)) {
      // Odometry that lags the scan a little (bags, slow drivers): use its latest pose if it is
      // recent enough, rather than dropping the scan.
      try {
        const ros::Time latest = tf_buffer_.lookupTransform(config_.odom_frame, config_.base_frame, ros::Time(0)).header.stamp;
        if (std::abs((latest - stamp).toSec()) <= config_.tf_max_lag) lookup_time = latest;
      } catch (const tf2::TransformException&) {
      }
      if (lookup_time == stamp) {
        ROS_WARN_THROTTLE(5.0, "slam_node: waiting for TF %s -> %s at %.3f: %s", config_.odom_frame.c_str(),
                          config_.base_frame.c_str(), stamp.toSec(), error.c_str());
        return;
      }
    }
    try {
      odom_base = tf_buffer_.lookupTransform(config_.odom_frame, config_.base_frame, lookup_time);
      odom_laser = tf_buffer_.lookupTransform(config_.odom_frame, msg->header.frame_id, lookup_time);
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(5.0, "slam_node: TF lookup of %s failed: %s", msg->header.frame_id.c_str(), e.what());
      return;
    }
    bool upside_down = false;
    const slam::Pose2 odom = conv::ToPose2(odom_base.transform);
    const slam::Pose2 laser = conv::ToPose2(odom_laser.transform, &upside_down);
    QueuedScan q{stamp, conv::ToRangeScan(*msg, upside_down), odom, slam::Between(odom, laser)};
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      queue_.push_back(std::move(q));
      while (static_cast<int>(queue_.size()) > config_.max_queued_scans) {
        queue_.pop_front();
        ++dropped_scans_;
        ROS_WARN_THROTTLE(10.0, "slam_node: matcher behind, dropped %zu scans so far", dropped_scans_);
      }
    }
    queue_cv_.notify_one();
  }

  void RequestReset() {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    queue_.clear();
    reset_requested_ = true;
    queue_cv_.notify_one();
  }

  void WorkerLoop() {
    ros::WallTime last_map = ros::WallTime(0);
    while (true) {
      QueuedScan q;
      bool reset = false;
      {
        std::unique_lock<std::mutex> lock(queue_mutex_);
        queue_cv_.wait(lock, [this] { return stop_ || reset_requested_ || !queue_.empty(); });
        if (stop_) return;
        if (reset_requested_) {
          reset = true;
          reset_requested_ = false;
        } else {
          q = std::move(queue_.front());
          queue_.pop_front();
        }
      }
      if (reset) {
        DoReset();
        continue;
      }
      const bool optimised = Process(q);
      const bool map_due = mapper_ && (ros::WallTime::now() - last_map).toSec() >= config_.map_update_interval;
      if (map_due) {
        last_map = ros::WallTime::now();
        PublishMap(mapper_->BuildMap(), q.stamp);
      }
      // After each optimisation (nodes moved), else with the map when nodes were added: O(nodes) each
      // time, like the map, never per scan.
      if (mapper_ && (optimised || (map_due && published_nodes_ != node_scans_.size()))) PublishGraphNodes(q.stamp);
    }
  }

  void DoReset() {
    if (mapper_) {
      mapper_->Reset();
      node_scans_.clear();
      node_stamps_.clear();
      optimizations_seen_ = 0;
      PublishGraphNodes(ros::Time::now());  // empty: old nodes are gone, ids start again at 0
      std::lock_guard<std::mutex> lock(state_mutex_);
      map_to_odom_ = slam::Pose2();
      have_estimate_ = false;
    } else if (localizer_) {
      localizer_->SetPose(slam::Pose2());
    }
    ROS_INFO("slam_node: reset (%s mode)", config_.mode.c_str());
  }

  static double ThreadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  }

  // Returns true when the pose graph was optimised by this scan.
  bool Process(const QueuedScan& q) {
    const ros::WallTime started = ros::WallTime::now();
    const double cpu_started = ThreadCpuSeconds();
    bool optimised = false;
    slam::Pose2 pose, map_to_odom;
    double score = 1.0;
    if (mapper_) {
      pose = mapper_->AddScan(q.stamp.toSec(), q.scan, q.odom, q.laser_offset);
      map_to_odom = mapper_->MapToOdom();
      // A scan that became a node sits at the node itself (zero offset), so ScanPose of that scan is
      // the node's optimised pose: the graph's nodes are read through the core's public interface.
      if (mapper_->statistics().nodes > node_scans_.size()) {
        node_scans_.push_back(mapper_->num_scans() - 1);
        node_stamps_.push_back(q.stamp);
      }
      if (mapper_->statistics().optimizations != optimizations_seen_) {
        optimizations_seen_ = mapper_->statistics().optimizations;
        optimised = true;
      }
    } else {
      if (pending_relocalize_.exchange(false)) {
        std::lock_guard<std::mutex> lock(state_mutex_);
        localizer_->RequestRelocalization(relocalize_guess_);
      }
      const slam::LocalizationResult r = localizer_->Track(q.scan, q.odom, q.laser_offset);
      if (r.relocalize_failed) ROS_WARN("slam_node: relocalization found no match; using the guess as is");
      if (r.relocalized) ROS_INFO("slam_node: relocalized at (%.2f, %.2f, %.2f)", r.pose.x, r.pose.y, r.pose.theta);
      if (!r.matched) ROS_WARN_THROTTLE(5.0, "slam_node: scan does not fit the map (score %.2f); odometry only", r.score);
      pose = r.pose;
      score = r.matched ? r.score : 0.0;
      map_to_odom = localizer_->MapToOdom();
    }
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      map_to_odom_ = map_to_odom;
      have_estimate_ = true;
      last_pose_ = pose;
    }
    geometry_msgs::PoseWithCovarianceStamped msg;
    msg.header.stamp = q.stamp;
    msg.header.frame_id = config_.map_frame;
    msg.pose.pose = conv::ToPoseMsg(pose);
    // Spread grows as the match gets worse: 2 cm / 1 deg for a perfect fit.
    const double s = 1.0 / std::max(score, 0.05);
    msg.pose.covariance[0] = msg.pose.covariance[7] = std::pow(0.02 * s, 2);
    msg.pose.covariance[35] = std::pow(0.0175 * s, 2);
    msg.pose.covariance[14] = msg.pose.covariance[21] = msg.pose.covariance[28] = 1e6;  // not estimated
    pose_pub_.publish(msg);
    // Cost of matching + graph work per scan, reported for the benchmark (not a control input).
    // Wall time includes waiting for a core on a loaded machine; the worker's CPU time does not
    // (the second loop-search thread is not in it).
    processed_scans_ += 1;
    processing_seconds_ += (ros::WallTime::now() - started).toSec();
    processing_cpu_seconds_ += ThreadCpuSeconds() - cpu_started;
    ROS_INFO_THROTTLE(30.0, "slam_node: %zu scans, mean %.2f ms per scan (%.2f ms CPU), %zu dropped", processed_scans_,
                      1e3 * processing_seconds_ / processed_scans_, 1e3 * processing_cpu_seconds_ / processed_scans_,
                      dropped_scans_);
    return optimised;
  }

  void PublishGraphNodes(const ros::Time& stamp) {
    iana_msgs::PoseGraphNodes msg;
    msg.header.stamp = stamp;
    msg.header.frame_id = config_.map_frame;
    msg.ids.reserve(node_scans_.size());
    msg.stamps = node_stamps_;
    msg.poses.reserve(node_scans_.size());
    for (size_t i = 0; i < node_scans_.size(); ++i) {
      msg.ids.push_back(static_cast<uint32_t>(i));
      msg.poses.push_back(conv::ToPoseMsg(mapper_->ScanPose(node_scans_[i])));
    }
    graph_nodes_pub_.publish(msg);
    published_nodes_ = node_scans_.size();
  }

  void PublishMap(const slam::OccupancyMap& map, const ros::Time& stamp) {
    if (map.width == 0) return;
    nav_msgs::OccupancyGrid msg;
    msg.header.stamp = stamp;
    msg.header.frame_id = config_.map_frame;
    conv::ToOccupancyGridMsg(map, &msg);
    msg.info.map_load_time = stamp;
    map_pub_.publish(msg);
    metadata_pub_.publish(msg.info);
    std::lock_guard<std::mutex> lock(map_mutex_);
    last_map_ = map;
  }

  void PublishTf(const ros::TimerEvent&) {
    geometry_msgs::TransformStamped t;
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      t.transform = conv::ToTransformMsg(map_to_odom_);
    }
    // Stamped into the future like gmapping/amcl so consumers can use it for the latest data.
    t.header.stamp = ros::Time::now() + ros::Duration(config_.transform_tolerance);
    // Simulated time can stand still between timer ticks; tf2 rejects a repeated stamp.
    if (t.header.stamp == last_tf_stamp_) return;
    last_tf_stamp_ = t.header.stamp;
    t.header.frame_id = config_.map_frame;
    t.child_frame_id = config_.odom_frame;
    tf_broadcaster_.sendTransform(t);
  }

  bool HandleSaveMap(map_msgs::SaveMap::Request& req, map_msgs::SaveMap::Response&) {
    std::string prefix = req.filename.data.empty() ? config_.map_save_prefix : req.filename.data;
    for (const std::string ext : {".yaml", ".pgm"}) {
      if (prefix.size() > ext.size() && prefix.compare(prefix.size() - ext.size(), ext.size(), ext) == 0) {
        prefix.resize(prefix.size() - ext.size());
      }
    }
    slam::OccupancyMap map;
    {
      std::lock_guard<std::mutex> lock(map_mutex_);
      map = last_map_;
    }
    std::string error;
    if (!slam::SaveMap(map, prefix, &error)) {
      ROS_ERROR("slam_node: saving the map to %s failed: %s", prefix.c_str(), error.c_str());
      return false;  // map_msgs/SaveMap has no status field: a failed call is the error
    }
    ROS_INFO("slam_node: map saved to %s.pgm/.yaml", prefix.c_str());
    return true;
  }

  bool HandleReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    RequestReset();
    res.success = true;
    res.message = config_.mode == "mapping" ? "map cleared; mapping starts again" : "pose reset to the map origin";
    return true;
  }

  bool HandleRelocalize(iana_msgs::Relocalize::Request& req, iana_msgs::Relocalize::Response& res) {
    if (!localizer_) {
      res.success = false;
      res.message = "relocalize is only available in localization mode";
      return true;
    }
    if (!req.guess.header.frame_id.empty() && req.guess.header.frame_id != config_.map_frame) {
      res.success = false;
      res.message = "guess must be in frame '" + config_.map_frame + "', got '" + req.guess.header.frame_id + "'";
      return true;
    }
    const slam::Pose2 guess = conv::FromPoseMsg(req.guess.pose);
    if (!std::isfinite(guess.x) || !std::isfinite(guess.y) || !std::isfinite(guess.theta)) {
      res.success = false;
      res.message = "guess contains NaN or inf";
      return true;
    }
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      relocalize_guess_ = guess;
    }
    pending_relocalize_ = true;
    res.success = true;
    res.message = "relocalization queued for the next scan";
    res.pose = req.guess;
    res.pose.header.frame_id = config_.map_frame;
    return true;
  }

  ros::NodeHandle nh_;
  NodeConfig config_;
  slam::SlamOptions slam_options_;
  slam::LocalizerOptions localizer_options_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Publisher map_pub_, metadata_pub_, pose_pub_, graph_nodes_pub_;
  ros::Subscriber scan_sub_;
  ros::ServiceServer save_srv_, reset_srv_, relocalize_srv_;
  ros::Timer tf_timer_;
  ros::Time last_tf_stamp_;  // timer thread only

  // Owned by the worker thread once it runs.
  std::unique_ptr<slam::SlamSystem> mapper_;
  std::unique_ptr<slam::Localizer> localizer_;

  std::mutex queue_mutex_;  // guards queue_, reset_requested_, stop_, dropped_scans_
  std::condition_variable queue_cv_;
  std::deque<QueuedScan> queue_;
  bool reset_requested_ = false;
  bool stop_ = false;
  size_t dropped_scans_ = 0;
  slam::TimeJumpDetector time_jump_{1.0};  // scan callback only

  std::mutex state_mutex_;  // guards map_to_odom_, have_estimate_, last_pose_, relocalize_guess_
  slam::Pose2 map_to_odom_;
  bool have_estimate_ = false;
  slam::Pose2 last_pose_;
  slam::Pose2 relocalize_guess_;
  std::atomic<bool> pending_relocalize_{false};

  std::mutex map_mutex_;  // guards last_map_
  slam::OccupancyMap last_map_;

  // Worker thread only: the scan index and stamp of each graph node (node id = position).
  std::vector<size_t> node_scans_;
  std::vector<ros::Time> node_stamps_;
  size_t optimizations_seen_ = 0;
  size_t published_nodes_ = 0;

  size_t processed_scans_ = 0;     // worker thread only
  double processing_seconds_ = 0.0;  // worker thread only
  double processing_cpu_seconds_ = 0.0;  // worker thread only

  std::thread worker_;
};

}  // namespace iana_slam_cpp

int main(int argc, char** argv) {
  ros::init(argc, argv, "slam_node");
  ros::NodeHandle nh, pnh("~");
  iana_slam_cpp::SlamNode node(nh, pnh);
  // Two threads: a scan callback waiting for TF never delays the TF timer or the services.
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
