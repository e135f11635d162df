#include "walk_control/bump_foot_length_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"

namespace walk_control {
namespace {

using test::kDt;
using test::kL;
using test::kR;

/// Right foot in stance, left swinging down, commanded left sole height and measured left distance.
BumpFootLengthInput left_swing_descending(double commanded_m, double measured_m) {
  BumpFootLengthInput in;
  in.support_state = SupportState{Support::kRightFoot, true};
  in.commanded_sole_height_m = {0.0, commanded_m};
  in.bump[kR] = test::geometry().estimate(test::flat_reading(0.0));
  in.bump[kL] = test::geometry().estimate(test::flat_reading(measured_m));
  return in;
}

TEST(BumpFootLengthController, GainIsThePaperCountGainInSi) {
  const BumpFootLengthParams p;
  EXPECT_DOUBLE_EQ(p.kp_per_s, 14.0);  // 0.005 m/s per count * 2800 counts/m
  EXPECT_DOUBLE_EQ(p.kr_per_s, 1.0);
  // One count of height error (1/2800 m) must drive du at the paper's 0.005 m/s from rest.
  BumpFootLengthController c;
  const double one_count_m = 1.0 / bump_layout::kCountsPerMetre;
  const double dt = 1e-6;
  const auto out = c.update(left_swing_descending(0.010 + one_count_m, 0.010), dt);
  EXPECT_NEAR(out.du_m[kL] / dt, 0.005, 1e-8);
}

TEST(BumpFootLengthController, ObstacleCloserThanPlannedLiftsTheSwingFoot) {
  BumpFootLengthController c;
  BumpFootLengthOutput out;
  for (int k = 0; k < 10; ++k) out = c.update(left_swing_descending(0.010, 0.004), kDt);
  ASSERT_TRUE(out.active[kL]);
  EXPECT_GT(out.du_m[kL], 0.0);
  EXPECT_FALSE(out.active[kR]);
  EXPECT_DOUBLE_EQ(out.du_m[kR], 0.0);
}

TEST(BumpFootLengthController, GroundFartherThanPlannedLowersTheSwingFoot) {
  BumpFootLengthController c;
  const auto out = c.update(left_swing_descending(0.004, 0.012), kDt);
  EXPECT_LT(out.du_m[kL], 0.0);
}

TEST(BumpFootLengthController, ClosedLoopSettlesAtAFractionOfTheObstacle) {
  // The sole is commanded 1 cm above planned ground over an unseen 1.5 cm obstacle. The measured distance
  // follows the foot: d = commanded + du - obstacle. Steady state du = kp/(kp + kr) * obstacle.
  BumpFootLengthController c;
  const double commanded = 0.010, obstacle = 0.015;
  double du = 0.0;
  for (int k = 0; k < 400; ++k)
    du = c.update(left_swing_descending(commanded, commanded + du - obstacle), kDt).du_m[kL];
  EXPECT_NEAR(du, 14.0 / 15.0 * obstacle, 1e-5);
}

void expect_inactive_and_decaying(BumpFootLengthInput in, const char* why) {
  BumpFootLengthController c;
  double built = 0.0;
  for (int k = 0; k < 20; ++k) built = c.update(left_swing_descending(0.010, 0.004), kDt).du_m[kL];
  const auto out = c.update(in, kDt);
  EXPECT_FALSE(out.active[kL]) << why;
  EXPECT_NEAR(out.du_m[kL], built * std::exp(-1.0 * kDt), 1e-15) << why;
}

TEST(BumpFootLengthController, ActsOnlyOnTheDescendingSwingFootInSingleSupportInsideTravel) {
  auto in = left_swing_descending(0.010, 0.004);
  in.support_state.support = Support::kDouble;
  expect_inactive_and_decaying(in, "double support");
  in = left_swing_descending(0.010, 0.004);
  in.support_state.swing_descending = false;
  expect_inactive_and_decaying(in, "swing foot rising");
  in = left_swing_descending(0.010, 0.004);
  in.support_state.support = Support::kLeftFoot;  // the left foot is now the stance foot
  expect_inactive_and_decaying(in, "stance foot");
  in = left_swing_descending(0.010, 0.004);
  in.bump[kL] = test::geometry().estimate(BumpReading{});  // ground beyond 2 cm
  expect_inactive_and_decaying(in, "outside travel");
  in = left_swing_descending(0.010, 0.004);
  in.enabled = false;
  expect_inactive_and_decaying(in, "disabled");
}

// Beyond the paper: a swing foot that sags below its plan on the way up (the stance hip's deflection) or
// meets ground closer than planned is lifted in the rising half too; stance and double support stay out.
TEST(BumpFootLengthController, WholeSwingAlsoLiftsTheRisingSwingFoot) {
  BumpFootLengthParams params;
  params.whole_swing = 1.0;
  BumpFootLengthController c(params);
  auto in = left_swing_descending(0.010, 0.004);
  in.support_state.swing_descending = false;
  BumpFootLengthOutput out;
  for (int k = 0; k < 10; ++k) out = c.update(in, kDt);
  EXPECT_TRUE(out.active[kL]);
  EXPECT_GT(out.du_m[kL], 0.001);
  in.support_state.support = Support::kDouble;
  const double before = out.du_m[kL];
  out = c.update(in, kDt);
  EXPECT_FALSE(out.active[kL]) << "double support";
  EXPECT_LT(out.du_m[kL], before);
  EXPECT_FALSE(c.set_param("whole_swing", 0.0).has_value()) << "live";
  in.support_state.support = Support::kRightFoot;
  EXPECT_FALSE(c.update(in, kDt).active[kL]) << "the paper's law again: rising foot left alone";
}

TEST(BumpFootLengthController, LiftIsClamped) {
  BumpFootLengthController c;
  double du = 0.0;
  for (int k = 0; k < 1000; ++k) du = c.update(left_swing_descending(0.30, 0.0), kDt).du_m[kL];
  EXPECT_DOUBLE_EQ(du, BumpFootLengthParams{}.max_lift_m);
}

TEST(BumpFootLengthController, NonFiniteCommandIsRejected) {
  BumpFootLengthController c;
  const auto out = c.update(left_swing_descending(std::nan(""), 0.004), kDt);
  EXPECT_EQ(out.status, UpdateStatus::kRejectedInput);
  EXPECT_DOUBLE_EQ(out.du_m[kL], 0.0);
}

}  // namespace
}  // namespace walk_control
