#include <gtest/gtest.h>

#include "surena_gait.hpp"
#include "walk_planner/footstep_plan.hpp"

namespace walk_planner {
namespace {

constexpr double kTol_m = 1e-12;

TEST(FootstepPlan, DefaultWalkAlternatesFromTheLeftAndEndsSideBySide) {
  const GaitConfig config = test::surena_gait();
  const FootstepPlan plan(config);
  ASSERT_EQ(plan.size(), 10u);
  for (std::size_t k = 0; k < plan.size(); ++k) {
    const Footstep& step = plan.step(k);
    EXPECT_EQ(step.swing_foot, k % 2 == 0 ? Foot::kLeft : Foot::kRight) << "step " << k;
    const double lateral_m = step.swing_foot == Foot::kLeft ? config.step_width_m : -config.step_width_m;
    EXPECT_NEAR(step.swing_to_xy.y() - step.stance_xy.y(), lateral_m, kTol_m) << "step " << k;
    const double forward_m = k + 1 == plan.size() ? 0.0 : config.step_length_m;
    EXPECT_NEAR(step.swing_to_xy.x() - step.stance_xy.x(), forward_m, kTol_m) << "step " << k;
    EXPECT_EQ(step.is_final, k + 1 == plan.size());
  }
  // Initial stance side by side at x = 0, final stance side by side at 9 * L.
  EXPECT_NEAR(plan.step(0).swing_from_xy.x(), 0.0, kTol_m);
  EXPECT_NEAR(plan.step(0).swing_from_xy.y(), 0.5 * config.step_width_m, kTol_m);
  EXPECT_NEAR(plan.step(0).stance_xy.y(), -0.5 * config.step_width_m, kTol_m);
  const Eigen::Vector2d left = plan.foot_before_step_xy(plan.size(), Foot::kLeft);
  const Eigen::Vector2d right = plan.foot_before_step_xy(plan.size(), Foot::kRight);
  EXPECT_NEAR(left.x(), 9 * config.step_length_m, kTol_m);
  EXPECT_NEAR(right.x(), 9 * config.step_length_m, kTol_m);
  EXPECT_NEAR(left.y() - right.y(), config.step_width_m, kTol_m);
  EXPECT_NEAR(plan.final_midpoint_xy().y(), 0.0, kTol_m);
}

TEST(FootstepPlan, AHalfFirstStepShiftsEveryLaterFootstepByHalfAStep) {
  GaitConfig config = test::surena_gait();
  config.first_step_fraction = 0.5;
  const FootstepPlan plan(config);
  ASSERT_EQ(plan.size(), 10u);
  EXPECT_NEAR(plan.step(0).swing_to_xy.x(), 0.5 * config.step_length_m, kTol_m);
  for (std::size_t k = 1; k + 1 < plan.size(); ++k) {
    EXPECT_NEAR(plan.step(k).swing_to_xy.x() - plan.step(k).stance_xy.x(), config.step_length_m, kTol_m) << k;
  }
  EXPECT_NEAR(plan.final_midpoint_xy().x(), 8.5 * config.step_length_m, kTol_m);
  // A replan from a later step keeps the half first step.
  FootstepPlan replanned = plan;
  replanned.regenerate_from(3, config.step_length_m, false);
  EXPECT_NEAR(replanned.final_midpoint_xy().x(), 8.5 * config.step_length_m, kTol_m);
}

TEST(FootstepPlan, EachStepStartsWhereThePreviousLeftTheFeet) {
  const FootstepPlan plan(test::surena_gait());
  for (std::size_t k = 1; k < plan.size(); ++k) {
    const Footstep& previous = plan.step(k - 1);
    const Footstep& step = plan.step(k);
    EXPECT_TRUE(step.stance_xy.isApprox(previous.swing_to_xy)) << "step " << k;
    EXPECT_TRUE(step.swing_from_xy.isApprox(previous.stance_xy)) << "step " << k;
  }
}

TEST(FootstepPlan, RightFirstSwingMirrorsTheStart) {
  GaitConfig config = test::surena_gait();
  config.first_swing = Foot::kRight;
  const FootstepPlan plan(config);
  EXPECT_EQ(plan.step(0).swing_foot, Foot::kRight);
  EXPECT_NEAR(plan.step(0).stance_xy.y(), 0.5 * config.step_width_m, kTol_m);
}

TEST(FootstepPlan, RegenerateChangesOnlyLaterSteps) {
  const GaitConfig config = test::surena_gait();
  FootstepPlan plan(config);
  const FootstepPlan original(config);
  plan.regenerate_from(4, 0.1, false);
  ASSERT_EQ(plan.size(), original.size());
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_TRUE(plan.step(k).swing_to_xy.isApprox(original.step(k).swing_to_xy)) << "step " << k;
  }
  EXPECT_NEAR(plan.step(4).swing_to_xy.x() - plan.step(4).stance_xy.x(), 0.1, kTol_m);
  EXPECT_NEAR(plan.step(4).stance_xy.x(), original.step(4).stance_xy.x(), kTol_m);
}

TEST(FootstepPlan, StopMakesTheGivenStepTheFinalOne) {
  FootstepPlan plan(test::surena_gait());
  plan.regenerate_from(3, 0.25, true);
  ASSERT_EQ(plan.size(), 4u);
  EXPECT_TRUE(plan.step(3).is_final);
  EXPECT_NEAR(plan.step(3).swing_to_xy.x(), plan.step(3).stance_xy.x(), kTol_m);
  plan.regenerate_from(7, 0.25, true);  // past the end: no-op
  EXPECT_EQ(plan.size(), 4u);
}

}  // namespace
}  // namespace walk_planner
