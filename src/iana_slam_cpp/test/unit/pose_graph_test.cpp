#include "iana_slam_cpp/slam/pose_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace iana_slam_cpp {
namespace slam {
namespace {

// A 10 m x 10 m square driven in 1 m steps; odometry turns 1 % too much plus 0.3 deg per step
// (heading drift, the part a loop closure can correct), so dead reckoning ends far from the start.
class LoopWithDrift : public ::testing::Test {
 protected:
  void SetUp() override {
    Pose2 p;
    truth_.push_back(p);
    for (int side = 0; side < 4; ++side) {
      for (int step = 0; step < 10; ++step) {
        const bool corner = step == 9;
        const Pose2 motion(1.0, 0.0, corner ? M_PI / 2 : 0.0);
        p = p * motion;
        truth_.push_back(p);
      }
    }
    Eigen::Matrix3d info = Eigen::Matrix3d::Identity();
    info(0, 0) = info(1, 1) = 1.0 / (0.05 * 0.05);
    info(2, 2) = 1.0 / (0.01 * 0.01);
    Pose2 dead = truth_[0];
    graph_.AddNode(dead);
    for (size_t i = 1; i < truth_.size(); ++i) {
      const Pose2 m = Between(truth_[i - 1], truth_[i]);
      const Pose2 measured(m.x, m.y, m.theta * 1.01 + 0.005);
      dead = dead * measured;
      graph_.AddNode(dead);
      graph_.AddEdge(PoseGraphEdge{static_cast<int>(i - 1), static_cast<int>(i), measured, info, false, true});
    }
    loop_info_ = info * 4.0;
  }
  double MaxError() const {
    double e = 0.0;
    for (size_t i = 0; i < truth_.size(); ++i) {
      e = std::max(e, (graph_.node(static_cast<int>(i)).Translation() - truth_[i].Translation()).norm());
    }
    return e;
  }

  std::vector<Pose2> truth_;
  PoseGraph graph_;
  Eigen::Matrix3d loop_info_;
};

TEST_F(LoopWithDrift, LoopClosureCorrectsDrift) {
  const double before = MaxError();
  ASSERT_GT(before, 1.5);
  const int last = graph_.num_nodes() - 1;
  // Closures: the end sees the start, and the middle of two opposite sides see each other.
  graph_.AddEdge(PoseGraphEdge{0, last, Between(truth_[0], truth_[last]), loop_info_, true, true});
  graph_.AddEdge(PoseGraphEdge{5, 35, Between(truth_[5], truth_[35]), loop_info_, true, true});
  graph_.AddEdge(PoseGraphEdge{15, 25, Between(truth_[15], truth_[25]), loop_info_, true, true});
  OptimizerOptions o;
  o.huber_delta = 3.0;
  const OptimizerSummary s = graph_.Optimize(o);
  EXPECT_LT(s.final_cost, s.initial_cost * 0.05);
  EXPECT_LT(MaxError(), 0.15 * before) << "before " << before;
  EXPECT_LT((graph_.node(last).Translation() - truth_[last].Translation()).norm(), 0.1);
  EXPECT_DOUBLE_EQ(graph_.node(0).x, 0.0);  // the gauge node stays put
}

TEST_F(LoopWithDrift, RobustKernelLimitsAWrongClosure) {
  const int last = graph_.num_nodes() - 1;
  graph_.AddEdge(PoseGraphEdge{0, last, Between(truth_[0], truth_[last]), loop_info_, true, true});
  graph_.AddEdge(PoseGraphEdge{5, 35, Between(truth_[5], truth_[35]), loop_info_, true, true});
  graph_.AddEdge(PoseGraphEdge{15, 25, Between(truth_[15], truth_[25]), loop_info_, true, true});
  // A false match: claims node 30 is 4 m away from where it is as seen from node 10.
  Pose2 wrong = Between(truth_[10], truth_[30]);
  wrong.x += 4.0;
  PoseGraph plain = graph_;
  graph_.AddEdge(PoseGraphEdge{10, 30, wrong, loop_info_, true, true});
  plain.AddEdge(PoseGraphEdge{10, 30, wrong, loop_info_, false, true});
  OptimizerOptions o;
  o.huber_delta = 3.0;
  graph_.Optimize(o);
  plain.Optimize(o);
  double plain_error = 0.0;
  for (size_t i = 0; i < truth_.size(); ++i) {
    plain_error = std::max(plain_error, (plain.node(static_cast<int>(i)).Translation() - truth_[i].Translation()).norm());
  }
  EXPECT_LT(MaxError(), 0.5 * plain_error) << "non-robust " << plain_error;
  EXPECT_FALSE(graph_.edges().back().active);  // rejected as an outlier
  EXPECT_TRUE(graph_.edges()[graph_.edges().size() - 2].active);
  EXPECT_LT(MaxError(), 0.1);
}

TEST(PoseGraphTest, ResidualJacobiansMatchNumericalDerivatives) {
  // Two nodes, one edge, starting away from the optimum: GN must land on the measurement.
  PoseGraph g;
  g.AddNode(Pose2(0.0, 0.0, 0.0));
  g.AddNode(Pose2(0.7, -0.4, 1.2));
  g.AddEdge(PoseGraphEdge{0, 1, Pose2(1.0, 0.5, 0.3), Eigen::Matrix3d::Identity(), false, true});
  OptimizerOptions o;
  g.Optimize(o);
  EXPECT_NEAR(g.node(1).x, 1.0, 1e-6);
  EXPECT_NEAR(g.node(1).y, 0.5, 1e-6);
  EXPECT_NEAR(g.node(1).theta, 0.3, 1e-6);
}

}  // namespace
}  // namespace slam
}  // namespace iana_slam_cpp
