// Prints the time per scan of DistanceToClosestObstacleAhead on RPLidar-sized (360 beams) and dense
// (2000 beams) scans. A measurement, not a test.
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "iana_collision_detector/frontal_sector.h"

using iana_collision_detector::DistanceToClosestObstacleAhead;

// CPU time of this thread [us]: on a shared machine wall time mostly measures the other processes.
static double CpuUs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

int main() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> range(0.2f, 12.0f);
  for (int beams : {360, 720, 2000}) {
    iana_collision_detector::RangeScan scan;
    scan.angle_min = -M_PI;
    scan.angle_increment = 2.0 * M_PI / beams;
    scan.range_min = 0.15;
    scan.range_max = 12.0;
    scan.ranges.resize(beams);
    for (float& r : scan.ranges) r = range(rng);
    iana_collision_detector::FrontalSectorConfig config;
    config.sensor_yaw = M_PI;
    const int kRuns = 20000;
    float sink = 0.0f;
    const auto start = std::chrono::steady_clock::now();
    const double cpu0 = CpuUs();
    for (int i = 0; i < kRuns; ++i) {
      scan.ranges[i % beams] = range(rng);
      sink += DistanceToClosestObstacleAhead(scan, config).distance;
    }
    const double cpu_us = (CpuUs() - cpu0) / kRuns;
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / kRuns;
    std::printf("beams %5d: CPU %.2f us per scan, wall %.2f us (checksum %.1f)\n", beams, cpu_us, us, sink);
  }
  return 0;
}
