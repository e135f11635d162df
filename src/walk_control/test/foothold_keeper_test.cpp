#include "walk_control/foothold_keeper.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"

namespace walk_control {
namespace {

using test::kDt;
using test::kL;
using test::kR;

FootholdKeeperParams on() {
  FootholdKeeperParams params;
  params.gain = 1.0;
  params.lateral_gain = 1.0;
  params.reference_time_s = 0.0;
  return params;
}

// Feet 0.2 m apart in y; the left one measured `landing_error` off its commanded place.
FootholdKeeperInput double_support(const Eigen::Vector2d& landing_error) {
  FootholdKeeperInput input;
  input.force_z_n = {300.0, 300.0};
  input.target_ankle_xy_m = {Eigen::Vector2d(0.0, -0.1), Eigen::Vector2d(0.25, 0.1)};
  input.measured_ankle_xy_m = {input.target_ankle_xy_m[kR], input.target_ankle_xy_m[kL] + landing_error};
  return input;
}

FootholdKeeperInput single_support(std::size_t swing, double progress) {
  FootholdKeeperInput input = double_support(Eigen::Vector2d::Zero());
  input.plan.in_air[swing] = true;
  input.plan.swing_progress = progress;
  input.force_z_n[swing] = 0.0;
  return input;
}

// Right stance (left swings), double support with the left foot landed `landing_error` off, then the
// right foot's swing to `progress`.
void walk_one_step(FootholdKeeper& keeper, const Eigen::Vector2d& landing_error, double progress) {
  keeper.update(single_support(kL, 0.5), kDt);
  for (int i = 0; i < 10; ++i) keeper.update(double_support(landing_error), kDt);
  keeper.update(single_support(kR, progress), kDt);
}

TEST(FootholdKeeper, GainZeroMovesNothing) {
  FootholdKeeperParams off;
  off.gain = 0.0;
  FootholdKeeper keeper(off);
  walk_one_step(keeper, {0.01, -0.02}, 1.0);
  EXPECT_EQ(keeper.offset_m()[kR], Eigen::Vector2d::Zero());
  EXPECT_EQ(keeper.reference_shift_m(), Eigen::Vector2d::Zero());
  EXPECT_NEAR(keeper.drift_m().x(), 0.01, 1e-12);  // measured all the same
}

TEST(FootholdKeeper, ALandingErrorBecomesTheDriftTheNextSwingTakesOut) {
  FootholdKeeper keeper(on());
  walk_one_step(keeper, {0.01, -0.02}, 1.0);
  EXPECT_NEAR(keeper.drift_m().x(), 0.01, 1e-12);
  EXPECT_NEAR(keeper.drift_m().y(), -0.02, 1e-12);
  EXPECT_NEAR(keeper.offset_m()[kR].x(), -0.01, 1e-12);
  EXPECT_NEAR(keeper.offset_m()[kR].y(), 0.02, 1e-12);
  EXPECT_NEAR(keeper.reference_shift_m().x(), -0.01, 1e-12);
  EXPECT_EQ(keeper.offset_m()[kL], Eigen::Vector2d::Zero());  // the landed foot stays where it is
}

TEST(FootholdKeeper, TheLandingErrorIsTheMedianOverTheDoubleSupport) {
  FootholdKeeper keeper(on());
  keeper.update(single_support(kL, 0.5), kDt);
  keeper.update(double_support({0.03, 0.0}), kDt);  // the impact
  for (int i = 0; i < 5; ++i) keeper.update(double_support({0.002, -0.01}), kDt);
  keeper.update(double_support({0.02, 0.01}), kDt);  // the rear foot's toe-off
  keeper.update(single_support(kR, 1.0), kDt);
  EXPECT_NEAR(keeper.drift_m().x(), 0.002, 1e-12);
  EXPECT_NEAR(keeper.drift_m().y(), -0.01, 1e-12);
}

TEST(FootholdKeeper, TheLateralShareIsTakenInTheWalkingDirectionsFrame) {
  auto params = on();
  params.lateral_gain = 0.0;
  FootholdKeeper along_x(params);
  walk_one_step(along_x, {0.01, -0.02}, 1.0);
  EXPECT_NEAR(along_x.offset_m()[kR].x(), -0.01, 1e-12);
  EXPECT_NEAR(along_x.offset_m()[kR].y(), 0.0, 1e-12);
  EXPECT_NEAR(along_x.reference_shift_m().y(), 0.0, 1e-12);
  params.lateral_gain = 0.5;
  FootholdKeeper along_y(params);  // walking along +y: lateral is x
  along_y.update(single_support(kL, 0.5), kDt);
  for (int i = 0; i < 10; ++i) along_y.update(double_support({0.01, -0.02}), kDt);
  auto input = single_support(kR, 1.0);
  input.heading_rad = 0.5 * M_PI;
  along_y.update(input, kDt);
  EXPECT_NEAR(along_y.offset_m()[kR].x(), -0.005, 1e-12);
  EXPECT_NEAR(along_y.offset_m()[kR].y(), 0.02, 1e-12);
}

TEST(FootholdKeeper, TheSwingFootLeavesItsLiftOffOffsetGradually) {
  FootholdKeeper keeper(on());
  walk_one_step(keeper, {0.02, 0.0}, 0.0);
  EXPECT_NEAR(keeper.offset_m()[kR].x(), 0.0, 1e-12);
  keeper.update(single_support(kR, 0.25), kDt);
  EXPECT_NEAR(keeper.offset_m()[kR].x(), -0.01, 1e-12);  // smoothstep(0.5) of the way
}

TEST(FootholdKeeper, TheReferenceShiftFollowsTheDriftSmoothly) {
  auto params = on();
  params.reference_time_s = 0.1;
  FootholdKeeper keeper(params);
  walk_one_step(keeper, {0.02, 0.0}, 1.0);
  EXPECT_NEAR(keeper.reference_shift_m().x(), -0.02 * kDt / (0.1 + kDt), 1e-12);
  for (int i = 0; i < 200; ++i) keeper.update(single_support(kR, 1.0), kDt);
  EXPECT_NEAR(keeper.reference_shift_m().x(), -0.02, 1e-5);
}

TEST(FootholdKeeper, ALoadedSwingFootFreezes) {
  FootholdKeeper keeper(on());
  walk_one_step(keeper, {0.02, 0.0}, 0.25);  // half way to -0.02
  auto landed_early = single_support(kR, 1.0);
  landed_early.force_z_n[kR] = 200.0;
  EXPECT_NEAR(keeper.update(landed_early, kDt)[kR].x(), -0.01, 1e-12);
}

TEST(FootholdKeeper, TheDriftAddsUpOverStepsWithinItsBound) {
  FootholdKeeper keeper(on());
  for (int step = 0; step < 30; ++step) walk_one_step(keeper, {0.004, 0.0}, 1.0);
  EXPECT_NEAR(keeper.drift_m().x(), on().max_offset_m, 1e-12);
  EXPECT_NEAR(keeper.offset_m()[kR].x(), -on().max_offset_m, 1e-12);
}

TEST(FootholdKeeper, AnUnloadedOrNanDoubleSupportMeasuresNothing) {
  FootholdKeeper keeper(on());
  keeper.update(single_support(kL, 0.5), kDt);
  auto light = double_support({0.01, 0.0});
  light.force_z_n[kL] = 50.0;
  keeper.update(light, kDt);
  auto nan = double_support({std::nan(""), 0.0});
  keeper.update(nan, kDt);
  keeper.update(single_support(kR, 1.0), kDt);
  EXPECT_EQ(keeper.drift_m(), Eigen::Vector2d::Zero());
}

TEST(FootholdKeeper, AfterADisabledStretchTheNextLandingIsMeasuredFromTheFootThatStood) {
  FootholdKeeper keeper(on());
  auto disabled = single_support(kL, 0.5);  // right stance
  disabled.enabled = false;
  keeper.update(disabled, kDt);
  disabled = single_support(kR, 0.5);  // left stance, still disabled
  disabled.enabled = false;
  keeper.update(disabled, kDt);
  for (int i = 0; i < 10; ++i) keeper.update(double_support({0.01, 0.0}), kDt);  // the right foot lands
  keeper.update(single_support(kL, 0.5), kDt);
  EXPECT_NEAR(keeper.drift_m().x(), -0.01, 1e-12);  // right relative to left: the left reads 1 cm ahead
}

TEST(FootholdKeeper, DisabledItFades) {
  FootholdKeeper keeper(on());
  walk_one_step(keeper, {0.02, 0.0}, 1.0);
  auto input = single_support(kR, 1.0);
  input.enabled = false;
  for (int i = 0; i < 400; ++i) keeper.update(input, kDt);  // 2 s, about 7 time constants
  EXPECT_LT(keeper.offset_m()[kR].norm(), 0.02 * 0.01);
  EXPECT_LT(keeper.drift_m().norm(), 0.02 * 0.01);
}

}  // namespace
}  // namespace walk_control
