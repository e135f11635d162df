#include "walk_control/joint_command_limiter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace walk_control {
namespace {

constexpr double kDt = 0.005;

JointLimits limits() {
  JointLimits l;
  l.position_min_rad.fill(-1.0);
  l.position_max_rad.fill(1.0);
  l.velocity_max_rad_per_s.fill(2.0);  // 0.01 rad per 5 ms tick
  l.position_min_rad[3] = 0.0;         // a knee: 0 .. 1.457
  l.position_max_rad[3] = 1.457;
  return l;
}

/// Every joint at 0 rad but `joint`, at `value_rad`.
JointVector only(std::size_t joint, double value_rad) {
  JointVector q{};
  q[joint] = value_rad;
  return q;
}

/// A limiter on limits() reset to `measured_rad`.
JointCommandLimiter reset_to(const JointVector& measured_rad) {
  JointCommandLimiter limiter(limits());
  limiter.reset(measured_rad);
  return limiter;
}

TEST(JointCommandLimiter, NeedsAResetBeforeCommanding) {
  JointCommandLimiter limiter(limits());
  const LimiterOutput out = limiter.limit(JointVector{}, kDt);
  EXPECT_EQ(out.status, LimiterStatus::kNotInitialized);
}

TEST(JointCommandLimiter, NanIsRejectedCountedAndThePreviousCommandHeld) {
  const JointVector q = only(3, 0.5);
  JointCommandLimiter limiter = reset_to(q);
  JointVector target = q;
  target[7] = std::numeric_limits<double>::quiet_NaN();
  target[0] = 0.005;
  LimiterOutput out = limiter.limit(target, kDt);
  EXPECT_EQ(out.status, LimiterStatus::kRejectedNonFinite);
  EXPECT_EQ(out.first_bad_joint, 7);
  EXPECT_EQ(out.command_rad, q);
  out = limiter.limit(q, std::numeric_limits<double>::infinity());
  EXPECT_EQ(out.status, LimiterStatus::kRejectedNonFinite);
  EXPECT_EQ(out.first_bad_joint, -1);  // the time step was the problem
  EXPECT_EQ(limiter.counters().rejected_non_finite, 2u);
  EXPECT_EQ(limiter.counters().ticks, 2u);
}

TEST(JointCommandLimiter, ClampsToThePositionRange) {
  const JointVector q = only(3, 0.005);
  JointCommandLimiter limiter = reset_to(q);
  JointVector target = q;
  target[3] = -0.2;  // knee hyperextension
  const LimiterOutput out = limiter.limit(target, kDt);
  EXPECT_EQ(out.status, LimiterStatus::kOk);
  EXPECT_DOUBLE_EQ(out.command_rad[3], 0.0);
  EXPECT_EQ(out.position_clamped_mask, 1u << 3);
  EXPECT_EQ(out.rate_limited_mask, 0u);
  EXPECT_EQ(limiter.counters().position_clamps, 1u);
}

TEST(JointCommandLimiter, RateLimitsTowardTheTarget) {
  JointCommandLimiter limiter = reset_to(JointVector{});
  JointVector target{};
  target[4] = 0.1;
  target[3] = 0.004;  // within one tick's travel: passes unchanged
  LimiterOutput out;
  for (int k = 1; k <= 10; ++k) {
    out = limiter.limit(target, kDt);
    ASSERT_NEAR(out.command_rad[4], 0.01 * k, 1e-12);
    ASSERT_DOUBLE_EQ(out.command_rad[3], 0.004);
  }
  EXPECT_EQ(out.rate_limited_mask, 1u << 4);
  out = limiter.limit(target, kDt);
  EXPECT_EQ(out.rate_limited_mask, 0u);  // arrived
  EXPECT_DOUBLE_EQ(out.command_rad[4], 0.1);
  EXPECT_EQ(limiter.counters().rate_limits, 10u);
}

TEST(JointCommandLimiter, NoCommandStepExceedsTheVelocityLimit) {
  JointVector previous = only(3, 0.5);
  JointCommandLimiter limiter = reset_to(previous);
  for (int k = 0; k < 200; ++k) {
    JointVector target;
    for (std::size_t j = 0; j < kJointCount; ++j) target[j] = 3.0 * std::sin(0.3 * k + static_cast<double>(j));
    const LimiterOutput out = limiter.limit(target, kDt);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      ASSERT_LE(std::abs(out.command_rad[j] - previous[j]), 2.0 * kDt + 1e-12) << "joint " << j;
      ASSERT_GE(out.command_rad[j], limits().position_min_rad[j] - 1e-12);
      ASSERT_LE(out.command_rad[j], limits().position_max_rad[j] + 1e-12);
    }
    previous = out.command_rad;
  }
}

TEST(JointCommandLimiter, RejectsBadLimits) {
  JointLimits l = limits();
  l.position_min_rad[2] = 2.0;
  EXPECT_THROW(JointCommandLimiter{l}, std::invalid_argument);
  l = limits();
  l.velocity_max_rad_per_s[11] = 0.0;
  EXPECT_THROW(JointCommandLimiter{l}, std::invalid_argument);
}

}  // namespace
}  // namespace walk_control
