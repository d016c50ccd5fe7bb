#include "iana_slam_cpp/io/carmen_log.h"

#include <zlib.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace iana_slam_cpp {
namespace io {

namespace {

std::vector<std::string> Tokens(const std::string& line) {
  std::vector<std::string> t;
  std::istringstream in(line);
  std::string s;
  while (in >> s) t.push_back(s);
  return t;
}

bool ToDouble(const std::string& s, double* v) {
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0';
}

}  // namespace

void CarmenParser::ParseParam(const std::vector<std::string>& t) {
  ++stats_.params;
  if (t.size() < 3) return;
  double v;
  if (!ToDouble(t[2], &v)) return;
  if (t[1] == "robot_frontlaser_offset") {
    front_offset_x_ = v;
    have_offset_param_ = true;
  } else if (t[1] == "robot_frontlaser_side_offset") {
    front_offset_y_ = v;
    have_offset_param_ = true;
  } else if (t[1] == "robot_frontlaser_angular_offset") {
    front_offset_theta_ = v;
    have_offset_param_ = true;
  }
}

// FLASER n r_1..r_n x y theta odom_x odom_y odom_theta ipc_ts host logger_ts
bool CarmenParser::ParseFlaser(const std::vector<std::string>& t, LaserRecord* r) {
  if (t.size() < 2) return false;
  const long n = std::strtol(t[1].c_str(), nullptr, 10);
  if (n <= 0 || t.size() != static_cast<size_t>(n) + 11) return false;
  r->scan.ranges.resize(n);
  for (long i = 0; i < n; ++i) {
    double v;
    if (!ToDouble(t[2 + i], &v)) return false;
    r->scan.ranges[i] = static_cast<float>(v);
  }
  double p[6];
  for (int i = 0; i < 6; ++i) {
    if (!ToDouble(t[2 + n + i], &p[i])) return false;
  }
  // The beams span 180 deg from -90 deg: 180 or 360 beams are 1 or 0.5 deg apart (the last
  // one short of +90), 181 or 361 beams include +90 (shared/datasets/slam/README.md).
  r->scan.angle_min = -M_PI / 2.0;
  r->scan.angle_increment = n > 1 ? M_PI / (n % 2 == 1 ? n - 1 : n) : 0.0;
  r->scan.range_min = 0.0;
  r->scan.range_max = 80.0;  // 81.83 / 81.91 m are the SICK "no return" readings
  const slam::Pose2 laser(p[0], p[1], p[2]);
  r->odom = slam::Pose2(p[3], p[4], p[5]);
  r->laser_offset = have_offset_param_ ? slam::Pose2(front_offset_x_, front_offset_y_, front_offset_theta_)
                                       : slam::Between(r->odom, laser);
  r->ipc_timestamp = t[2 + n + 6];
  return ToDouble(r->ipc_timestamp, &r->time);
}

// ROBOTLASER1 type start fov res max_range accuracy remission_mode n r_1..r_n n_rem rem_1..
// laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv fsd ssd turn_axis ipc host logger
bool CarmenParser::ParseRobotLaser(const std::vector<std::string>& t, LaserRecord* r) {
  if (t.size() < 9) return false;
  double start, fov, res, max_range;
  if (!ToDouble(t[2], &start) || !ToDouble(t[3], &fov) || !ToDouble(t[4], &res) || !ToDouble(t[5], &max_range)) {
    return false;
  }
  const long n = std::strtol(t[8].c_str(), nullptr, 10);
  if (n <= 0 || t.size() < static_cast<size_t>(9 + n + 1)) return false;
  const long n_rem = std::strtol(t[9 + n].c_str(), nullptr, 10);
  const size_t base = 9 + n + 1 + std::max<long>(n_rem, 0);
  if (t.size() != base + 14) return false;
  r->scan.ranges.resize(n);
  for (long i = 0; i < n; ++i) {
    double v;
    if (!ToDouble(t[9 + i], &v)) return false;
    r->scan.ranges[i] = static_cast<float>(v);
  }
  double p[6];
  for (int i = 0; i < 6; ++i) {
    if (!ToDouble(t[base + i], &p[i])) return false;
  }
  r->scan.angle_min = start;
  r->scan.angle_increment = res;
  r->scan.range_min = 0.0;
  r->scan.range_max = max_range;
  r->odom = slam::Pose2(p[3], p[4], p[5]);
  r->laser_offset = slam::Between(r->odom, slam::Pose2(p[0], p[1], p[2]));
  r->ipc_timestamp = t[base + 11];
  return ToDouble(r->ipc_timestamp, &r->time);
}

bool CarmenParser::ParseLine(const std::string& line, LaserRecord* record) {
  ++stats_.lines;
  if (line.empty() || line[0] == '#') return false;
  const std::vector<std::string> t = Tokens(line);
  if (t.empty()) return false;
  if (t[0] == "PARAM") {
    ParseParam(t);
    return false;
  }
  if (t[0] == "ODOM") {
    // ODOM x y theta tv rv accel ipc host logger
    double x, y, th;
    if (t.size() == 10 && ToDouble(t[1], &x) && ToDouble(t[2], &y) && ToDouble(t[3], &th)) {
      odometry_.emplace_back(t[7], slam::Pose2(x, y, th));
      ++stats_.odometry;
    } else {
      ++stats_.malformed;
    }
    return false;
  }
  bool ok = false;
  if (t[0] == "FLASER") ok = ParseFlaser(t, record);
  else if (t[0] == "ROBOTLASER1") ok = ParseRobotLaser(t, record);
  else return false;
  if (ok) ++stats_.lasers;
  else ++stats_.malformed;
  return ok;
}

bool ReadCarmenLog(const std::string& path, const std::function<void(const LaserRecord&)>& on_laser,
                   CarmenLogStats* stats, std::string* error) {
  gzFile f = gzopen(path.c_str(), "rb");  // zlib reads plain files transparently
  if (f == nullptr) {
    *error = "cannot open " + path;
    return false;
  }
  gzbuffer(f, 1 << 20);
  CarmenParser parser;
  LaserRecord record;
  std::string line;
  char buf[65536];
  while (true) {
    line.clear();
    bool got = false;
    while (gzgets(f, buf, sizeof(buf)) != nullptr) {
      got = true;
      line += buf;
      if (!line.empty() && line.back() == '\n') break;
    }
    if (!got) break;
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    if (parser.ParseLine(line, &record)) on_laser(record);
  }
  int errnum = 0;
  gzerror(f, &errnum);
  gzclose(f);
  if (stats) *stats = parser.stats();
  if (errnum != Z_OK && errnum != Z_STREAM_END) {
    *error = path + ": read error (truncated or corrupt gzip?)";
    return false;
  }
  return true;
}

}  // namespace io
}  // namespace iana_slam_cpp
