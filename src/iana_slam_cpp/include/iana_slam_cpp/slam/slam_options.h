// Every tunable of the SLAM core with its unit and why it has its value. One default set is
// used for every log and for the robot (config/slam.yaml mirrors these).
#pragma once

#include "iana_slam_cpp/slam/occupancy_grid.h"
#include "iana_slam_cpp/slam/pose_graph.h"
#include "iana_slam_cpp/slam/range_scan.h"
#include "iana_slam_cpp/slam/scan_matcher.h"

namespace iana_slam_cpp {
namespace slam {

struct SlamOptions {
  ScanFilterOptions filter;

  // Matching grids of the submaps.
  double field_resolution = 0.05;  // m; the 5 cm of Hess et al. 2016
  double field_sigma = 0.05;       // m; about the SICK/RPLidar range noise plus half a cell
  double field_max_gap = 0.25;     // m; neighbouring returns closer than this form a wall

  // A scan becomes a graph node (and is added to the submaps) once the robot moved this far
  // since the last node; all other scans are only tracked.
  double keyframe_distance = 0.2;   // m
  double keyframe_angle = 0.087;    // rad (5 deg)
  double keyframe_interval = 10.0;  // s; a standing robot still refreshes its submap now and then

  // Each submap gets 2 * this many nodes; a new one starts every this many, so two overlap.
  int submap_nodes = 25;

  // Front end: odometry prediction, then a small exhaustive search, then Gauss-Newton.
  CorrelativeWindow frontend_window;  // 0.15 m, 0.1 rad, 0.01 rad steps (defaults of the struct)
  RefineOptions refine;
  int min_points = 20;  // fewer valid returns than this: trust odometry alone for that scan

  // Loop closure: every loop_node_stride-th node is matched against every finished submap
  // whose centre is within loop_max_distance, with a branch-and-bound search.
  int loop_node_stride = 4;
  double loop_max_distance = 12.0;     // m
  double loop_linear_window = 3.0;     // m half-width; covers the drift of one Intel-sized loop
  double loop_angular_window = 0.35;   // rad (20 deg) half-width
  double loop_min_score = 0.60;        // mean field value after refinement; lower admits aliasing
  int loop_bnb_depth = 6;              // coarsest block 32 cells = 1.6 m
  double loop_search_voxel_size = 0.1; // m; thinner cloud for the search, full one for refinement
  int loop_search_threads = 2;         // the machine has 2 cores; results do not depend on this

  // Edge uncertainties (1 sigma).
  double odometry_sigma_xy = 0.03;     // m; front-end relative pose between nodes
  double odometry_sigma_theta = 0.01;  // rad
  double loop_sigma_xy = 0.05;         // m; a branch-and-bound match refined by Gauss-Newton
  double loop_sigma_theta = 0.02;      // rad
  OptimizerOptions optimizer;          // Huber delta 3 sigma: beyond that a closure is suspect
  int optimize_every_n_nodes = 40;     // batch the loop closures: one solve per this many nodes

  OccupancyGridOptions map;
  // A beam without a return (glass, a room deeper than the lidar's range) clears the map's cells up to
  // this length [m], as GMapping's maxUrange and Cartographer's missing_data_ray_length do; 0 = off.
  // Clipped to the convex hull of the map's occupied cells, so that no free space appears outside the
  // walls seen so far (behind a glass front at a convex building's edge: the glass is in no map and no
  // costmap, and free cells beyond it would be frontiers the robot drives into).
  double no_return_ray_length = 3.0;
  // The rays stop this far [m] inside that hull: a band along the outermost walls (a glass front's
  // desk-to-window strip) stays as the returns left it, so move_base, which plans only over known
  // cells, does not route the robot along the unseen glass.
  double no_return_hull_margin = 0.5;

  SlamOptions() { optimizer.huber_delta = 3.0; }
};

}  // namespace slam
}  // namespace iana_slam_cpp
