#include "iana_slam_cpp/slam/map_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <vector>

namespace iana_slam_cpp {
namespace slam {

namespace {

bool WriteAtomically(const std::string& path, const std::string& content, std::string* error) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) {
    *error = "cannot create " + tmp;
    return false;
  }
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n <= 0) {
      ::close(fd);
      ::unlink(tmp.c_str());
      *error = "write failed on " + tmp;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    *error = "fsync/close failed on " + tmp;
    return false;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    ::unlink(tmp.c_str());
    *error = "rename failed to " + path;
    return false;
  }
  return true;
}

// Shortest decimal that reads back as the same double (0.05 rather than 0.050000000000000003).
std::string ExactDecimal(double v) {
  for (int precision = 6; precision <= 17; ++precision) {
    std::ostringstream s;
    s << std::setprecision(precision) << v;
    if (std::stod(s.str()) == v) return s.str();
  }
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

std::string Basename(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string Dirname(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\"'");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r\"'");
  return s.substr(a, b - a + 1);
}

// Skips whitespace and '#' comments in a PGM header.
bool ReadHeaderInt(std::istream& in, int* value) {
  while (true) {
    const int c = in.peek();
    if (c == '#') {
      std::string line;
      std::getline(in, line);
    } else if (std::isspace(c)) {
      in.get();
    } else {
      break;
    }
  }
  return static_cast<bool>(in >> *value);
}

}  // namespace

bool SaveMap(const OccupancyMap& map, const std::string& prefix, std::string* error) {
  if (map.width <= 0 || map.height <= 0 || map.data.size() != static_cast<size_t>(map.width) * map.height) {
    *error = "map is empty or inconsistent";
    return false;
  }
  std::ostringstream pgm;
  pgm << "P5\n# CREATOR: iana_slam_cpp " << map.resolution << " m/pix\n" << map.width << " " << map.height << "\n255\n";
  std::string pixels(static_cast<size_t>(map.width) * map.height, '\0');
  for (int row = 0; row < map.height; ++row) {
    const int y = map.height - 1 - row;  // image top = highest y, as map_saver writes it
    for (int x = 0; x < map.width; ++x) {
      const int8_t v = map.data[static_cast<size_t>(y) * map.width + x];
      unsigned char px = 205;
      if (v == 0) px = 254;
      else if (v == 100) px = 0;
      pixels[static_cast<size_t>(row) * map.width + x] = static_cast<char>(px);
    }
  }
  const std::string pgm_path = prefix + ".pgm";
  if (!WriteAtomically(pgm_path, pgm.str() + pixels, error)) return false;
  std::ostringstream yaml;
  yaml << "image: " << Basename(pgm_path) << "\n"
       << "resolution: " << ExactDecimal(map.resolution) << "\n"
       << "origin: [" << ExactDecimal(map.origin_x) << ", " << ExactDecimal(map.origin_y) << ", "
       << ExactDecimal(map.origin_yaw) << "]\n"
       << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return WriteAtomically(prefix + ".yaml", yaml.str(), error);
}

bool LoadMap(const std::string& yaml_path, OccupancyMap* map, std::string* error) {
  std::ifstream yf(yaml_path);
  if (!yf) {
    *error = "cannot open " + yaml_path;
    return false;
  }
  std::map<std::string, std::string> kv;
  std::string line;
  while (std::getline(yf, line)) {
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    const size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    kv[Trim(line.substr(0, colon))] = Trim(line.substr(colon + 1));
  }
  for (const char* key : {"image", "resolution", "origin"}) {
    if (!kv.count(key)) {
      *error = yaml_path + ": missing key '" + key + "'";
      return false;
    }
  }
  OccupancyMap out;
  double occ = 0.65, fr = 0.196;
  int negate = 0;
  try {
    out.resolution = std::stod(kv["resolution"]);
    if (kv.count("occupied_thresh")) occ = std::stod(kv["occupied_thresh"]);
    if (kv.count("free_thresh")) fr = std::stod(kv["free_thresh"]);
    if (kv.count("negate")) negate = std::stoi(kv["negate"]);
    std::string o = kv["origin"];
    for (char& c : o) {
      if (c == '[' || c == ']' || c == ',') c = ' ';
    }
    std::istringstream os(o);
    if (!(os >> out.origin_x >> out.origin_y >> out.origin_yaw)) throw std::invalid_argument("origin");
  } catch (const std::exception&) {
    *error = yaml_path + ": malformed resolution/origin/thresholds";
    return false;
  }
  if (!(out.resolution > 0.0) || !std::isfinite(out.resolution)) {
    *error = yaml_path + ": resolution must be positive";
    return false;
  }
  std::string image = kv["image"];
  if (image.empty() || image[0] != '/') image = Dirname(yaml_path) + "/" + image;
  std::ifstream pf(image, std::ios::binary);
  if (!pf) {
    *error = "cannot open image " + image;
    return false;
  }
  std::string magic;
  pf >> magic;
  int w = 0, h = 0, maxval = 0;
  if (magic != "P5" || !ReadHeaderInt(pf, &w) || !ReadHeaderInt(pf, &h) || !ReadHeaderInt(pf, &maxval) || w <= 0 ||
      h <= 0 || maxval <= 0 || maxval > 255) {
    *error = image + ": not an 8-bit binary PGM (P5)";
    return false;
  }
  pf.get();  // the single whitespace after maxval
  std::vector<unsigned char> pixels(static_cast<size_t>(w) * h);
  if (!pf.read(reinterpret_cast<char*>(pixels.data()), static_cast<std::streamsize>(pixels.size()))) {
    *error = image + ": truncated pixel data";
    return false;
  }
  out.width = w;
  out.height = h;
  out.data.assign(pixels.size(), -1);
  for (int row = 0; row < h; ++row) {
    const int y = h - 1 - row;
    for (int x = 0; x < w; ++x) {
      const double v = pixels[static_cast<size_t>(row) * w + x] * 255.0 / maxval;
      const double p = negate ? v / 255.0 : (255.0 - v) / 255.0;
      int8_t cell = -1;
      if (p > occ) cell = 100;
      else if (p < fr) cell = 0;
      out.data[static_cast<size_t>(y) * w + x] = cell;
    }
  }
  *map = std::move(out);
  return true;
}

}  // namespace slam
}  // namespace iana_slam_cpp
