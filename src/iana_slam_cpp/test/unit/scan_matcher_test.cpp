#include "iana_slam_cpp/slam/scan_matcher.h"

#include <gtest/gtest.h>

#include "synthetic_world.h"

namespace iana_slam_cpp {
namespace slam {
namespace {

class ScanMatcherTest : public ::testing::Test {
 protected:
  void SetUp() override {
    world_ = test::LoopWorld();
    // The map: scans from poses all along the top corridor and down the left one, inserted at
    // their true poses, so every wall the test scans see is mapped over its whole length.
    for (double x = -8.0; x <= 8.0; x += 0.5) {
      const Pose2 p(x, 4.0, 0.1 * x);
      field_.AddHits(TransformPoints(ScanToPoints(test::SimulateScan(world_, p), filter_), p));
    }
    for (double y = -4.0; y <= 4.0; y += 0.5) {
      const Pose2 p(-8.0, y, 0.1 * y);
      field_.AddHits(TransformPoints(ScanToPoints(test::SimulateScan(world_, p), filter_), p));
    }
  }
  PointCloud2D ScanAt(const Pose2& p) { return VoxelFilter(ScanToPoints(test::SimulateScan(world_, p), filter_), 0.05); }

  std::vector<test::Segment> world_;
  ScanFilterOptions filter_;
  LikelihoodField field_{0.05, 0.05};
};

TEST_F(ScanMatcherTest, CorrelativeSearchPlusRefinementRecoversKnownOffset) {
  const Pose2 truth(-6.3, 4.1, 0.35);
  const PointCloud2D points = ScanAt(truth);
  // Odometry-like error: 11 cm, 8 cm and 4 degrees.
  const Pose2 guess(truth.x + 0.11, truth.y - 0.08, truth.theta + 0.07);
  Pose2 coarse, fine;
  CorrelativeWindow window;
  window.linear = 0.2;
  window.angular = 0.12;
  window.angular_step = 0.01;
  CorrelativeSearch(field_, points, guess, window, &coarse);
  RefineOptions refine;
  refine.translation_weight = refine.rotation_weight = 0.0;
  const double score = RefinePose(field_, points, coarse, coarse, refine, &fine);
  EXPECT_GT(score, 0.8);
  EXPECT_NEAR(fine.x, truth.x, 0.01);
  EXPECT_NEAR(fine.y, truth.y, 0.01);
  EXPECT_NEAR(fine.theta, truth.theta, 0.005);
  // The guess itself scores clearly worse: the search did the work.
  EXPECT_LT(ScoreInterpolated(field_, points, guess), score - 0.2);
}

TEST_F(ScanMatcherTest, BranchAndBoundFindsLargeOffset) {
  const Pose2 truth(-5.2, 3.9, -0.2);
  const PointCloud2D points = ScanAt(truth);
  const Pose2 guess(truth.x - 1.3, truth.y + 0.9, truth.theta + 0.25);
  BranchAndBoundMatcher matcher(field_, 6);
  Pose2 found;
  double score = 0.0;
  ASSERT_TRUE(matcher.Match(points, guess, 2.0, 0.35, 0.5, &found, &score));
  EXPECT_NEAR(found.x, truth.x, 0.06);
  EXPECT_NEAR(found.y, truth.y, 0.06);
  EXPECT_NEAR(found.theta, truth.theta, 0.02);
  // Exhaustive check on the same grid: branch and bound must return the true optimum score.
  CorrelativeWindow w;
  w.linear = 0.1;
  w.angular = 0.0;
  Pose2 local_best;
  EXPECT_GE(score + 1e-9, CorrelativeSearch(field_, points, found, w, &local_best));
}

TEST_F(ScanMatcherTest, BranchAndBoundRejectsWhenNothingScoresEnough) {
  // A scan from the other end of the world does not fit this part of the map.
  const PointCloud2D points = ScanAt(Pose2(8.0, -4.0, 0.0));
  BranchAndBoundMatcher matcher(field_, 6);
  Pose2 found;
  double score = 0.0;
  EXPECT_FALSE(matcher.Match(points, Pose2(-6.0, 4.0, 0.0), 1.0, 0.2, 0.7, &found, &score));
}

TEST(MaxPyramidTest, LevelsBoundTheirBlocks) {
  Grid2D<uint8_t> g(0.05, 0);
  g.Resize(0, 0, 9, 7);
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 9; ++x) g.At(x, y) = static_cast<uint8_t>((x * 37 + y * 11) % 251);
  MaxPyramid p(g, 4);
  for (int l = 0; l < 4; ++l) {
    const int b = 1 << l;
    for (int cy = -b; cy < 8; ++cy) {
      for (int cx = -b; cx < 10; ++cx) {
        uint8_t expect = 0;
        for (int y = cy; y < cy + b; ++y)
          for (int x = cx; x < cx + b; ++x) expect = std::max(expect, g.Get(x, y));
        ASSERT_EQ(p.Get(l, cx, cy), expect) << "level " << l << " at " << cx << "," << cy;
      }
    }
  }
}

}  // namespace
}  // namespace slam
}  // namespace iana_slam_cpp
