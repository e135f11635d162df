#include "walk_control/foot_force_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "test_helpers.hpp"

namespace walk_control {
namespace {

using test::kDt;
using test::kL;
using test::kR;

FootForceInput split(double desired_right, double desired_left, double measured_right, double measured_left) {
  FootForceInput in;
  in.desired_fz_n[kR] = desired_right;
  in.desired_fz_n[kL] = desired_left;
  in.measured_fz_n[kR] = measured_right;
  in.measured_fz_n[kL] = measured_left;
  return in;
}

TEST(FootForceController, DefaultsAreThePaperGains) {
  const FootForceParams p;
  EXPECT_DOUBLE_EQ(p.kp_m_per_s_per_n, 0.00005);
  EXPECT_DOUBLE_EQ(p.kr_per_s, 1.0);
}

TEST(FootForceController, HeavierRightFootThanDesiredRaisesTheRightAnkle) {
  // e = (FdL - FdR) - (FmL - FmR) = (250 - 250) - (200 - 300) = +100 N -> dz > 0 -> right +dz/2 (up).
  FootForceController c;
  FootForceOutput out;
  for (int k = 0; k < 20; ++k) out = c.update(split(250, 250, 300, 200), kDt);
  EXPECT_EQ(out.status, UpdateStatus::kOk);
  EXPECT_GT(out.dz_m, 0.0);
  EXPECT_GT(out.ankle_dz_m[kR], 0.0);
  EXPECT_LT(out.ankle_dz_m[kL], 0.0);
  EXPECT_DOUBLE_EQ(out.ankle_dz_m[kR], 0.5 * out.dz_m);
  EXPECT_DOUBLE_EQ(out.ankle_dz_m[kL], -0.5 * out.dz_m);
}

TEST(FootForceController, StepResponseMatchesEq2) {
  FootForceController c;
  const double e = 100.0;  // N
  for (int k = 1; k <= 400; ++k) {
    const FootForceOutput out = c.update(split(250, 250, 300, 200), kDt);
    const double t = k * kDt;
    ASSERT_NEAR(out.dz_m, 0.00005 * e / 1.0 * (1.0 - std::exp(-t)), 1e-12) << "t = " << t;
  }
}

TEST(FootForceController, DisabledDecaysToZeroWithoutAJump) {
  FootForceController c;
  FootForceOutput out;
  for (int k = 0; k < 400; ++k) out = c.update(split(0, 500, 500, 0), kDt);
  const double before = out.dz_m;
  ASSERT_GT(before, 0.01);
  FootForceInput off = split(0, 500, 500, 0);
  off.enabled = false;
  out = c.update(off, kDt);
  EXPECT_EQ(out.status, UpdateStatus::kDisabled);
  // One tick of pure decay: the change is (1 - exp(-kr dt)) of the value, 0.5 % here.
  EXPECT_NEAR(out.dz_m, before * std::exp(-kDt), 1e-12);
  for (int k = 1; k < 200; ++k) out = c.update(off, kDt);
  EXPECT_NEAR(out.dz_m, before * std::exp(-1.0), 1e-12);
}

TEST(FootForceController, OutputIsClamped) {
  FootForceController c;
  FootForceOutput out;
  for (int k = 0; k < 2000; ++k) out = c.update(split(0, 10000, 10000, 0), kDt);
  EXPECT_DOUBLE_EQ(out.dz_m, FootForceParams{}.max_dz_m);
}

TEST(FootForceController, NonFiniteForceIsRejectedAndTreatedAsNoError) {
  FootForceController c;
  for (int k = 0; k < 100; ++k) c.update(split(250, 250, 300, 200), kDt);
  const double before = c.update(split(250, 250, 300, 200), kDt).dz_m;
  const auto out = c.update(split(250, 250, std::numeric_limits<double>::quiet_NaN(), 200), kDt);
  EXPECT_EQ(out.status, UpdateStatus::kRejectedInput);
  EXPECT_NEAR(out.dz_m, before * std::exp(-kDt), 1e-15);
}

TEST(FootForceController, ParametersAreValidated) {
  FootForceController c;
  EXPECT_FALSE(c.set_param("kp", 0.0001).has_value());
  EXPECT_DOUBLE_EQ(c.params().kp_m_per_s_per_n, 0.0001);
  EXPECT_TRUE(c.set_param("kp", 0.01).has_value());  // above the hard maximum
  EXPECT_TRUE(c.set_param("kr", -1.0).has_value());
  EXPECT_TRUE(c.set_param("no_such", 1.0).has_value());
  EXPECT_TRUE(c.set_param("max_dz", 0.02).has_value());  // clamp is configure-time only
  FootForceParams p;
  EXPECT_FALSE(p.set_param("max_dz", 0.02).has_value());
  p.kr_per_s = 100.0;
  EXPECT_THROW(FootForceController{p}, std::invalid_argument);
}

TEST(FootForceController, LiveGainChangeTakesEffectNextTick) {
  FootForceController c;
  ASSERT_FALSE(c.set_param("kr", 0.0).has_value());
  const auto out = c.update(split(250, 250, 300, 200), 0.01);
  EXPECT_NEAR(out.dz_m, 0.00005 * 100.0 * 0.01, 1e-15);
}

}  // namespace
}  // namespace walk_control
