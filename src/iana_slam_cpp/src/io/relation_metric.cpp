#include "iana_slam_cpp/io/relation_metric.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace iana_slam_cpp {
namespace io {

namespace {

ErrorStats Summarise(const std::vector<double>& v) {
  ErrorStats s;
  s.count = v.size();
  if (v.empty()) return s;
  double sum = 0.0;
  s.min = v[0];
  s.max = v[0];
  for (double x : v) {
    sum += x;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
  }
  s.mean = sum / v.size();
  double var = 0.0;
  for (double x : v) var += (x - s.mean) * (x - s.mean);
  s.stddev = v.size() > 1 ? std::sqrt(var / v.size()) : 0.0;
  return s;
}

template <typename F>
bool ForEachDataLine(const std::string& path, std::string* error, F&& f) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot open " + path;
    return false;
  }
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const size_t a = line.find_first_not_of(" \t\r");
    if (a == std::string::npos || line[a] == '#') continue;
    std::istringstream ls(line);
    if (!f(ls)) {
      *error = path + ":" + std::to_string(number) + ": malformed line";
      return false;
    }
  }
  return true;
}

}  // namespace

bool LoadTrajectory(const std::string& path, std::vector<StampedPose>* poses, std::string* error) {
  poses->clear();
  return ForEachDataLine(path, error, [&](std::istringstream& ls) {
    StampedPose p;
    if (!(ls >> p.time >> p.pose.x >> p.pose.y >> p.pose.theta)) return false;
    if (!std::isfinite(p.time) || !std::isfinite(p.pose.x) || !std::isfinite(p.pose.y) || !std::isfinite(p.pose.theta)) {
      return false;
    }
    poses->push_back(p);
    return true;
  });
}

bool LoadRelations(const std::string& path, std::vector<Relation>* relations, std::string* error) {
  relations->clear();
  return ForEachDataLine(path, error, [&](std::istringstream& ls) {
    Relation r;
    double z, roll, pitch, yaw;
    if (!(ls >> r.t1 >> r.t2 >> r.motion.x >> r.motion.y >> z >> roll >> pitch >> yaw)) return false;
    r.motion.theta = yaw;
    relations->push_back(r);
    return true;
  });
}

RelationErrors EvaluateRelations(std::vector<StampedPose> poses, const std::vector<Relation>& relations,
                                 double max_time_gap) {
  RelationErrors out;
  std::sort(poses.begin(), poses.end(), [](const StampedPose& a, const StampedPose& b) { return a.time < b.time; });
  auto nearest = [&](double t, const StampedPose** p) {
    if (poses.empty()) return false;
    auto it = std::lower_bound(poses.begin(), poses.end(), t,
                               [](const StampedPose& s, double value) { return s.time < value; });
    const StampedPose* best = nullptr;
    if (it != poses.end()) best = &*it;
    if (it != poses.begin()) {
      const StampedPose* prev = &*(it - 1);
      if (best == nullptr || std::abs(prev->time - t) < std::abs(best->time - t)) best = prev;
    }
    *p = best;
    return std::abs(best->time - t) <= max_time_gap;
  };
  std::vector<double> et, er, et2, er2;
  for (const Relation& r : relations) {
    const StampedPose *a = nullptr, *b = nullptr;
    if (!nearest(r.t1, &a) || !nearest(r.t2, &b)) {
      ++out.unmatched;
      continue;
    }
    const slam::Pose2 estimated = slam::Between(a->pose, b->pose);
    const double dt = std::hypot(estimated.x - r.motion.x, estimated.y - r.motion.y);
    const double dr = std::abs(slam::NormalizeAngle(estimated.theta - r.motion.theta)) * 180.0 / M_PI;
    et.push_back(dt);
    er.push_back(dr);
    et2.push_back(dt * dt);
    er2.push_back(dr * dr);
  }
  out.translation = Summarise(et);
  out.rotation = Summarise(er);
  out.translation_squared = Summarise(et2);
  out.rotation_squared = Summarise(er2);
  return out;
}

}  // namespace io
}  // namespace iana_slam_cpp
