// slam_offline: runs the SLAM core over a CARMEN log (or a rosbag, or a Mines log) and writes
// the robot pose of every scan ("ipc_timestamp x y theta", map frame) and the final map
// (map_server PGM + YAML).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bag_scans.h"
#include "iana_slam_cpp/io/carmen_log.h"
#include "iana_slam_cpp/io/mines_log.h"
#include "iana_slam_cpp/slam/map_io.h"
#include "iana_slam_cpp/slam/slam_system.h"

using iana_slam_cpp::io::LaserRecord;
namespace slam = iana_slam_cpp::slam;

namespace {

void Usage() {
  std::fprintf(stderr,
               "usage: slam_offline --log FILE [--trajectory OUT.txt] [--map OUT_PREFIX] [--quiet]\n"
               "                    [--scan-topic scan] [--odom-frame odom] [--base-frame base_footprint]\n"
               "                    [--map-hit-probability P] [--map-miss-probability P] [--no-return-ray-length M]\n"
               "                    [--no-return-hull-margin M]\n"
               "  FILE: CARMEN log with FLASER or ROBOTLASER1 lines (gzip or plain), or a ROS 1 .bag\n"
               "        with sensor_msgs/LaserScan and odometry in /tf, or a BreezySLAM Mines log (.dat or\n"
               "        .dat.gz: wheel encoders + Hokuyo URG-04LX)\n"
               "  --map-*-probability: the map rendering's hit/miss update (config/slam.yaml map_hit_probability,\n"
               "        map_miss_probability), --no-return-ray-length (0 = off) and --no-return-hull-margin: they change\n"
               "        only the written map, never the trajectory\n");
}

void Progress(size_t done, size_t total) {
  const int width = 40;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu", filled, "########################################", width - filled, "",
               done, total);
  std::fflush(stderr);
}

}  // namespace

int main(int argc, char** argv) {
  std::string log, trajectory, map_prefix, scan_topic = "scan", odom_frame = "odom", base_frame = "base_footprint";
  bool quiet = false;
  slam::SlamOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--log" && i + 1 < argc) log = argv[++i];
    else if (a == "--trajectory" && i + 1 < argc) trajectory = argv[++i];
    else if (a == "--map" && i + 1 < argc) map_prefix = argv[++i];
    else if (a == "--quiet") quiet = true;
    else if (a == "--scan-topic" && i + 1 < argc) scan_topic = argv[++i];
    else if (a == "--odom-frame" && i + 1 < argc) odom_frame = argv[++i];
    else if (a == "--base-frame" && i + 1 < argc) base_frame = argv[++i];
    else if (a == "--map-hit-probability" && i + 1 < argc) options.map.hit_probability = std::atof(argv[++i]);
    else if (a == "--map-miss-probability" && i + 1 < argc) options.map.miss_probability = std::atof(argv[++i]);
    else if (a == "--no-return-ray-length" && i + 1 < argc) options.no_return_ray_length = std::atof(argv[++i]);
    else if (a == "--no-return-hull-margin" && i + 1 < argc) options.no_return_hull_margin = std::atof(argv[++i]);
    else {
      Usage();
      return 2;
    }
  }
  if (log.empty()) {
    Usage();
    return 2;
  }
  std::string invalid;
  if (!(options.no_return_ray_length >= 0.0 && std::isfinite(options.no_return_ray_length)) ||
      !(options.no_return_hull_margin >= 0.0 && std::isfinite(options.no_return_hull_margin))) {
    std::fprintf(stderr, "slam_offline: --no-return-ray-length / --no-return-hull-margin must be finite and >= 0 m\n");
    return 2;
  }
  if (!slam::ValidOccupancyGridOptions(options.map, &invalid)) {
    std::fprintf(stderr, "slam_offline: %s\n", invalid.c_str());
    return 2;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<LaserRecord> records;
  iana_slam_cpp::io::CarmenLogStats log_stats;
  std::string error;
  auto ends_with = [&log](const std::string& e) {
    return log.size() > e.size() && log.compare(log.size() - e.size(), e.size(), e) == 0;
  };
  if (ends_with(".dat") || ends_with(".dat.gz")) {
    size_t malformed = 0;
    if (!iana_slam_cpp::io::ReadMinesLog(log, iana_slam_cpp::io::MinesRobot(), &records, &malformed, &error)) {
      std::fprintf(stderr, "slam_offline: %s\n", error.c_str());
      return 1;
    }
    log_stats.malformed = malformed;
  } else if (ends_with(".bag")) {
    size_t skipped = 0;
    if (!iana_slam_cpp::tools::ReadBagScans(log, scan_topic, odom_frame, base_frame, &records, &skipped, &error)) {
      std::fprintf(stderr, "slam_offline: %s\n", error.c_str());
      return 1;
    }
    if (skipped > 0) std::fprintf(stderr, "slam_offline: %zu scans had no TF %s -> %s and were skipped\n", skipped,
                                  odom_frame.c_str(), base_frame.c_str());
  } else if (!iana_slam_cpp::io::ReadCarmenLog(log, [&](const LaserRecord& r) { records.push_back(r); }, &log_stats,
                                               &error)) {
    std::fprintf(stderr, "slam_offline: %s\n", error.c_str());
    return 1;
  }
  if (records.empty()) {
    std::fprintf(stderr, "slam_offline: %s has no usable laser scans\n", log.c_str());
    return 1;
  }
  if (log_stats.malformed > 0) {
    std::fprintf(stderr, "slam_offline: skipped %zu malformed lines\n", log_stats.malformed);
  }
  slam::SlamSystem system{options};
  const bool bar = !quiet && isatty(STDERR_FILENO);
  for (size_t i = 0; i < records.size(); ++i) {
    const LaserRecord& r = records[i];
    system.AddScan(r.time, r.scan, r.odom, r.laser_offset);
    if (bar && (i % 50 == 0 || i + 1 == records.size())) Progress(i + 1, records.size());
  }
  system.Finish();
  if (bar) std::fprintf(stderr, "\n");
  if (!trajectory.empty()) {
    FILE* f = std::fopen(trajectory.c_str(), "w");
    if (f == nullptr) {
      std::fprintf(stderr, "slam_offline: cannot write %s\n", trajectory.c_str());
      return 1;
    }
    for (size_t i = 0; i < records.size(); ++i) {
      const slam::Pose2 p = system.ScanPose(i);
      std::fprintf(f, "%s %.6f %.6f %.6f\n", records[i].ipc_timestamp.c_str(), p.x, p.y, p.theta);
    }
    std::fclose(f);
  }
  if (!map_prefix.empty()) {
    if (!slam::SaveMap(system.BuildMap(), map_prefix, &error)) {
      std::fprintf(stderr, "slam_offline: %s\n", error.c_str());
      return 1;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& s = system.statistics();
  std::printf("scans %zu nodes %zu submaps %zu loop_searches %zu loop_closures %zu optimizations %zu "
              "odometry_only %zu submap_memory_MB %.1f\n",
              s.scans, s.nodes, s.submaps, s.loop_searches, s.loop_closures, s.optimizations, s.odometry_only_scans,
              system.SubmapMemoryBytes() / 1e6);
  std::printf("wall time %.2f s\n", wall);
  return 0;
}
