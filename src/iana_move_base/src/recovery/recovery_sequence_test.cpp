#include "iana_move_base/recovery/recovery_sequence.h"

#include <gtest/gtest.h>

#include <cmath>

namespace iana_move_base {
namespace {

TEST(RecoverySequence, MoveBaseDefaultOrderThenExhausted) {
  RecoverySequence seq{RecoveryConfig()};
  RecoveryStep s;
  ASSERT_TRUE(seq.Next(&s));
  EXPECT_EQ(s.kind, RecoveryKind::kConservativeReset);
  EXPECT_DOUBLE_EQ(s.reset_distance, 3.0);
  ASSERT_TRUE(seq.Next(&s));
  EXPECT_EQ(s.kind, RecoveryKind::kRotate);
  ASSERT_TRUE(seq.Next(&s));
  EXPECT_EQ(s.kind, RecoveryKind::kAggressiveReset);
  EXPECT_DOUBLE_EQ(s.reset_distance, 0.8);
  ASSERT_TRUE(seq.Next(&s));
  EXPECT_EQ(s.kind, RecoveryKind::kRotate);
  EXPECT_FALSE(seq.Next(&s));
  EXPECT_FALSE(seq.Next(&s));
  seq.Reset();  // progress again: start over
  ASSERT_TRUE(seq.Next(&s));
  EXPECT_EQ(s.kind, RecoveryKind::kConservativeReset);
}

TEST(RecoverySequence, NoRotationsWhenNotAllowed) {
  RecoveryConfig c;
  c.clearing_rotation_allowed = false;
  RecoverySequence seq(c);
  RecoveryStep s;
  ASSERT_TRUE(seq.Next(&s));
  EXPECT_EQ(s.kind, RecoveryKind::kConservativeReset);
  ASSERT_TRUE(seq.Next(&s));
  EXPECT_EQ(s.kind, RecoveryKind::kAggressiveReset);
  EXPECT_FALSE(seq.Next(&s));
}

TEST(RecoverySequence, DisabledMeansAbortAtOnce) {
  RecoveryConfig c;
  c.recovery_behavior_enabled = false;
  RecoverySequence seq(c);
  RecoveryStep s;
  EXPECT_FALSE(seq.Next(&s));
}

TEST(RotateInPlace, TurnsExactlyOnceAndSlowsDown) {
  RotateInPlace rot(1.0, 0.4, 3.2);
  double yaw = 2.5;
  rot.Start(yaw);
  double last_w = 1.0;
  int cycles = 0;
  while (!rot.done() && cycles < 1000) {
    const double w = rot.Update(yaw);
    if (rot.done()) break;
    EXPECT_GE(w, 0.4);
    EXPECT_LE(w, 1.0);
    if (rot.turned() > 5.9) EXPECT_LE(w, last_w + 1e-9);  // decelerating into the end of the turn
    last_w = w;
    yaw = std::atan2(std::sin(yaw + w * 0.05), std::cos(yaw + w * 0.05));  // 20 Hz
    ++cycles;
  }
  EXPECT_TRUE(rot.done());
  EXPECT_GE(rot.turned(), 2.0 * M_PI);
  EXPECT_LT(rot.turned(), 2.0 * M_PI + 0.06);
}

TEST(RotateInPlace, TurningBackDoesNotCount) {
  RotateInPlace rot(1.0, 0.4, 3.2);
  rot.Start(0.0);
  rot.Update(0.5);
  rot.Update(0.0);  // pushed back
  EXPECT_NEAR(rot.turned(), 0.0, 1e-12);
  EXPECT_FALSE(rot.done());
}

}  // namespace
}  // namespace iana_move_base
