#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "pattern_checks.hpp"
#include "surena_gait.hpp"
#include "walk_planner/walking_pattern.hpp"

namespace walk_planner {
namespace {

constexpr double kJumpTol_m = 1e-4;
constexpr double kRecursionTol_m = 1e-6;

WalkingPattern walking() {
  WalkingPattern pattern{test::surena_gait()};
  EXPECT_EQ(pattern.start(0.0), CommandStatus::kAccepted);
  return pattern;
}

/// Both patterns give the same sample (bit for bit: the kept segments are the same) on [from, to).
void expect_identical_on(const WalkingPattern& a, const WalkingPattern& b, double from_s, double to_s) {
  int compared = 0;
  for (double t = from_s; t < to_s; t += 1e-3, ++compared) {
    const GaitSample x = a.sample(t);
    const GaitSample y = b.sample(t);
    ASSERT_EQ(x.phase, y.phase) << "t = " << t;
    ASSERT_EQ(x.step_index, y.step_index) << "t = " << t;
    ASSERT_EQ(x.com_position, y.com_position) << "t = " << t;
    ASSERT_EQ(x.com_velocity, y.com_velocity) << "t = " << t;
    ASSERT_EQ(x.dcm_xy, y.dcm_xy) << "t = " << t;
    ASSERT_EQ(x.zmp_xy, y.zmp_xy) << "t = " << t;
    ASSERT_EQ(x.left_ankle.position, y.left_ankle.position) << "t = " << t;
    ASSERT_EQ(x.right_ankle.position, y.right_ankle.position) << "t = " << t;
    ASSERT_EQ(x.desired_forces.left_n, y.desired_forces.left_n) << "t = " << t;
  }
  EXPECT_GT(compared, 0);
}

void expect_continuous_and_supported(const WalkingPattern& pattern) {
  EXPECT_LT(test::max_jump_at_boundaries(pattern, test::zmp_of), kJumpTol_m);
  EXPECT_LT(test::max_jump_at_boundaries(pattern, test::com_of), kJumpTol_m);
  EXPECT_LT(test::max_jump_at_boundaries(pattern, test::dcm_of), kJumpTol_m);
  EXPECT_LT(test::max_jump_at_boundaries(pattern, test::ankles_of), kJumpTol_m);
  EXPECT_LT(test::first_zmp_outside_support_s(pattern, 0.005), 0.0);
}

void expect_recursion_holds_from(const WalkingPattern& pattern, std::size_t first_step) {
  const DcmPlanner& dcm = pattern.dcm_planner();
  const std::size_t n = pattern.footsteps().size();
  EXPECT_LT(
      (dcm.recursion(static_cast<int>(n - 1)).dcm_end_of_step_xy - pattern.footsteps().final_midpoint_xy()).norm(),
      kRecursionTol_m);
  for (std::size_t k = first_step; k < n; ++k) {
    const StepRecursion& r = dcm.recursion(static_cast<int>(k));
    EXPECT_LT((r.vrp_xy - pattern.footsteps().step(k).stance_xy).norm(), 1e-12) << k;
    EXPECT_LT(
        (dcm.evaluate(pattern.timeline().single_support_begin_s(k)).dcm_xy - r.dcm_single_support_begin_xy).norm(),
        kRecursionTol_m)
        << k;
    if (k + 1 < n) {
      const StepRecursion& next = dcm.recursion(static_cast<int>(k + 1));
      const Eigen::Vector2d expected = next.vrp_xy + std::exp(-dcm.omega() * (next.end_of_step_s - r.end_of_step_s)) *
                                                         (next.dcm_end_of_step_xy - next.vrp_xy);
      EXPECT_LT((r.dcm_end_of_step_xy - expected).norm(), kRecursionTol_m) << k;
    }
  }
}

TEST(WalkCommand, StepLengthChangeInSingleSupportReplansOnlyLaterSteps) {
  const WalkingPattern before = walking();
  WalkingPattern after = before;
  const double now_s = 0.5 * (before.timeline().single_support_begin_s(3) + before.timeline().single_support_end_s(3));
  ASSERT_EQ(after.set_step_length(now_s, 0.15), CommandStatus::kAccepted);

  expect_identical_on(before, after, 0.0, before.timeline().single_support_end_s(3));
  for (std::size_t k = 0; k <= 3; ++k) {
    EXPECT_EQ(after.footsteps().step(k).swing_to_xy, before.footsteps().step(k).swing_to_xy) << k;
  }
  ASSERT_EQ(after.footsteps().size(), before.footsteps().size());
  for (std::size_t k = 4; k + 1 < after.footsteps().size(); ++k) {
    const Footstep& s = after.footsteps().step(k);
    EXPECT_NEAR(s.swing_to_xy.x() - s.stance_xy.x(), 0.15, 1e-12) << k;
  }
  expect_continuous_and_supported(after);
  expect_recursion_holds_from(after, 4);
  const GaitSample end = after.sample(after.dcm_planner().motion_end_s() + 0.1);
  EXPECT_TRUE(end.walking_finished);
  EXPECT_LT((end.com_position.head<2>() - after.footsteps().final_midpoint_xy()).norm(), 1e-6);
}

TEST(WalkCommand, StepLengthChangeInDoubleSupportSparesTheStepBeingEntered) {
  const WalkingPattern before = walking();
  WalkingPattern after = before;
  const double now_s = before.timeline().single_support_end_s(2) + 0.05;  // transfer into step 3
  ASSERT_EQ(after.sample(now_s).phase, PatternPhase::kDoubleSupport);
  ASSERT_EQ(after.set_step_length(now_s, 0.3), CommandStatus::kAccepted);
  expect_identical_on(before, after, 0.0, before.timeline().single_support_end_s(3));
  EXPECT_EQ(after.footsteps().step(3).swing_to_xy, before.footsteps().step(3).swing_to_xy);
  const Footstep& changed = after.footsteps().step(4);
  EXPECT_NEAR(changed.swing_to_xy.x() - changed.stance_xy.x(), 0.3, 1e-12);
  expect_continuous_and_supported(after);
  expect_recursion_holds_from(after, 4);
}

TEST(WalkCommand, StopMakesTheNextStepTheFinalOne) {
  const WalkingPattern before = walking();
  WalkingPattern after = before;
  const double now_s = before.timeline().single_support_begin_s(3) + 0.2;
  ASSERT_EQ(after.stop(now_s), CommandStatus::kAccepted);
  expect_identical_on(before, after, 0.0, before.timeline().single_support_end_s(3));
  ASSERT_EQ(after.footsteps().size(), 5u);
  EXPECT_TRUE(after.footsteps().step(4).is_final);
  expect_continuous_and_supported(after);
  expect_recursion_holds_from(after, 4);
  const Eigen::Vector2d middle = after.footsteps().final_midpoint_xy();
  EXPECT_NEAR(middle.x(), 4 * after.config().step_length_m, 1e-12);
  const GaitSample end = after.sample(after.dcm_planner().motion_end_s() + 0.1);
  EXPECT_TRUE(end.walking_finished);
  EXPECT_LT((end.com_position.head<2>() - middle).norm(), 1e-6);
  EXPECT_LT(end.com_velocity.norm(), 1e-6);
  // A step-length change after the stop keeps the stop.
  EXPECT_EQ(after.set_step_length(now_s + 0.1, 0.1), CommandStatus::kAccepted);
  EXPECT_EQ(after.footsteps().size(), 5u);
}

TEST(WalkCommand, StopInDoubleSupportFinishesTheStepBeingEntered) {
  WalkingPattern pattern = walking();
  const double now_s = pattern.timeline().single_support_end_s(5) + 0.02;
  ASSERT_EQ(pattern.stop(now_s), CommandStatus::kAccepted);
  ASSERT_EQ(pattern.footsteps().size(), 8u);  // step 6 keeps its length, step 7 brings the feet together
  EXPECT_FALSE(pattern.footsteps().step(6).is_final);
  EXPECT_TRUE(pattern.footsteps().step(7).is_final);
  expect_continuous_and_supported(pattern);
}

TEST(WalkCommand, CommandsWithNothingLeftToChangeAreRefused) {
  WalkingPattern pattern = walking();
  const double last_step_s = pattern.timeline().single_support_begin_s(9) + 0.1;
  EXPECT_EQ(pattern.stop(last_step_s), CommandStatus::kNothingLeftToChange);
  EXPECT_EQ(pattern.set_step_length(last_step_s, 0.2), CommandStatus::kNothingLeftToChange);
  EXPECT_EQ(pattern.stop(pattern.dcm_planner().motion_end_s() + 1.0), CommandStatus::kNothingLeftToChange);
  EXPECT_EQ(pattern.footsteps().size(), 10u);
}

TEST(WalkCommand, StatusesOfStartStopAndLength) {
  WalkingPattern pattern{test::surena_gait()};
  EXPECT_EQ(pattern.stop(1.0), CommandStatus::kNotWalking);
  EXPECT_EQ(pattern.set_step_length(1.0, std::numeric_limits<double>::quiet_NaN()), CommandStatus::kInvalidStepLength);
  EXPECT_EQ(pattern.set_step_length(1.0, 0.5), CommandStatus::kInvalidStepLength);
  EXPECT_EQ(pattern.set_step_length(1.0, -0.01), CommandStatus::kInvalidStepLength);
  // Before the start the length applies to the whole walk.
  EXPECT_EQ(pattern.set_step_length(1.0, 0.2), CommandStatus::kAccepted);
  EXPECT_NEAR(pattern.footsteps().step(0).swing_to_xy.x(), 0.2, 1e-12);
  EXPECT_EQ(pattern.start(1.0), CommandStatus::kAccepted);
  EXPECT_EQ(pattern.start(1.5), CommandStatus::kAlreadyWalking);
  EXPECT_STREQ(to_string(CommandStatus::kAlreadyWalking), "already walking");
}

TEST(WalkCommand, StopBeforeTheWalkBeginsCancelsIt) {
  WalkingPattern pattern{test::surena_gait()};
  ASSERT_EQ(pattern.start(0.5), CommandStatus::kAccepted);  // walk waits for the lowering (2 s)
  const GaitSample before = pattern.sample(1.0);
  ASSERT_EQ(pattern.stop(1.0), CommandStatus::kAccepted);
  EXPECT_FALSE(pattern.has_started());
  EXPECT_EQ(pattern.sample(1.0).com_position, before.com_position);
  EXPECT_EQ(pattern.sample(4.0).phase, PatternPhase::kStanding);
  EXPECT_FALSE(pattern.sample(4.0).walking_finished);
  EXPECT_EQ(pattern.start(5.0), CommandStatus::kAccepted);
  EXPECT_EQ(pattern.sample(5.1).phase, PatternPhase::kDoubleSupport);
}

TEST(WalkCommand, RepeatedCommandsEveryStepStayContinuous) {
  WalkingPattern pattern = walking();
  const double lengths_m[] = {0.2, 0.3, 0.1, 0.0, 0.25, 0.35};
  for (std::size_t k = 0; k < 6; ++k) {
    const double now_s = pattern.timeline().single_support_begin_s(k) + 0.3;
    const GaitSample before = pattern.sample(now_s);
    ASSERT_EQ(pattern.set_step_length(now_s, lengths_m[k]), CommandStatus::kAccepted) << k;
    EXPECT_EQ(pattern.sample(now_s).zmp_xy, before.zmp_xy) << k;
    EXPECT_EQ(pattern.sample(now_s).com_position, before.com_position) << k;
  }
  expect_continuous_and_supported(pattern);
  expect_recursion_holds_from(pattern, 6);
}

}  // namespace
}  // namespace walk_planner
