#include "iana_slam_cpp/io/relation_metric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace iana_slam_cpp {
namespace io {
namespace {

TEST(RelationMetricTest, PerfectTrajectoryScoresZeroAndErrorsAreMeasuredInTheRelationFrame) {
  std::vector<StampedPose> truth;
  for (int i = 0; i < 20; ++i) truth.push_back({100.0 + i, slam::Pose2(0.3 * i, 0.1 * i * i, 0.2 * i)});
  std::vector<Relation> rel;
  for (int i = 0; i + 3 < 20; ++i) rel.push_back({truth[i].time, truth[i + 3].time, slam::Between(truth[i].pose, truth[i + 3].pose)});
  RelationErrors e = EvaluateRelations(truth, rel, 0.1);
  EXPECT_EQ(e.translation.count, rel.size());
  EXPECT_NEAR(e.translation.mean, 0.0, 1e-12);
  EXPECT_NEAR(e.rotation.mean, 0.0, 1e-9);
  // A global rigid motion of the whole trajectory changes no relation.
  std::vector<StampedPose> moved = truth;
  for (auto& p : moved) p.pose = slam::Pose2(5.0, -2.0, 1.0) * p.pose;
  e = EvaluateRelations(moved, rel, 0.1);
  EXPECT_NEAR(e.translation.mean, 0.0, 1e-9);
  // Rotate one end by 2 degrees about itself: only the relations touching it change, by 2 deg.
  std::vector<StampedPose> bent = truth;
  bent[10].pose.theta += 2.0 * M_PI / 180.0;
  e = EvaluateRelations(bent, {{truth[7].time, truth[10].time, rel[7].motion}}, 0.1);
  EXPECT_NEAR(e.rotation.mean, 2.0, 1e-9);
  EXPECT_NEAR(e.translation.mean, 0.0, 1e-9);
  // Shift it by 10 cm: translation error 0.1 m.
  bent = truth;
  bent[10].pose.x += 0.1;
  e = EvaluateRelations(bent, {{truth[7].time, truth[10].time, rel[7].motion}}, 0.1);
  EXPECT_NEAR(e.translation.mean, 0.1, 1e-9);
}

TEST(RelationMetricTest, MeanStdAndUnmatched) {
  std::vector<StampedPose> poses{{0.0, slam::Pose2()}, {1.0, slam::Pose2(1.0, 0.0, 0.0)}, {2.0, slam::Pose2(2.0, 0.0, 0.0)}};
  // The reference says 1.1 m and 0.7 m (errors 0.1 and 0.3); one relation points at t = 50 s.
  std::vector<Relation> rel{{0.0, 1.0, slam::Pose2(1.1, 0.0, 0.0)}, {1.0, 2.0, slam::Pose2(0.7, 0.0, 0.0)},
                            {1.0, 50.0, slam::Pose2()}};
  const RelationErrors e = EvaluateRelations(poses, rel, 0.1);
  EXPECT_EQ(e.unmatched, 1u);
  EXPECT_NEAR(e.translation.mean, 0.2, 1e-12);
  EXPECT_NEAR(e.translation.stddev, 0.1, 1e-12);
  EXPECT_NEAR(e.translation.max, 0.3, 1e-12);
  EXPECT_NEAR(e.translation_squared.mean, (0.01 + 0.09) / 2, 1e-12);
}

TEST(RelationMetricTest, FilesParseAndMalformedLinesFail) {
  char tmpl[] = "/tmp/iana_rel_test_XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  {
    std::ofstream t(dir + "/t.txt");
    t << "# comment\n976052905.167303 0 0 0\n976052911.885496 1 2 0.5\n";
    std::ofstream r(dir + "/r.relations");
    r << "976052905.167303 976052911.885496 -0.056990 -0.128430 0.000000 0.000000 0.000000 -1.682210\n";
    std::ofstream bad(dir + "/bad.txt");
    bad << "1.0 2.0 three 4\n";
  }
  std::vector<StampedPose> poses;
  std::vector<Relation> rel;
  std::string error;
  ASSERT_TRUE(LoadTrajectory(dir + "/t.txt", &poses, &error)) << error;
  ASSERT_TRUE(LoadRelations(dir + "/r.relations", &rel, &error)) << error;
  ASSERT_EQ(poses.size(), 2u);
  ASSERT_EQ(rel.size(), 1u);
  EXPECT_DOUBLE_EQ(rel[0].motion.theta, -1.682210);
  EXPECT_FALSE(LoadTrajectory(dir + "/bad.txt", &poses, &error));
  EXPECT_NE(error.find(":1:"), std::string::npos);
}

}  // namespace
}  // namespace io
}  // namespace iana_slam_cpp
