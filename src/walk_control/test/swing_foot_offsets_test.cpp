#include "walk_control/swing_foot_offsets.hpp"

#include <gtest/gtest.h>

namespace walk_control {
namespace {

constexpr std::size_t kR = 0;
const PerFoot<bool> kRightSwings{true, false};
const PerFoot<bool> kDoubleSupport{false, false};

TEST(SwingFootOffsets, ASwingFootRampsFromItsLiftOffOffsetToTheWantedOne) {
  SwingFootOffsets offsets;
  offsets.move_swing_foot(kR, {0.02, 0.0}, 0.25, 0.5);  // smoothstep(0.5): half way
  EXPECT_NEAR(offsets.offset_m()[kR].x(), 0.01, 1e-12);
  offsets.end_tick(kRightSwings);
  offsets.move_swing_foot(kR, {0.02, 0.0}, 0.5, 0.5);
  EXPECT_NEAR(offsets.offset_m()[kR].x(), 0.02, 1e-12);
  EXPECT_EQ(offsets.offset_m()[1], Eigen::Vector2d::Zero());
}

TEST(SwingFootOffsets, TheNextSwingStartsFromWhereTheLandedFootStood) {
  SwingFootOffsets offsets;
  offsets.move_swing_foot(kR, {0.02, -0.01}, 1.0, 0.5);
  offsets.end_tick(kRightSwings);
  offsets.end_tick(kDoubleSupport);  // landed: the offset stays
  EXPECT_NEAR(offsets.offset_m()[kR].x(), 0.02, 1e-12);
  offsets.move_swing_foot(kR, {0.0, 0.0}, 0.0, 0.5);  // the next lift-off
  EXPECT_NEAR(offsets.offset_m()[kR].y(), -0.01, 1e-12);
  EXPECT_NEAR(offsets.at_lift_off_m(kR).x(), 0.02, 1e-12);
}

TEST(SwingFootOffsets, ScaleAndResetActOnBothFeet) {
  SwingFootOffsets offsets;
  offsets.move_swing_foot(kR, {0.02, 0.0}, 1.0, 0.5);
  offsets.move_swing_foot(1, {0.0, 0.04}, 1.0, 0.5);
  offsets.scale(0.5);
  EXPECT_NEAR(offsets.offset_m()[kR].x(), 0.01, 1e-12);
  EXPECT_NEAR(offsets.offset_m()[1].y(), 0.02, 1e-12);
  offsets.reset();
  EXPECT_EQ(offsets.offset_m()[kR], Eigen::Vector2d::Zero());
  EXPECT_EQ(offsets.at_lift_off_m(kR), Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace walk_control
