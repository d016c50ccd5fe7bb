// Checks on an incoming static map before the costmap uses it.
#ifndef IANA_MOVE_BASE_COSTMAP_MAP_CHECK_H_
#define IANA_MOVE_BASE_COSTMAP_MAP_CHECK_H_

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

namespace iana_move_base {

// Empty if a map of width x height cells at `resolution` [m/cell] with `cells` data values and an origin turned by
// `origin_yaw` [rad] about z can be used, else the reason. The costmap's cells are axis-aligned with its frame, so a
// rotated origin (which map_server accepts from a map yaml) is refused rather than read as unrotated: that would
// put every wall in the wrong place.
inline std::string CheckMapInfo(uint32_t width, uint32_t height, double resolution, size_t cells, double origin_yaw) {
  std::ostringstream s;
  if (width == 0 || height == 0 || !(resolution > 0.0) || !std::isfinite(resolution) ||
      cells != static_cast<size_t>(width) * height) {
    s << "malformed map (" << width << "x" << height << " at " << resolution << " m, " << cells << " cells)";
    return s.str();
  }
  if (!std::isfinite(origin_yaw)) return "map origin orientation is not finite";
  if (std::fabs(std::remainder(origin_yaw, 2.0 * M_PI)) > 1e-3) {
    s << "map origin is rotated by " << origin_yaw << " rad; rotated map origins are not supported (save the map "
      << "with yaw 0 in its origin, e.g. by rotating the image)";
    return s.str();
  }
  return std::string();
}

}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_COSTMAP_MAP_CHECK_H_
