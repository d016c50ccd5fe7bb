// slam_eval: scores a trajectory ("timestamp x y theta") against a relations file with the
// metric of Kuemmerle et al. 2009; prints mean +- std of translational and rotational error.
#include <cstdio>
#include <string>

#include "iana_slam_cpp/io/relation_metric.h"

int main(int argc, char** argv) {
  std::string trajectory, relations;
  double max_gap = 0.1;  // s; the Freiburg evaluator's threshold for using a pose as is
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--trajectory" && i + 1 < argc) trajectory = argv[++i];
    else if (a == "--relations" && i + 1 < argc) relations = argv[++i];
    else if (a == "--max-time-gap" && i + 1 < argc) max_gap = std::stod(argv[++i]);
    else {
      trajectory.clear();
      break;
    }
  }
  if (trajectory.empty() || relations.empty()) {
    std::fprintf(stderr, "usage: slam_eval --trajectory TRAJ.txt --relations FILE.relations [--max-time-gap S]\n");
    return 2;
  }
  std::vector<iana_slam_cpp::io::StampedPose> poses;
  std::vector<iana_slam_cpp::io::Relation> rels;
  std::string error;
  if (!iana_slam_cpp::io::LoadTrajectory(trajectory, &poses, &error) ||
      !iana_slam_cpp::io::LoadRelations(relations, &rels, &error)) {
    std::fprintf(stderr, "slam_eval: %s\n", error.c_str());
    return 1;
  }
  const auto e = iana_slam_cpp::io::EvaluateRelations(poses, rels, max_gap);
  std::printf("relations %zu used %zu unmatched %zu\n", rels.size(), e.translation.count, e.unmatched);
  std::printf("translation [m]    mean %.4f std %.4f max %.4f\n", e.translation.mean, e.translation.stddev,
              e.translation.max);
  std::printf("rotation [deg]     mean %.3f std %.3f max %.3f\n", e.rotation.mean, e.rotation.stddev, e.rotation.max);
  std::printf("translation^2 [m^2] mean %.5f std %.5f\n", e.translation_squared.mean, e.translation_squared.stddev);
  std::printf("rotation^2 [deg^2] mean %.3f std %.3f\n", e.rotation_squared.mean, e.rotation_squared.stddev);
  return e.translation.count > 0 ? 0 : 1;
}
