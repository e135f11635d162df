#include "walk_control/step_adjuster.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"

namespace walk_control {
namespace {

using test::kDt;
using test::kL;
using test::kR;

StepAdjusterParams on() {
  StepAdjusterParams params;
  params.gain = 1.0;
  params.deadband_m = 0.01;
  return params;
}

StepAdjusterInput right_swing(double progress, const Eigen::Vector2d& error, double yaw_rad = 0.0) {
  StepAdjusterInput input;
  input.plan.in_air = {true, false};
  input.plan.swing_progress = progress;
  input.planned_yaw_rad = {yaw_rad, yaw_rad};
  input.dcm_error_m = error;
  return input;
}

TEST(StepAdjuster, GainZeroMovesNothing) {
  StepAdjuster adjuster;
  EXPECT_EQ(adjuster.update(right_swing(0.9, {0.1, -0.1}), kDt)[kR], Eigen::Vector2d::Zero());
}

TEST(StepAdjuster, AnErrorWithinTheDeadbandMovesNothing) {
  StepAdjuster adjuster(on());
  EXPECT_EQ(adjuster.update(right_swing(0.9, {0.008, -0.009}), kDt)[kR], Eigen::Vector2d::Zero());
}

TEST(StepAdjuster, TheSwingFootMovesByTheErrorBeyondTheDeadband) {
  StepAdjuster adjuster(on());
  const auto& offset = adjuster.update(right_swing(0.9, {0.03, -0.025}), kDt);
  EXPECT_NEAR(offset[kR].x(), 0.02, 1e-12);
  EXPECT_NEAR(offset[kR].y(), -0.015, 1e-12);
  EXPECT_EQ(offset[kL], Eigen::Vector2d::Zero());
}

TEST(StepAdjuster, InwardIsBoundedMoreTightlyThanOutward) {
  StepAdjuster inward(on());
  EXPECT_NEAR(inward.update(right_swing(0.9, {0.0, 0.2}), kDt)[kR].y(), on().max_inward_m, 1e-12);
  StepAdjuster outward(on());
  EXPECT_NEAR(outward.update(right_swing(0.9, {0.0, -0.2}), kDt)[kR].y(), -on().max_outward_m, 1e-12);
}

TEST(StepAdjuster, TheBoundsHoldInTheFootsHeadingFrame) {
  StepAdjuster adjuster(on());  // walking along +y: the right foot's outward is +x
  const auto& offset = adjuster.update(right_swing(0.9, {0.2, 0.0}, 0.5 * M_PI), kDt);
  EXPECT_NEAR(offset[kR].x(), on().max_outward_m, 1e-12);
  EXPECT_NEAR(offset[kR].y(), 0.0, 1e-12);
}

TEST(StepAdjuster, TheOffsetRampsInFromLiftOff) {
  StepAdjuster adjuster(on());
  EXPECT_NEAR(adjuster.update(right_swing(0.0, {0.03, 0.0}), kDt)[kR].x(), 0.0, 1e-12);
  const double middle = adjuster.update(right_swing(0.125, {0.03, 0.0}), kDt)[kR].x();
  EXPECT_GT(middle, 0.0);
  EXPECT_LT(middle, 0.02);
}

TEST(StepAdjuster, ALandedFootKeepsItsOffsetThroughItsStanceAndDoubleSupport) {
  StepAdjuster adjuster(on());
  adjuster.update(right_swing(1.0, {0.0, -0.03}), kDt);
  StepAdjusterInput left_swing;
  left_swing.plan.in_air = {false, true};
  left_swing.plan.swing_progress = 0.7;
  EXPECT_NEAR(adjuster.update(left_swing, kDt)[kR].y(), -0.02, 1e-12);
  StepAdjusterInput both;
  both.dcm_error_m = {0.0, -0.3};
  EXPECT_NEAR(adjuster.update(both, kDt)[kR].y(), -0.02, 1e-12);
}

TEST(StepAdjuster, DisabledTheOffsetsDecay) {
  StepAdjuster adjuster(on());
  const double before = adjuster.update(right_swing(1.0, {0.0, -0.03}), kDt)[kR].y();
  auto input = right_swing(1.0, {0.0, -0.03});
  input.enabled = false;
  EXPECT_NEAR(adjuster.update(input, kDt)[kR].y(), before * std::exp(-kDt / on().decay_time_s), 1e-12);
}

TEST(StepAdjuster, ANonFiniteErrorKeepsTheLiftOffOffset) {
  StepAdjuster adjuster(on());
  EXPECT_EQ(adjuster.update(right_swing(0.9, {std::nan(""), 0.0}), kDt)[kR], Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace walk_control
