#include <cmath>

#include <gtest/gtest.h>

#include "pattern_checks.hpp"
#include "surena_gait.hpp"
#include "walk_planner/walking_pattern.hpp"

namespace walk_planner {
namespace {

using test::inside_sole;
using test::inside_support_polygon;
using test::max_jump_at_boundaries;

// A boundary is sampled at t +- 1e-6 s; the quantities are continuous, so a jump is at most their
// rate times 2e-6 s (ZMP rate < 5 m/s, CoM rate < 1 m/s here), far below these tolerances.
constexpr double kPositionJumpTol_m = 1e-4;
constexpr double kVelocityJumpTol_mps = 1e-3;

WalkingPattern walking(const GaitConfig& config = test::surena_gait()) {
  WalkingPattern pattern(config);
  EXPECT_EQ(pattern.start(0.0), CommandStatus::kAccepted);
  return pattern;
}

TEST(WalkingPattern, ZmpComDcmAndAnklesAreContinuousAtEveryPhaseBoundary) {
  const WalkingPattern pattern = walking();
  ASSERT_GT(test::phase_boundaries(pattern).size(), 20u);
  EXPECT_LT(max_jump_at_boundaries(pattern, test::zmp_of), kPositionJumpTol_m);
  EXPECT_LT(max_jump_at_boundaries(pattern, test::com_of), kPositionJumpTol_m);
  EXPECT_LT(max_jump_at_boundaries(pattern, test::dcm_of), kPositionJumpTol_m);
  EXPECT_LT(max_jump_at_boundaries(pattern, test::ankles_of), kPositionJumpTol_m);
  EXPECT_LT(max_jump_at_boundaries(pattern, test::com_velocity_of), kVelocityJumpTol_mps);
}

class SampledWalk : public ::testing::TestWithParam<double> {};

TEST_P(SampledWalk, ZmpStaysInTheStanceSoleAndStepsAreSmall) {
  const double dt_s = GetParam();
  const WalkingPattern pattern = walking();
  GaitSample previous = pattern.sample(0.0);
  int single_support_samples = 0;
  for (double t = dt_s; t < test::sweep_end_s(pattern); t += dt_s) {
    const GaitSample s = pattern.sample(t);
    const Eigen::Vector2d left = s.left_ankle.position.head<2>();
    const Eigen::Vector2d right = s.right_ankle.position.head<2>();
    if (s.phase == PatternPhase::kSingleSupport) {
      ++single_support_samples;
      const Eigen::Vector2d stance = s.support == Support::kLeftFoot ? left : right;
      ASSERT_TRUE(inside_sole(s.zmp_xy, stance)) << "t = " << t << " zmp " << s.zmp_xy.transpose();
      const AnklePose& stance_ankle = s.support == Support::kLeftFoot ? s.left_ankle : s.right_ankle;
      ASSERT_NEAR(stance_ankle.position.z(), pattern.config().ankle_height_m, 1e-12);
      ASSERT_LT(stance_ankle.velocity.norm(), 1e-12);
    } else {
      ASSERT_TRUE(inside_support_polygon(s.zmp_xy, left, right)) << "t = " << t;
    }
    // No jumps at the sampling rate: CoM moves < 1 m/s, ZMP < 5 m/s.
    ASSERT_LT((s.com_position - previous.com_position).norm(), 1.0 * dt_s) << "t = " << t;
    ASSERT_LT((s.zmp_xy - previous.zmp_xy).norm(), 5.0 * dt_s) << "t = " << t;
    ASSERT_NEAR(s.desired_forces.left_n + s.desired_forces.right_n,
                pattern.config().total_mass_kg * pattern.config().gravity_mps2, 1e-9);
    previous = s;
  }
  EXPECT_GT(single_support_samples, 0);
}

INSTANTIATE_TEST_SUITE_P(At200HzAnd1kHz, SampledWalk, ::testing::Values(0.005, 0.001));

TEST(WalkingPattern, PhasesFollowTheFootstepsInOrder) {
  const WalkingPattern pattern = walking();
  const StepTimeline& timeline = pattern.timeline();
  EXPECT_EQ(pattern.sample(0.5).phase, PatternPhase::kLowering);
  EXPECT_EQ(pattern.sample(timeline.walk_start_s() + 0.01).phase, PatternPhase::kDoubleSupport);
  for (std::size_t k = 0; k < pattern.footsteps().size(); ++k) {
    const double mid_s = 0.5 * (timeline.single_support_begin_s(k) + timeline.single_support_end_s(k));
    const GaitSample s = pattern.sample(mid_s);
    EXPECT_EQ(s.phase, PatternPhase::kSingleSupport) << k;
    EXPECT_EQ(s.step_index, static_cast<int>(k));
    EXPECT_NEAR(s.phase_progress, 0.5, 1e-9);
    const Support expected = k % 2 == 0 ? Support::kRightFoot : Support::kLeftFoot;  // left swings first
    EXPECT_EQ(s.support, expected) << k;
    const AnklePose& swing = expected == Support::kRightFoot ? s.left_ankle : s.right_ankle;
    EXPECT_NEAR(swing.position.z(), pattern.config().ankle_height_m + pattern.config().swing_height_m, 1e-12);
    const GaitSample transfer = pattern.sample(timeline.single_support_end_s(k) + 0.05);
    EXPECT_EQ(transfer.phase, PatternPhase::kDoubleSupport) << k;
    EXPECT_EQ(transfer.support, Support::kDouble);
  }
}

TEST(WalkingPattern, SwingFootLeavesAndLandsWithZeroVelocity) {
  const WalkingPattern pattern = walking();
  const StepTimeline& timeline = pattern.timeline();
  for (std::size_t k = 0; k < pattern.footsteps().size(); ++k) {
    const bool left_swings = pattern.footsteps().step(k).swing_foot == Foot::kLeft;
    for (const double t : {timeline.single_support_begin_s(k), timeline.single_support_end_s(k)}) {
      for (const double side : {-1e-6, 1e-6}) {
        const GaitSample s = pattern.sample(t + side);
        const AnklePose& swing = left_swings ? s.left_ankle : s.right_ankle;
        EXPECT_LT(swing.velocity.norm(), 1e-6) << "step " << k << " t " << t + side;
      }
    }
    // Touchdown at the planned foothold.
    const GaitSample landed = pattern.sample(timeline.single_support_end_s(k) + 1e-6);
    const AnklePose& foot = left_swings ? landed.left_ankle : landed.right_ankle;
    EXPECT_LT((foot.position.head<2>() - pattern.footsteps().step(k).swing_to_xy).norm(), 1e-9);
    EXPECT_NEAR(foot.position.z(), pattern.config().ankle_height_m, 1e-12);
  }
}

TEST(WalkingPattern, LowersTheComSmoothlyBeforeWalking) {
  WalkingPattern pattern{test::surena_gait()};  // not started: stands
  const GaitConfig& c = pattern.config();
  EXPECT_NEAR(pattern.sample(0.0).com_position.z(), c.initial_com_height_m, 1e-12);
  EXPECT_NEAR(pattern.sample(c.com_lowering_s).com_position.z(), c.com_height_m, 1e-12);
  EXPECT_NEAR(pattern.sample(0.0).com_velocity.z(), 0.0, 1e-12);
  EXPECT_NEAR(pattern.sample(c.com_lowering_s).com_velocity.z(), 0.0, 1e-12);
  EXPECT_LT(pattern.sample(0.5 * c.com_lowering_s).com_velocity.z(), 0.0);
  const GaitSample standing = pattern.sample(30.0);
  EXPECT_EQ(standing.phase, PatternPhase::kStanding);
  EXPECT_FALSE(standing.walking_finished);
  EXPECT_LT(standing.com_position.head<2>().norm(), 1e-12);  // between the feet at x = 0, y = 0
  EXPECT_NEAR(standing.desired_forces.left_n, standing.desired_forces.right_n, 1e-9);
}

TEST(WalkingPattern, WalkBeginsWhenStartedAfterTheLowering) {
  WalkingPattern pattern{test::surena_gait()};
  EXPECT_EQ(pattern.start(3.0), CommandStatus::kAccepted);
  EXPECT_DOUBLE_EQ(pattern.timeline().walk_start_s(), 3.0);
  EXPECT_EQ(pattern.sample(2.99).phase, PatternPhase::kStanding);
  EXPECT_EQ(pattern.sample(3.01).phase, PatternPhase::kDoubleSupport);
  WalkingPattern early{test::surena_gait()};
  early.start(0.5);  // during the lowering: walking waits for its end
  EXPECT_DOUBLE_EQ(early.timeline().walk_start_s(), early.config().com_lowering_s);
}

TEST(WalkingPattern, EndsAtRestBetweenTheFeet) {
  const WalkingPattern pattern = walking();
  const Eigen::Vector2d middle = pattern.footsteps().final_midpoint_xy();
  for (const double after_s : {0.0, 0.5, 5.0}) {
    const GaitSample s = pattern.sample(pattern.dcm_planner().motion_end_s() + after_s);
    EXPECT_TRUE(s.walking_finished);
    EXPECT_EQ(s.phase, PatternPhase::kStanding);
    EXPECT_LT((s.com_position.head<2>() - middle).norm(), 1e-6);
    EXPECT_LT(s.com_velocity.norm(), 1e-6);
    EXPECT_LT((s.dcm_xy - middle).norm(), 1e-6);
    EXPECT_LT((s.zmp_xy - middle).norm(), 1e-6);
    EXPECT_NEAR(s.left_ankle.position.x(), s.right_ankle.position.x(), 1e-12);
  }
  EXPECT_NEAR(middle.x(), 9 * pattern.config().step_length_m, 1e-12);
  EXPECT_FALSE(pattern.sample(pattern.dcm_planner().motion_end_s() - 0.01).walking_finished);
}

TEST(WalkingPattern, OtherGaitsStayContinuous) {
  GaitConfig config = test::surena_gait();
  config.step_length_m = 0.1;
  config.step_time_s = 1.2;
  config.double_support_s = 0.3;
  config.first_swing = Foot::kRight;
  config.num_steps = 3;
  const WalkingPattern pattern = walking(config);
  EXPECT_LT(max_jump_at_boundaries(pattern, test::zmp_of), kPositionJumpTol_m);
  EXPECT_LT(max_jump_at_boundaries(pattern, test::com_of), kPositionJumpTol_m);
  EXPECT_EQ(pattern.sample(pattern.timeline().single_support_begin_s(0) + 0.1).support, Support::kLeftFoot);
}

}  // namespace
}  // namespace walk_planner

namespace walk_planner {
namespace {

TEST(PatternChecks, SupportPolygonIsTheHullOfBothSoles) {
  const Eigen::Vector2d left(0.25, 0.0975);
  const Eigen::Vector2d right(0.0, -0.0975);
  EXPECT_TRUE(test::inside_support_polygon(0.5 * (left + right), left, right));
  EXPECT_TRUE(test::inside_support_polygon(left + Eigen::Vector2d(0.16, 0.085), left, right));
  // Inside the bounding box but outside the hull: behind the left heel on the left side.
  EXPECT_FALSE(test::inside_support_polygon(Eigen::Vector2d(-0.08, 0.17), left, right));
  EXPECT_FALSE(test::inside_support_polygon(Eigen::Vector2d(0.2, 0.2), left, right));
}

}  // namespace
}  // namespace walk_planner
