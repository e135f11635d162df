#include "walk_control/zmp_com_admittance.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace walk_control {
namespace {

constexpr double kDt = 0.005;

ZmpComInput measured(const Eigen::Vector2d& zmp_error_measured_minus_desired,
                     const Eigen::Vector2d& com_measured_minus_desired) {
  ZmpComInput in;
  in.desired_zmp_xy = Eigen::Vector2d(0.1, 0.02);
  in.measured_zmp_xy = in.desired_zmp_xy + zmp_error_measured_minus_desired;
  in.measured_zmp_valid = true;
  in.desired_com_xy = Eigen::Vector2d(0.05, 0.0);
  in.measured_com_xy = in.desired_com_xy + com_measured_minus_desired;
  in.measured_com_valid = true;
  return in;
}

TEST(ZmpComAdmittance, DefaultsAreTheAuthorsGains) {
  const ZmpComParams p;
  EXPECT_DOUBLE_EQ(p.kp_zmp_x_per_s, 1.5);
  EXPECT_DOUBLE_EQ(p.kp_zmp_y_per_s, 1.0);
  EXPECT_DOUBLE_EQ(p.kc_com_x_per_s, 4.5);
  EXPECT_DOUBLE_EQ(p.kc_com_y_per_s, 4.0);
  EXPECT_DOUBLE_EQ(p.offset_x_min_m, -0.07);
  EXPECT_DOUBLE_EQ(p.offset_x_max_m, 0.09);
  EXPECT_DOUBLE_EQ(p.offset_y_max_m, 0.05);
}

TEST(ZmpComAdmittance, SignsFollowEq14) {
  ZmpComAdmittance zmp_ahead, com_behind;
  // ZMP measured 2 cm ahead: e_zmp = -0.02, u = -1.5 * -0.02 = +0.03 m/s.
  const auto a = zmp_ahead.update(measured({0.02, 0.0}, {0.0, 0.0}), kDt);
  EXPECT_NEAR(a.velocity_xy_m_per_s.x(), 0.03, 1e-15);
  EXPECT_GT(a.com_offset_xy_m.x(), 0.0);
  // CoM measured 1 cm to the right of plan: e_com = +0.01 in y, u = 4 * 0.01 = +0.04 m/s.
  const auto b = com_behind.update(measured({0.0, 0.0}, {0.0, -0.01}), kDt);
  EXPECT_NEAR(b.velocity_xy_m_per_s.y(), 0.04, 1e-15);
  EXPECT_GT(b.com_offset_xy_m.y(), 0.0);
}

TEST(ZmpComAdmittance, StepResponseMatchesTheLeakyIntegral) {
  ZmpComAdmittance c;
  const double u = 0.03, kr = 0.5;
  for (int k = 1; k <= 200; ++k) {
    const auto out = c.update(measured({0.02, 0.0}, {0.0, 0.0}), kDt);
    ASSERT_NEAR(out.com_offset_xy_m.x(), u / kr * (1.0 - std::exp(-kr * k * kDt)), 1e-12);
  }
}

TEST(ZmpComAdmittance, ZeroLeakIsThePapersPureIntegral) {
  ZmpComParams p;
  p.kr_per_s = 0.0;
  ZmpComAdmittance c(p);
  ZmpComOutput out;
  for (int k = 0; k < 100; ++k) out = c.update(measured({0.0, 0.01}, {0.0, 0.0}), kDt);
  EXPECT_NEAR(out.com_offset_xy_m.y(), 1.0 * 0.01 * 0.5, 1e-12);  // u = -kp_y * e_zmp_y = -1 * -0.01 for 0.5 s
}

TEST(ZmpComAdmittance, OffsetIsClampedAsymmetricallyInX) {
  ZmpComAdmittance forward, backward;
  ZmpComOutput f, b;
  for (int k = 0; k < 4000; ++k) {
    f = forward.update(measured({0.2, 0.2}, {0.0, 0.0}), kDt);
    b = backward.update(measured({-0.2, -0.2}, {0.0, 0.0}), kDt);
  }
  EXPECT_DOUBLE_EQ(f.com_offset_xy_m.x(), 0.09);
  EXPECT_DOUBLE_EQ(b.com_offset_xy_m.x(), -0.07);
  EXPECT_DOUBLE_EQ(f.com_offset_xy_m.y(), 0.05);
  EXPECT_DOUBLE_EQ(b.com_offset_xy_m.y(), -0.05);
}

TEST(ZmpComAdmittance, DisabledDecaysToZeroWithoutAJump) {
  ZmpComAdmittance c;
  ZmpComOutput out;
  for (int k = 0; k < 200; ++k) out = c.update(measured({0.02, -0.01}, {0.0, 0.0}), kDt);
  const Eigen::Vector2d before = out.com_offset_xy_m;
  auto off = measured({0.02, -0.01}, {0.0, 0.0});
  off.enabled = false;
  out = c.update(off, kDt);
  EXPECT_EQ(out.status, UpdateStatus::kDisabled);
  EXPECT_NEAR((out.com_offset_xy_m - before * std::exp(-0.5 * kDt)).norm(), 0.0, 1e-15);
  for (int k = 1; k < 400; ++k) out = c.update(off, kDt);
  EXPECT_NEAR((out.com_offset_xy_m - before * std::exp(-1.0)).norm(), 0.0, 1e-12);
}

TEST(ZmpComAdmittance, InvalidZmpLeavesOnlyTheComTerm) {
  ZmpComAdmittance c;
  auto in = measured({0.05, 0.05}, {-0.01, 0.0});
  in.measured_zmp_valid = false;
  const auto out = c.update(in, kDt);
  EXPECT_NEAR(out.velocity_xy_m_per_s.x(), 4.5 * 0.01, 1e-15);
  EXPECT_NEAR(out.velocity_xy_m_per_s.y(), 0.0, 1e-15);
}

TEST(ZmpComAdmittance, NonFiniteMeasurementIsRejected) {
  ZmpComAdmittance c;
  auto in = measured({0.0, 0.0}, {0.0, 0.0});
  in.measured_zmp_xy.x() = std::nan("");
  const auto out = c.update(in, kDt);
  EXPECT_EQ(out.status, UpdateStatus::kRejectedInput);
  EXPECT_TRUE(out.com_offset_xy_m.isZero(0.0));
}

}  // namespace
}  // namespace walk_control
