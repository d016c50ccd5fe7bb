// Saving and loading maps in map_server's convention: a binary PGM (P5, top row = highest y,
// 0 = occupied, 254 = free, 205 = unknown) beside a YAML with image, resolution, origin,
// negate, occupied_thresh and free_thresh, so other ROS tools read IANA's maps.
#pragma once

#include <string>

#include "iana_slam_cpp/slam/occupancy_grid.h"

namespace iana_slam_cpp {
namespace slam {

// Writes <prefix>.pgm and <prefix>.yaml atomically (temp file, fsync, rename).
bool SaveMap(const OccupancyMap& map, const std::string& prefix, std::string* error);

// Reads a map_server YAML and the PGM it names (relative to the YAML's folder); trinary
// interpretation with the file's thresholds and negate flag.
bool LoadMap(const std::string& yaml_path, OccupancyMap* map, std::string* error);

}  // namespace slam
}  // namespace iana_slam_cpp
