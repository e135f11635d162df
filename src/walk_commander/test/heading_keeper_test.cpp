// The heading keeper: a spun stance foot's swing partner lands on the plan; corrections fade and hold.
#include "walk_commander/heading_keeper.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace walk_commander {
namespace {

constexpr double kDt = 0.005;
constexpr std::size_t kRight = 0;
constexpr std::size_t kLeft = 1;

GaitTarget planned() {
  GaitTarget t;
  t.ankle[kRight].position_in_world = {0.0, -0.1, 0.055};
  t.ankle[kLeft].position_in_world = {0.25, 0.1, 0.07};
  return t;
}

walk_control::PlannedContact left_swing(double progress) {
  walk_control::PlannedContact plan;
  plan.in_air[kLeft] = true;
  plan.swing_progress = progress;
  return plan;
}

HeadingKeeper enabled() {
  HeadingKeeperConfig config;
  config.enabled = true;
  return HeadingKeeper(config);
}

TEST(HeadingKeeper, DisabledChangesNothing) {
  HeadingKeeper keeper;
  const GaitTarget out = keeper.apply(planned(), left_swing(0.8), {0.2, 0.0}, kDt);
  EXPECT_EQ(out.ankle[kLeft].position_in_world, planned().ankle[kLeft].position_in_world);
  EXPECT_EQ(keeper.stance_spin_rad(), 0.0);
}

// The right stance foot has spun +0.1 rad about its ankle: the IK's frame is turned with it, so the left
// target is turned by -0.1 about the right ankle, and the left foot lands where the plan puts it.
TEST(HeadingKeeper, TheSwingFootTakesTheStanceSpinOutOfItsTarget) {
  HeadingKeeper keeper = enabled();
  const double spin = 0.1;
  GaitTarget out;
  for (double progress = 0.0; progress <= 0.6; progress += 0.01)
    out = keeper.apply(planned(), left_swing(progress), {spin, 0.0}, kDt);
  EXPECT_NEAR(keeper.stance_spin_rad(), spin, 1e-12);
  const Eigen::Vector2d right = planned().ankle[kRight].position_in_world.head<2>();
  const Eigen::Vector2d left = planned().ankle[kLeft].position_in_world.head<2>();
  const Eigen::Vector2d expected = right + Eigen::Rotation2Dd(-spin) * (left - right);
  EXPECT_NEAR((out.ankle[kLeft].position_in_world.head<2>() - expected).norm(), 0.0, 1e-9);
  EXPECT_NEAR(out.ankle[kLeft].yaw_rad(), -spin, 1e-9);
  EXPECT_DOUBLE_EQ(out.ankle[kLeft].position_in_world.z(), 0.07) << "heights are not touched";
  EXPECT_NEAR(out.ankle[kRight].yaw_rad(), 0.0, 1e-12) << "the stance foot never follows its spin";
  // Ramped in: at the start of the swing the target is still the plan's.
  HeadingKeeper fresh = enabled();
  const GaitTarget first = fresh.apply(planned(), left_swing(0.0), {spin, 0.0}, kDt);
  EXPECT_NEAR((first.ankle[kLeft].position_in_world - planned().ankle[kLeft].position_in_world).norm(), 0.0, 1e-12);
}

// Half way through the ramp, 2 m from the world origin with a 0.2 rad spin: the swing foot's target is
// half way between the plan's and the corrected one (a blend about the origin would miss by 1 cm).
TEST(HeadingKeeper, TheRampMovesTheFootOnAStraightLineFarFromTheOrigin) {
  GaitTarget far = planned();
  for (auto& ankle : far.ankle) ankle.position_in_world.x() += 2.0;
  const double spin = 0.2;
  HeadingKeeper keeper = enabled();
  const GaitTarget half = keeper.apply(far, left_swing(0.25), {spin, 0.0}, kDt);  // smoothstep(0.5) = 0.5
  const Eigen::Vector2d right = far.ankle[kRight].position_in_world.head<2>();
  const Eigen::Vector2d left = far.ankle[kLeft].position_in_world.head<2>();
  const Eigen::Vector2d corrected = right + Eigen::Rotation2Dd(-spin) * (left - right);
  EXPECT_NEAR((half.ankle[kLeft].position_in_world.head<2>() - 0.5 * (left + corrected)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(half.ankle[kLeft].yaw_rad(), -0.5 * spin, 1e-9);
}

TEST(HeadingKeeper, HeldInDoubleSupportThenFadedInTheLandedFootsStance) {
  HeadingKeeper keeper = enabled();
  for (double progress = 0.0; progress <= 1.0; progress += 0.01)
    keeper.apply(planned(), left_swing(progress), {0.1, 0.0}, kDt);
  const double landed = keeper.correction_yaw_rad(kLeft);
  EXPECT_NEAR(landed, -0.1, 1e-9);
  for (int k = 0; k < 20; ++k) keeper.apply(planned(), walk_control::PlannedContact{}, {0.1, 0.0}, kDt);
  EXPECT_DOUBLE_EQ(keeper.correction_yaw_rad(kLeft), landed) << "double support holds";
  walk_control::PlannedContact right_swing;
  right_swing.in_air[kRight] = true;
  // The left foot now stands on the plan's heading (measured 0): its correction fades, and the right
  // swing foot's follows the shrinking frame turn.
  for (int k = 0; k < 300; ++k) {
    right_swing.swing_progress = k / 300.0;
    keeper.apply(planned(), right_swing, {0.1, 0.0}, kDt);
  }
  EXPECT_LT(std::abs(keeper.correction_yaw_rad(kLeft)), 0.01);
  EXPECT_LT(std::abs(keeper.stance_spin_rad()), 0.01);
}

TEST(HeadingKeeper, AnUnknownHeadingCorrectsNothingNew) {
  HeadingKeeper keeper = enabled();
  const GaitTarget out = keeper.apply(planned(), left_swing(0.8), {std::nan(""), 0.0}, kDt);
  EXPECT_TRUE(out.ankle[kLeft].position_in_world.allFinite());
  EXPECT_EQ(keeper.stance_spin_rad(), 0.0);
}

}  // namespace
}  // namespace walk_commander
