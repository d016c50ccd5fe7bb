// The relation-based accuracy metric of Kuemmerle et al. 2009 ("On measuring the accuracy of
// SLAM algorithms", Autonomous Robots 27(4)): for each reference relation (t1, t2, delta*) the
// estimated motion delta = x(t1)^-1 (+) x(t2) is compared with delta*, and the translational
// [m] and rotational [deg] errors are summarised as mean and standard deviation.
#pragma once

#include <string>
#include <vector>

#include "iana_slam_cpp/slam/pose2.h"

namespace iana_slam_cpp {
namespace io {

struct StampedPose {
  double time = 0.0;
  slam::Pose2 pose;
};

struct Relation {
  double t1 = 0.0;
  double t2 = 0.0;
  slam::Pose2 motion;  // pose at t2 in the frame of the pose at t1
};

struct ErrorStats {
  double mean = 0.0;
  double stddev = 0.0;
  double min = 0.0;
  double max = 0.0;
  size_t count = 0;
};

struct RelationErrors {
  ErrorStats translation;          // m
  ErrorStats rotation;             // deg
  ErrorStats translation_squared;  // m^2
  ErrorStats rotation_squared;     // deg^2
  size_t unmatched = 0;            // relation ends with no pose within max_time_gap
};

// Files: trajectory lines "timestamp x y theta"; relation lines "t1 t2 x y z roll pitch yaw".
// '#' lines and blank lines are skipped; malformed lines make the load fail with the line number.
bool LoadTrajectory(const std::string& path, std::vector<StampedPose>* poses, std::string* error);
bool LoadRelations(const std::string& path, std::vector<Relation>* relations, std::string* error);

// Each relation end takes the pose with the nearest timestamp (as the Freiburg evaluator
// does); an end farther than max_time_gap [s] from every pose is counted as unmatched.
RelationErrors EvaluateRelations(std::vector<StampedPose> poses, const std::vector<Relation>& relations,
                                 double max_time_gap);

}  // namespace io
}  // namespace iana_slam_cpp
