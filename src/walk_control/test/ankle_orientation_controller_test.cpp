#include "walk_control/ankle_orientation_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"

namespace walk_control {
namespace {

using bump_layout::Corner;
using test::kDt;
using test::kL;
using test::kR;

double distance(const BumpEstimate& e, Corner c) { return e.corner_distance_m[static_cast<std::size_t>(c)]; }

AnkleOrientationInput right_foot_on(const BumpReading& reading) {
  AnkleOrientationInput in;
  in.bump[kR] = test::geometry().estimate(reading);
  in.bump[kL] = test::geometry().estimate(BumpReading{});  // left foot in the air, far from ground
  return in;
}

TEST(AnkleOrientationController, GainsAreThePaperCountGainThroughTheCornerGeometry) {
  const AnkleOrientationParams p;
  EXPECT_NEAR(p.kp_pitch_per_s, 0.0158 * 1400.0, 1e-12);
  EXPECT_NEAR(p.kp_roll_per_s, 0.0158 * 840.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.kr_per_s, 6.0);
  // The counts-per-radian factors are what the paper's pair differences give for a small angle.
  const double alpha = 0.01;
  const BumpEstimate pitched = test::geometry().estimate(test::reading_for_angles(0.01, alpha, 0.0));
  const double pitch_counts =
      bump_layout::kCountsPerMetre * ((distance(pitched, Corner::kA) + distance(pitched, Corner::kB)) -
                                      (distance(pitched, Corner::kC) + distance(pitched, Corner::kD)));
  EXPECT_NEAR(pitch_counts / alpha, AnkleOrientationParams::kPitchCountsPerRad, 1e-3 * 1400.0);
  const BumpEstimate rolled = test::geometry().estimate(test::reading_for_angles(0.01, 0.0, alpha));
  const double roll_counts =
      bump_layout::kCountsPerMetre * ((distance(rolled, Corner::kB) + distance(rolled, Corner::kC)) -
                                      (distance(rolled, Corner::kA) + distance(rolled, Corner::kD)));
  EXPECT_NEAR(roll_counts / alpha, AnkleOrientationParams::kRollCountsPerRad, 1e-3 * 840.0);
}

TEST(AnkleOrientationController, GroundRisingUnderTheToeTurnsTheToeUp) {
  AnkleOrientationController c;
  const auto in = right_foot_on(test::reading_for_plane(0.01, -std::tan(0.05), 0.0));
  AnkleOrientationOutput out;
  for (int k = 0; k < 10; ++k) out = c.update(in, kDt);
  ASSERT_TRUE(out.active[kR]);
  EXPECT_LT(out.d_pitch_rad[kR], 0.0);  // negative pitch = toe up
  EXPECT_NEAR(out.d_roll_rad[kR], 0.0, 1e-12);
  EXPECT_FALSE(out.active[kL]);
  EXPECT_DOUBLE_EQ(out.d_pitch_rad[kL], 0.0);
}

TEST(AnkleOrientationController, GroundRisingToTheLeftRollsPositive) {
  AnkleOrientationController c;
  const auto in = right_foot_on(test::reading_for_plane(0.01, 0.0, -std::tan(0.06)));
  AnkleOrientationOutput out;
  for (int k = 0; k < 10; ++k) out = c.update(in, kDt);
  EXPECT_GT(out.d_roll_rad[kR], 0.0);
  EXPECT_NEAR(out.d_pitch_rad[kR], 0.0, 1e-12);
}

TEST(AnkleOrientationController, StepResponseMatchesEq11) {
  AnkleOrientationController c;
  const double alpha = -0.04;
  const auto in = right_foot_on(test::reading_for_angles(0.01, alpha, 0.0));
  const double kp = AnkleOrientationParams{}.kp_pitch_per_s;
  for (int k = 1; k <= 100; ++k) {
    const auto out = c.update(in, kDt);
    ASSERT_NEAR(out.d_pitch_rad[kR], kp * alpha / 6.0 * (1.0 - std::exp(-6.0 * k * kDt)), 1e-12);
  }
}

AnkleOrientationParams with_stance_law() {
  AnkleOrientationParams p;
  p.stance_above_n = 150.0;
  return p;
}

TEST(AnkleOrientationController, TheStanceLawIsOffByDefault) {
  EXPECT_EQ(AnkleOrientationParams{}.stance_above_n, 0.0);
}

TEST(AnkleOrientationController, AStanceFootFollowsTheGroundUnderIt) {
  const double slope = 0.14;  // 8 deg, ground rising to the left
  AnkleOrientationController c(with_stance_law());
  // Swing: the paper's law turns the sole toward the slope it sees.
  auto in = right_foot_on(test::reading_for_angles(0.01, 0.0, slope));
  for (int k = 0; k < 20; ++k) c.update(in, kDt);
  // Stance: the sole lies on the slope (the corners read alike), the IMU and kinematics say it is at
  // the slope, so the correction goes to the slope and stays there (no leak).
  in = right_foot_on(test::reading_for_angles(0.0, 0.0, 0.0));
  in.fz_n[kR] = 2.0 * with_stance_law().stance_above_n;
  in.sole_tilt[kR] = {0.0, slope};
  in.sole_tilt_valid = true;
  double roll = 0.0;
  for (int k = 0; k < 400; ++k) roll = c.update(in, kDt).d_roll_rad[kR];
  EXPECT_NEAR(roll, slope - AnkleOrientationParams{}.stance_deadband_rad, 1e-6);
  // Flat ground under a stance foot whose edge the body's roll lifts: the tilt and the corners cancel,
  // and the correction returns to 0 (it does not wind up chasing the body's roll).
  in = right_foot_on(test::reading_for_angles(0.004, 0.0, -0.03));
  in.fz_n[kR] = 400.0;
  in.sole_tilt[kR] = {0.0, 0.03};
  in.sole_tilt_valid = true;
  for (int k = 0; k < 400; ++k) roll = c.update(in, kDt).d_roll_rad[kR];
  EXPECT_NEAR(roll, 0.0, 2e-3);
}

TEST(AnkleOrientationController, InDoubleSupportTheStanceLawWaitsForATiltOrForTheOtherFootToLift) {
  const double slope = 0.14;
  AnkleOrientationParams p = with_stance_law();
  p.stance_double_above_rad = 0.2;
  AnkleOrientationController c(p);
  auto in = right_foot_on(test::reading_for_angles(0.0, 0.0, 0.0));  // lies on the slope: alpha 0
  in.fz_n = {400.0, 400.0};                                          // double support
  in.sole_tilt[kR] = {0.0, slope};
  in.sole_tilt_valid = true;
  double roll = 0.0;
  for (int k = 0; k < 100; ++k) roll = c.update(in, kDt).d_roll_rad[kR];
  EXPECT_EQ(roll, 0.0);  // below the threshold: the paper's law, and alpha is 0
  in.fz_n[kL] = 0.0;     // the left foot lifts
  for (int k = 0; k < 400; ++k) roll = c.update(in, kDt).d_roll_rad[kR];
  EXPECT_NEAR(roll, slope - p.stance_deadband_rad, 1e-6);
  // Both feet down again on a steeper slope, beyond the threshold: the law goes on.
  in.fz_n[kL] = 400.0;
  in.sole_tilt[kR] = {0.0, 0.25};
  for (int k = 0; k < 400; ++k) roll = c.update(in, kDt).d_roll_rad[kR];
  EXPECT_NEAR(roll, 0.25 - p.stance_deadband_rad, 1e-6);
}

TEST(AnkleOrientationController, WithoutASoleTiltALoadedSoleOnAnEdgeKeepsTheHold) {
  AnkleOrientationParams p = with_stance_law();
  p.hold_above_n = 150.0;
  AnkleOrientationController c(p);
  auto in = right_foot_on(test::reading_for_angles(0.01, 0.0, -0.05));
  for (int k = 0; k < 40; ++k) c.update(in, kDt);
  in = right_foot_on(test::reading_for_angles(0.002, 0.0, 0.05));  // on an edge: corners 2 mm and more up
  in.fz_n[kR] = 400.0;                                             // single support, and no sole tilt (the IMU drifts)
  const double held = c.update(in, kDt).d_roll_rad[kR];
  ASSERT_LT(held, -0.01);
  for (int k = 0; k < 40; ++k) EXPECT_EQ(c.update(in, kDt).d_roll_rad[kR], held);
}

TEST(AnkleOrientationController, WithoutASoleTiltOrWhenDisabledAStanceFootKeepsThePaperLaw) {
  AnkleOrientationController c(with_stance_law());
  auto in = right_foot_on(test::reading_for_angles(0.01, 0.0, -0.05));
  for (int k = 0; k < 40; ++k) c.update(in, kDt);
  in = right_foot_on(test::reading_for_angles(0.0, 0.0, 0.0));
  in.fz_n[kR] = 400.0;  // loaded, but no sole tilt: e = alpha_m = 0 and the leak acts
  const double before = c.update(in, kDt).d_roll_rad[kR];
  ASSERT_LT(before, -0.01);
  EXPECT_NEAR(c.update(in, kDt).d_roll_rad[kR], before * std::exp(-6.0 * kDt), 1e-12);
  in.sole_tilt_valid = true;  // disabled: every correction fades out, loaded or not
  in.sole_tilt[kR] = {0.0, -0.1};
  in.enabled = false;
  const double fading = c.update(in, kDt).d_roll_rad[kR];
  EXPECT_NEAR(c.update(in, kDt).d_roll_rad[kR], fading * std::exp(-6.0 * kDt), 1e-12);
}

AnkleOrientationParams with_balance_law() {
  AnkleOrientationParams p;
  p.stance_above_n = 150.0;
  p.balance_gain = 3.0;
  return p;
}

// A right foot carrying 400 N whose F/T centre of pressure is at `cop`, the body tilted by `tilt`.
AnkleOrientationInput loaded_right_foot(const Eigen::Vector2d& cop, SoleTilt tilt = {}) {
  auto in = right_foot_on(test::reading_for_angles(0.0, 0.0, 0.0));
  in.fz_n[kR] = 400.0;
  in.cop_in_ankle_m[kR] = cop;
  in.cop_valid[kR] = true;
  in.body_tilt = tilt;
  return in;
}

TEST(AnkleOrientationController, BalanceLawDrivesTheCopToWhereItRightsTheBody) {
  const AnkleOrientationParams p = with_balance_law();
  // The body pitches 2 deg forward: the righting CoP is k h theta ahead of the ankle, 1.5 * 0.62 * 0.035.
  const SoleTilt forward{0.035, 0.0};
  const double cop_d = p.balance_dcm_gain * 0.62 * forward.pitch_rad;
  AnkleOrientationController c(p);
  const auto at_ankle = c.update(loaded_right_foot({0.0, 0.0}, forward), kDt);
  // The CoP is behind where it should be: the toe presses down (pitch +) at gain x error beyond the band.
  EXPECT_NEAR(at_ankle.d_pitch_rad[kR], p.balance_gain * (cop_d - p.balance_deadband_m) * kDt, 1e-12);
  EXPECT_TRUE(at_ankle.active[kR]);
  // Once the CoP is there (within the band), the correction holds: no leak in stance.
  const double held = at_ankle.d_pitch_rad[kR];
  EXPECT_DOUBLE_EQ(c.update(loaded_right_foot({cop_d, 0.0}, forward), kDt).d_pitch_rad[kR], held);
  // Rolling to the right (left side up, roll +) wants the CoP to the right: the left edge lifts (roll +).
  AnkleOrientationController r(p);
  EXPECT_GT(r.update(loaded_right_foot({0.0, 0.0}, {0.0, 0.05}), kDt).d_roll_rad[kR], 0.0);
}

TEST(AnkleOrientationController, BalanceLawIgnoresTheCornersInStanceAndIsOffByDefault) {
  EXPECT_EQ(AnkleOrientationParams{}.balance_gain, 0.0);
  // A loaded sole over a ridge: the corners read a slope (toe 15 mm "above" the ground); the paper's law
  // would turn the toe down. The balance law, body upright and CoP at the ankle, leaves it alone.
  AnkleOrientationController c(with_balance_law());
  auto in = loaded_right_foot({0.0, 0.0});
  in.bump[kR] = test::geometry().estimate(test::reading_for_angles(0.0, 0.06, 0.0));
  for (int k = 0; k < 100; ++k) c.update(in, kDt);
  EXPECT_DOUBLE_EQ(c.update(in, kDt).d_pitch_rad[kR], 0.0);
  // Unloaded (swing), the same foot follows the paper's law again.
  in.fz_n[kR] = 0.0;
  EXPECT_GT(c.update(in, kDt).d_pitch_rad[kR], 0.0);
}

TEST(AnkleOrientationController, InvalidPlaneOrDisabledDecaysWithoutAJump) {
  AnkleOrientationController c;
  const auto tilted = right_foot_on(test::reading_for_angles(0.01, 0.03, -0.02));
  AnkleOrientationOutput out;
  for (int k = 0; k < 40; ++k) out = c.update(tilted, kDt);
  const double pitch = out.d_pitch_rad[kR], roll = out.d_roll_rad[kR];
  out = c.update(right_foot_on(BumpReading{}), kDt);  // foot lifted: no plane
  EXPECT_FALSE(out.active[kR]);
  EXPECT_NEAR(out.d_pitch_rad[kR], pitch * std::exp(-6.0 * kDt), 1e-15);
  EXPECT_NEAR(out.d_roll_rad[kR], roll * std::exp(-6.0 * kDt), 1e-15);
  auto off = tilted;
  off.enabled = false;
  out = c.update(off, kDt);
  EXPECT_EQ(out.status, UpdateStatus::kDisabled);
  EXPECT_NEAR(out.d_pitch_rad[kR], pitch * std::exp(-12.0 * kDt), 1e-15);
}

TEST(AnkleOrientationController, OutputIsClamped) {
  AnkleOrientationParams p;
  p.kr_per_s = 0.0;
  AnkleOrientationController c(p);
  const auto in = right_foot_on(test::reading_for_angles(0.01, 0.05, 0.05));
  AnkleOrientationOutput out;
  for (int k = 0; k < 2000; ++k) out = c.update(in, kDt);
  EXPECT_DOUBLE_EQ(out.d_pitch_rad[kR], 0.25);
  EXPECT_DOUBLE_EQ(out.d_roll_rad[kR], 0.25);
}

TEST(AnkleOrientationController, LiveEditsAreRangeChecked) {
  AnkleOrientationController c;
  EXPECT_FALSE(c.set_param("kr", 3.0).has_value());
  EXPECT_DOUBLE_EQ(c.params().kr_per_s, 3.0);
  EXPECT_TRUE(c.set_param("kp_pitch", 1000.0).has_value());
  EXPECT_TRUE(c.set_param("max_angle", 0.1).has_value());
}

TEST(AnkleOrientationController, AtRestEveryRowIsSettableAndTheClampApplies) {
  AnkleOrientationController c;
  ASSERT_FALSE(c.set_param("max_angle", 0.1, Edit::kConfigure).has_value());
  EXPECT_DOUBLE_EQ(c.params().max_angle_rad, 0.1);
  EXPECT_TRUE(c.set_param("max_angle", 0.5, Edit::kConfigure).has_value());  // still range-checked
  AnkleOrientationInput in;
  in.bump[kR].plane_valid = true;
  in.bump[kR].pitch_rad = 0.3;
  in.bump[kR].corners_in_travel = 4;
  AnkleOrientationOutput out;
  for (int k = 0; k < 2000; ++k) out = c.update(in, kDt);
  EXPECT_DOUBLE_EQ(out.d_pitch_rad[kR], 0.1);  // the new clamp, not the default 0.25
}

// hold_above: a loaded sole that does not lie flat (a corner 5 mm up: it straddles something) keeps its
// correction; one flat on the ground follows the paper's law (the leak takes the correction back).
TEST(AnkleOrientationController, HoldAboveKeepsALoadedStraddlingSoleAndReleasesAFlatOne) {
  AnkleOrientationParams p;
  p.hold_above_n = 150.0;
  AnkleOrientationController c(p);
  AnkleOrientationInput swing = right_foot_on(test::reading_for_angles(0.01, 0.05, 0.0));
  AnkleOrientationOutput out;
  for (int k = 0; k < 40; ++k) out = c.update(swing, kDt);  // unloaded: the paper's law turns the foot
  const double turned = out.d_pitch_rad[kR];
  ASSERT_GT(std::abs(turned), 0.01);
  AnkleOrientationInput straddling = swing;
  straddling.fz_n[kR] = 300.0;
  for (int k = 0; k < 100; ++k) out = c.update(straddling, kDt);
  EXPECT_DOUBLE_EQ(out.d_pitch_rad[kR], turned);
  AnkleOrientationInput flat = right_foot_on(test::flat_reading(0.0));
  flat.fz_n[kR] = 300.0;
  for (int k = 0; k < 100; ++k) out = c.update(flat, kDt);
  EXPECT_LT(std::abs(out.d_pitch_rad[kR]), 0.1 * std::abs(turned));
}

AnkleOrientationParams with_settle() {
  AnkleOrientationParams p;
  p.settle_gain = 40.0;
  return p;
}

// The right foot at `fz` with its CoP `cop_y` to the left of its ankle, the left foot carrying `other_fz`;
// flat corners (the paper's law reads no tilt).
AnkleOrientationInput right_landing(double fz, double cop_y, double other_fz = 400.0) {
  auto in = right_foot_on(test::reading_for_angles(0.0, 0.0, 0.0));
  in.fz_n[kR] = fz;
  in.fz_n[kL] = other_fz;
  in.cop_in_ankle_m[kR] = {0.0, cop_y};
  in.cop_valid[kR] = true;
  return in;
}

TEST(AnkleOrientationController, ALandingSoleYieldsInRollToItsCopWhileTheOtherFootCarriesTheBody) {
  EXPECT_EQ(AnkleOrientationParams{}.settle_gain, 0.0);  // off by default
  const AnkleOrientationParams p = with_settle();
  AnkleOrientationController c(p);
  c.update(right_landing(0.0, 0.0), kDt);  // in the air
  // Touchdown on its left (inner) edge, 6 cm from the ankle: that edge turns up at gain x (6 - 3 cm).
  const auto first = c.update(right_landing(80.0, 0.06), kDt);
  EXPECT_NEAR(first.d_roll_rad[kR], p.settle_gain * (0.06 - p.settle_deadband_m) * kDt, 1e-12);
  EXPECT_TRUE(first.active[kR]);
  // Within the deadband nothing moves; on the other edge it turns back.
  EXPECT_DOUBLE_EQ(c.update(right_landing(120.0, 0.02), kDt).d_roll_rad[kR], first.d_roll_rad[kR]);
  EXPECT_LT(c.update(right_landing(150.0, -0.07), kDt).d_roll_rad[kR], first.d_roll_rad[kR]);
  // Once the landing foot carries settle_below_n it is no longer landing: the CoP moves nothing (the
  // paper's law on flat corners leaks the correction), even when its load drops again.
  const double before = c.update(right_landing(150.0, 0.0), kDt).d_roll_rad[kR];
  const double loaded = c.update(right_landing(250.0, 0.07), kDt).d_roll_rad[kR];
  EXPECT_LT(std::abs(loaded), std::abs(before));
  EXPECT_LT(std::abs(c.update(right_landing(100.0, 0.07), kDt).d_roll_rad[kR]), std::abs(loaded));
}

TEST(AnkleOrientationController, WithASettleGapOnlyASoleTheGroundHoldsOffSettles) {
  AnkleOrientationParams p = with_settle();
  p.settle_gap_m = 0.003;
  AnkleOrientationController flat(p);
  flat.update(right_landing(0.0, 0.0), kDt);
  EXPECT_DOUBLE_EQ(flat.update(right_landing(80.0, 0.06), kDt).d_roll_rad[kR], 0.0);  // every corner down
  AnkleOrientationController edge(p);
  edge.update(right_landing(0.0, 0.0), kDt);
  auto on_edge = right_landing(80.0, 0.06);
  on_edge.bump[kR] = test::geometry().estimate(test::reading_for_angles(0.0, 0.0, 0.1));  // one side 7 mm up
  EXPECT_GT(edge.update(on_edge, kDt).d_roll_rad[kR], 0.0);
  // A corner the monitor excluded (a frozen plunger) reads the full travel: no evidence of a gap.
  AnkleOrientationController excluded(p);
  excluded.update(right_landing(0.0, 0.0), kDt);
  auto one_excluded = right_landing(80.0, 0.06);
  BumpReading flat_but_one = test::reading_for_angles(0.0, 0.0, 0.0);
  flat_but_one.valid[1] = false;
  one_excluded.bump[kR] = test::geometry().estimate(flat_but_one);
  EXPECT_DOUBLE_EQ(excluded.update(one_excluded, kDt).d_roll_rad[kR], 0.0);
}

TEST(AnkleOrientationController, TheSettleRateIsBoundedWhereAnImpactSwingsTheCopOffTheSole) {
  const AnkleOrientationParams p = with_settle();
  AnkleOrientationController c(p);
  c.update(right_landing(0.0, 0.0), kDt);
  // An F/T CoP 30 cm off the ankle at a 40 N touch: the impact's transient, not a pressure centre.
  const double turned = c.update(right_landing(40.0, 0.30), kDt).d_roll_rad[kR];
  EXPECT_GT(turned, 0.0);
  EXPECT_NEAR(turned, p.settle_max_rate_rad_s * kDt, 1e-12);
  EXPECT_LT(turned, p.settle_gain * (0.30 - p.settle_deadband_m) * kDt);
}

TEST(AnkleOrientationController, NoSettleWithoutTheOtherFootsLoadOrForAFootThatHasNotLanded) {
  // The other foot in the air: the landing foot carries the body, turning it would turn the body.
  AnkleOrientationController alone(with_settle());
  alone.update(right_landing(0.0, 0.0, 0.0), kDt);
  EXPECT_DOUBLE_EQ(alone.update(right_landing(80.0, 0.06, 10.0), kDt).d_roll_rad[kR], 0.0);
  // A foot unloading for its swing (it carried the body before) is not landing.
  AnkleOrientationController rear(with_settle());
  rear.update(right_landing(400.0, 0.0), kDt);
  EXPECT_DOUBLE_EQ(rear.update(right_landing(80.0, 0.06), kDt).d_roll_rad[kR], 0.0);
  // Disabled: nothing either.
  AnkleOrientationController off(with_settle());
  off.update(right_landing(0.0, 0.0), kDt);
  auto in = right_landing(80.0, 0.06);
  in.enabled = false;
  EXPECT_DOUBLE_EQ(off.update(in, kDt).d_roll_rad[kR], 0.0);
}

}  // namespace
}  // namespace walk_control
