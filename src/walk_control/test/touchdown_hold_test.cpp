#include "walk_control/touchdown_hold.hpp"

#include <gtest/gtest.h>

#include <cmath>

using walk_control::PerFoot;
using walk_control::PlannedContact;
using walk_control::TouchdownHold;

namespace {

constexpr std::size_t kLeft = 1;
constexpr PerFoot<double> kSwingInAir{430.0, 5.0};     // right supports, left in the air
constexpr PerFoot<double> kLeftTouched{330.0, 100.0};  // the left sole carries 100 N
constexpr PerFoot<double> kBothLoaded{215.0, 215.0};

// The right ankle planned at (0, -0.0975), the left at (x, 0.0975).
PerFoot<Eigen::Vector2d> left_at(double x_m) { return {Eigen::Vector2d(0.0, -0.0975), Eigen::Vector2d(x_m, 0.0975)}; }

PlannedContact left_swing(double progress) { return {{false, true}, progress}; }
PlannedContact both_down() { return {}; }
PlannedContact right_swing(double progress) { return {{true, false}, progress}; }

// Where the hold puts the left ankle in x.
double left_x(TouchdownHold& hold, double planned_x_m, const PlannedContact& plan, const PerFoot<double>& forces) {
  return planned_x_m + hold.update(left_at(planned_x_m), plan, forces)[kLeft].x();
}

}  // namespace

TEST(TouchdownHold, AFootInTheAirFollowsThePlan) {
  TouchdownHold hold;
  EXPECT_EQ(hold.update(left_at(0.1), left_swing(0.7), kSwingInAir)[kLeft], Eigen::Vector2d::Zero());
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kFree);
}

TEST(TouchdownHold, AnEarlyContactHoldsTheFootWhereItMetTheGroundUntilItsNextSwing) {
  TouchdownHold hold;
  EXPECT_DOUBLE_EQ(left_x(hold, 0.18, left_swing(0.7), kLeftTouched), 0.18);
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kHeld);
  // The plan moves on to its foothold (0.25 m): the foot stays at 0.18 m.
  EXPECT_DOUBLE_EQ(left_x(hold, 0.25, left_swing(0.9), kLeftTouched), 0.18);
  EXPECT_NEAR(hold.offset_m()[kLeft].x(), -0.07, 1e-12);
  EXPECT_DOUBLE_EQ(hold.offset_m()[kLeft].y(), 0.0);
  EXPECT_DOUBLE_EQ(left_x(hold, 0.25, both_down(), kBothLoaded), 0.18);  // its stance: still held
  EXPECT_DOUBLE_EQ(left_x(hold, 0.25, right_swing(0.5), {5.0, 430.0}), 0.18);
  // The right foot, which touched nothing early, was never held.
  EXPECT_EQ(hold.offset_m()[0], Eigen::Vector2d::Zero());
}

TEST(TouchdownHold, TheNextSwingBlendsFromWhereTheFootStandsToThePlannedFoothold) {
  TouchdownHold hold;
  left_x(hold, 0.18, left_swing(0.7), kLeftTouched);
  left_x(hold, 0.25, both_down(), kBothLoaded);
  // Its next swing starts at the plan's last foothold (0.25 m) and goes to 0.75 m.
  EXPECT_NEAR(left_x(hold, 0.25, left_swing(0.0), kSwingInAir), 0.18, 1e-12);  // no jump at lift-off
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kLeaving);
  EXPECT_NEAR(left_x(hold, 0.5, left_swing(0.5), kSwingInAir), 0.5 - 0.035, 1e-12);  // half the offset left
  EXPECT_NEAR(left_x(hold, 0.75, left_swing(1.0), kSwingInAir), 0.75, 1e-12);
  EXPECT_DOUBLE_EQ(left_x(hold, 0.75, both_down(), kBothLoaded), 0.75);
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kFree);
}

TEST(TouchdownHold, ALeavingFootThatTouchesEarlyIsHeldWhereItWasSent) {
  TouchdownHold hold;
  left_x(hold, 0.18, left_swing(0.7), kLeftTouched);
  left_x(hold, 0.25, both_down(), kBothLoaded);
  left_x(hold, 0.25, left_swing(0.0), kSwingInAir);
  const double offset_x = left_x(hold, 0.6, left_swing(0.6), kSwingInAir) - 0.6;
  ASSERT_LT(offset_x, -0.01);
  // Held at this tick's plan with the offset it was travelling with, then kept there.
  EXPECT_NEAR(left_x(hold, 0.65, left_swing(0.65), kLeftTouched), 0.65 + offset_x, 1e-12);
  EXPECT_NEAR(left_x(hold, 0.75, left_swing(0.9), kLeftTouched), 0.65 + offset_x, 1e-12);
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kHeld);
}

TEST(TouchdownHold, TheSoleLeavingTheGroundAtLiftOffIsNotAnEarlyContact) {
  TouchdownHold hold;
  left_x(hold, 0.0, left_swing(0.05), kLeftTouched);
  left_x(hold, 0.01, left_swing(0.3), kLeftTouched);
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kFree);
}

TEST(TouchdownHold, UnknownForcesAndADisabledHoldNeverHold) {
  TouchdownHold hold;
  left_x(hold, 0.18, left_swing(0.7), {NAN, NAN});
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kFree);
  TouchdownHold off({false, 80.0});
  EXPECT_DOUBLE_EQ(left_x(off, 0.18, left_swing(0.7), kLeftTouched), 0.18);
  EXPECT_DOUBLE_EQ(left_x(off, 0.25, left_swing(0.9), kLeftTouched), 0.25);
  EXPECT_EQ(off.state(kLeft), TouchdownHold::State::kFree);
}

TEST(TouchdownHold, ResetForgetsAHeldFoot) {
  TouchdownHold hold;
  left_x(hold, 0.18, left_swing(0.7), kLeftTouched);
  hold.reset();
  EXPECT_DOUBLE_EQ(left_x(hold, 0.25, left_swing(0.9), kSwingInAir), 0.25);
}

TEST(TouchdownHold, ThePlanHasTheSwingFootInTheAirInSingleSupportOnly) {
  walk_control::SupportState support;
  EXPECT_EQ(walk_control::planned_contact(support, 0.3).in_air, (PerFoot<bool>{false, false}));
  support.support = walk_control::Support::kRightFoot;
  const auto plan = walk_control::planned_contact(support, 0.3);
  EXPECT_EQ(plan.in_air, (PerFoot<bool>{false, true}));
  EXPECT_DOUBLE_EQ(plan.swing_progress, 0.3);
}
