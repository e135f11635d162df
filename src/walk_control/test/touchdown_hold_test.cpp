#include "walk_control/touchdown_hold.hpp"

#include <gtest/gtest.h>

#include <cmath>

using walk_control::PerFoot;
using walk_control::PlannedContact;
using walk_control::TouchdownHold;

namespace {

constexpr std::size_t kLeft = 1;
constexpr PerFoot<double> kSwingInAir{430.0, 22.0};    // right supports, left in the air (its inertia)
constexpr PerFoot<double> kLeftTouched{330.0, 122.0};  // the left sole carries 100 N more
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

// The left swing from lift-off to 80 % (plan x from 0 to 0.2 m), its sole in the air reading air_n.
void swing_to_80_percent(TouchdownHold& hold, double air_n = kSwingInAir[1]) {
  for (int i = 0; i <= 80; ++i) left_x(hold, 0.0025 * i, left_swing(0.01 * i), {430.0, air_n});
}

// Lands early at 80 % of the swing, plan x 0.2 m: two ticks over the threshold.
void touch_at_80_percent(TouchdownHold& hold, const PerFoot<double>& forces = kLeftTouched) {
  swing_to_80_percent(hold);
  left_x(hold, 0.2, left_swing(0.8), forces);
  left_x(hold, 0.2, left_swing(0.81), forces);
}

}  // namespace

TEST(TouchdownHold, AFootInTheAirFollowsThePlan) {
  TouchdownHold hold;
  swing_to_80_percent(hold);
  EXPECT_EQ(hold.update(left_at(0.21), left_swing(0.82), kSwingInAir)[kLeft], Eigen::Vector2d::Zero());
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kFree);
}

TEST(TouchdownHold, AnEarlyContactHoldsTheFootWhereItMetTheGroundUntilItsNextSwing) {
  TouchdownHold hold;
  touch_at_80_percent(hold);
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kHeld);
  // The plan moves on to its foothold (0.25 m): the foot stays at 0.2 m.
  EXPECT_DOUBLE_EQ(left_x(hold, 0.25, left_swing(0.9), kLeftTouched), 0.2);
  EXPECT_NEAR(hold.offset_m()[kLeft].x(), -0.05, 1e-12);
  EXPECT_DOUBLE_EQ(hold.offset_m()[kLeft].y(), 0.0);
  EXPECT_DOUBLE_EQ(left_x(hold, 0.25, both_down(), kBothLoaded), 0.2);  // its stance: still held
  EXPECT_DOUBLE_EQ(left_x(hold, 0.25, right_swing(0.5), {22.0, 430.0}), 0.2);
  // The right foot, which touched nothing early, was never held.
  EXPECT_EQ(hold.offset_m()[0], Eigen::Vector2d::Zero());
}

TEST(TouchdownHold, TheNextSwingBlendsFromWhereTheFootStandsToThePlannedFoothold) {
  TouchdownHold hold;
  touch_at_80_percent(hold);
  left_x(hold, 0.25, both_down(), kBothLoaded);
  // Its next swing starts at the plan's last foothold (0.25 m) and goes to 0.75 m.
  EXPECT_NEAR(left_x(hold, 0.25, left_swing(0.0), kSwingInAir), 0.2, 1e-12);  // no jump at lift-off
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kLeaving);
  EXPECT_NEAR(left_x(hold, 0.5, left_swing(0.5), kSwingInAir), 0.5 - 0.025, 1e-12);  // half the offset left
  EXPECT_NEAR(left_x(hold, 0.75, left_swing(1.0), kSwingInAir), 0.75, 1e-12);
  EXPECT_DOUBLE_EQ(left_x(hold, 0.75, both_down(), kBothLoaded), 0.75);
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kFree);
}

TEST(TouchdownHold, ALeavingFootThatTouchesEarlyIsHeldWhereItWasSent) {
  TouchdownHold hold;
  touch_at_80_percent(hold);
  left_x(hold, 0.25, both_down(), kBothLoaded);
  double sent_x = 0.0;
  for (int i = 0; i <= 80; ++i) sent_x = left_x(hold, 0.25 + 0.005 * i, left_swing(0.01 * i), kSwingInAir);
  const double offset_x = sent_x - 0.65;
  ASSERT_LT(offset_x, -0.002);
  left_x(hold, 0.65, left_swing(0.8), kLeftTouched);
  // Held at this tick's plan with the offset it was travelling with, then kept there.
  EXPECT_NEAR(left_x(hold, 0.65, left_swing(0.81), kLeftTouched), 0.65 + offset_x, 1e-9);
  EXPECT_NEAR(left_x(hold, 0.75, left_swing(0.9), kLeftTouched), 0.65 + offset_x, 1e-9);
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kHeld);
}

TEST(TouchdownHold, ContactBeforeTheSwingsLastQuarterIsNotAnEarlyTouchdown) {
  TouchdownHold hold;
  left_x(hold, 0.0, left_swing(0.0), kLeftTouched);  // the sole still leaving the ground
  left_x(hold, 0.0, left_swing(0.05), kLeftTouched);
  for (int i = 30; i <= 70; ++i) left_x(hold, 0.0025 * i, left_swing(0.01 * i), kSwingInAir);
  left_x(hold, 0.18, left_swing(0.72), kLeftTouched);  // a scuff before the last quarter: the foot goes on
  left_x(hold, 0.185, left_swing(0.74), kLeftTouched);
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kFree);
}

TEST(TouchdownHold, ASingleTickSpikeIsNotAContact) {
  TouchdownHold hold;
  swing_to_80_percent(hold);
  left_x(hold, 0.2, left_swing(0.8), kLeftTouched);
  left_x(hold, 0.205, left_swing(0.81), kSwingInAir);
  left_x(hold, 0.21, left_swing(0.82), kLeftTouched);
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kFree);
}

TEST(TouchdownHold, ABiasedForceSensorIsReadAgainstItsOwnAirLoad) {
  // A left F/T reading 100 N too much: in the air it reads 122 N, which is no contact.
  TouchdownHold hold;
  swing_to_80_percent(hold, 122.0);
  left_x(hold, 0.2, left_swing(0.8), {430.0, 122.0});
  left_x(hold, 0.205, left_swing(0.81), {430.0, 122.0});
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kFree);
  left_x(hold, 0.21, left_swing(0.82), {330.0, 222.0});
  left_x(hold, 0.215, left_swing(0.83), {330.0, 222.0});
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kHeld);
}

TEST(TouchdownHold, UnknownForcesAndADisabledHoldNeverHold) {
  TouchdownHold hold;
  swing_to_80_percent(hold);
  left_x(hold, 0.2, left_swing(0.8), {NAN, NAN});
  left_x(hold, 0.2, left_swing(0.81), {NAN, NAN});
  EXPECT_EQ(hold.state(kLeft), TouchdownHold::State::kFree);
  TouchdownHold off({false});
  touch_at_80_percent(off);
  EXPECT_DOUBLE_EQ(left_x(off, 0.25, left_swing(0.9), kLeftTouched), 0.25);
  EXPECT_EQ(off.state(kLeft), TouchdownHold::State::kFree);
}

TEST(TouchdownHold, ResetForgetsAHeldFoot) {
  TouchdownHold hold;
  touch_at_80_percent(hold);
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
