// Short-horizon tracking of things that move in the laser scan (walking people): scan points are cut into
// clusters, small clusters are associated from scan to scan by nearest neighbour, and each track's velocity is
// the least-squares slope of its recent centroids. The local planner predicts the movers at constant velocity.
// A costmap alone only knows where a person is now; a person walking at 0.9 m/s towards a robot doing 0.5 m/s
// closes 2 m within DWA's 1.5 s horizon, so an arc that is free now can be where the person will be.
#ifndef IANA_MOVE_BASE_PLANNING_MOVING_OBSTACLES_H_
#define IANA_MOVE_BASE_PLANNING_MOVING_OBSTACLES_H_

#include <deque>
#include <vector>

#include "iana_move_base/planning/global_planner.h"

namespace iana_move_base {

struct MovingObstacle {
  double x = 0.0, y = 0.0;    // [m] centroid of the cluster, in the frame of the points
  double vx = 0.0, vy = 0.0;  // [m/s]
  double radius = 0.0;        // [m] half the cluster's extent, at least min_radius
};

struct MovingObstacleConfig {
  double cluster_gap = 0.15;            // [m] consecutive echoes closer than this belong to one cluster
  double max_cluster_extent = 0.9;      // [m] larger clusters are walls or furniture, not tracked
  int min_cluster_points = 2;           // a single echo is too noisy for a velocity
  double max_range = 5.0;               // [m] from the sensor; beyond, 1 deg beams are 9 cm apart and merge
  double max_speed = 2.0;               // [m/s] association gate: how far a track may move between scans
  double association_slack = 0.2;       // [m] added to the gate for centroid jitter of a partly seen body
  double history = 0.8;                 // [s] centroids the velocity is fitted over
  int min_observations = 3;             // before a track's velocity counts
  double min_speed = 0.3;               // [m/s] slower tracks count as static (the costmap has them)
  double max_missing = 0.5;             // [s] a track not seen for longer is dropped
  // [s] a mover not seen for longer than max_missing is still predicted (coasted) this long while the scan
  // cannot see where it should be: no echo in that direction (the lidar's dead angle behind the robot) or a
  // nearer echo (occlusion). A person overtaking the robot walks into the dead angle and was forgotten there.
  double max_coast = 2.0;
  // [s] as max_coast, while no echo at all lies in the mover's direction (the lidar's 40 deg dead angle behind the
  // robot): nothing there can hide him, and a blind walker keeps walking. A walker faster than the robot, in its
  // lane behind it, stays in the dead angle for as long as he takes to catch up (imvs_office session 7: 7.7 s,
  // forgotten after 2 s, walked into the robot's back at 0.9 m/s). The prediction ends as soon as a beam passes
  // through where he should be (the robot stepping aside turns the dead angle away).
  double max_coast_blind = 6.0;
  double min_radius = 0.2;              // [m] a person seen from one side shows only part of the body
  double map_fraction = 0.5;            // a cluster with at least this share of its echoes on the map is static
};

class MovingObstacleTracker {
 public:
  explicit MovingObstacleTracker(const MovingObstacleConfig& config = MovingObstacleConfig()) : config_(config) {}
  // One scan: echoes in beam order in a fixed frame (odom), NaN x for a beam without echo; `sensor` is the
  // sensor's position in that frame at time `stamp` [s].
  // `on_map` (optional, same size as `points`): the echo lies on a wall or object of the static map. A cluster
  // mostly on the map is static whatever its centroid does: seen from a moving robot, a wall's end or a door
  // jamb shows a changing part of itself (occlusion, beam spacing, the jamb seen edge-on), and its centroid
  // wandered at up to 0.5 m/s — phantom movers the robot waited for, yielded to, and backed into the wall for.
  void Update(double stamp, const Point2& sensor, const std::vector<Point2>& points,
              const std::vector<bool>* on_map = nullptr);
  // Tracks moving at >= min_speed with enough observations.
  std::vector<MovingObstacle> Movers() const;
  void Clear() { tracks_.clear(); }
  size_t track_count() const { return tracks_.size(); }

 private:
  struct Observation {
    double t, x, y;
  };
  struct Track {
    std::deque<Observation> obs;
    double radius = 0.0;
    double vx = 0.0, vy = 0.0;
    bool on_map = false;  // its last cluster lay on the static map: never a mover
  };
  struct Cluster {
    double x, y, extent;
    bool on_map;
  };
  std::vector<Cluster> Clusters(const Point2& sensor, const std::vector<Point2>& points,
                                const std::vector<bool>* on_map) const;
  // True if an echo in `points` lies beyond the disc (x, y, radius) in its direction from `sensor`: the beam
  // passed where the track is predicted, so it is not there.
  // `*blind` (optional): no echo at all lies in the disc's direction.
  static bool SeenThrough(const Point2& sensor, const std::vector<Point2>& points, double x, double y, double radius,
                          bool* blind = nullptr);
  bool IsMover(const Track& track) const;
  static void FitVelocity(Track* track);

  MovingObstacleConfig config_;
  std::vector<Track> tracks_;
  double last_stamp_ = 0.0;
};

// The bumper contact points [m] that no mover explains: a point within `margin` [m] of a mover's disc (centroid,
// radius) is a person who touched the robot, and marking it as a lasting obstacle would close a corridor or a door
// to later goals for the bumper layer's keep time after he has walked on. Same frame for points and movers.
std::vector<Point2> ContactsNotOnMovers(const std::vector<Point2>& points, const std::vector<MovingObstacle>& movers,
                                        double margin);

// The bumper contact points [m] with no laser echo (`echoes`, NaN entries ignored) within `margin` [m]: the bumper
// layer is for what the lidar cannot see (glass, low objects). Where the lidar sees something at the contact, the
// obstacle layer has it already, and if it is a person who had just started walking (not yet a tracked mover:
// ContactsNotOnMovers misses him) a lasting mark is wrong — imvs_office session 7: a person stepping off from a pause
// pressed the driving robot's centre bumper, the 120 s mark in front of it blocked every way out of a walker's lane,
// and the next walker ran into the standing robot. Same frame for points and echoes.
std::vector<Point2> ContactsNotSeen(const std::vector<Point2>& points, const std::vector<Point2>& echoes, double margin);

}  // namespace iana_move_base

#endif  // IANA_MOVE_BASE_PLANNING_MOVING_OBSTACLES_H_
