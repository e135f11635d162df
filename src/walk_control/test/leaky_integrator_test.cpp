#include "walk_control/leaky_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace walk_control {
namespace {

constexpr double kTol = 1e-12;

LeakyIntegrator make(double kp, double kr, double lower = -10.0, double upper = 10.0) {
  return LeakyIntegrator({100.0, 100.0}, {kp, kr}, {lower, upper});
}

TEST(LeakyIntegrator, StepResponseMatchesAnalyticSolution) {
  const double kp = 2.0, kr = 3.0, e = 0.7, dt = 0.005;
  LeakyIntegrator u = make(kp, kr);
  for (int k = 1; k <= 400; ++k) {
    ASSERT_EQ(u.step(e, dt), LeakyIntegrator::StepStatus::kOk);
    const double t = k * dt;
    ASSERT_NEAR(u.output(), kp * e / kr * (1.0 - std::exp(-kr * t)), kTol) << "t = " << t;
  }
}

TEST(LeakyIntegrator, ExactDiscretisationDoesNotDependOnTickRate) {
  LeakyIntegrator fast = make(1.5, 4.0);
  LeakyIntegrator slow = make(1.5, 4.0);
  for (int k = 0; k < 200; ++k) fast.step(0.3, 0.005);
  for (int k = 0; k < 20; ++k) slow.step(0.3, 0.05);
  EXPECT_NEAR(fast.output(), slow.output(), kTol);
}

TEST(LeakyIntegrator, ZeroLeakIsAPureIntegral) {
  LeakyIntegrator u = make(2.0, 0.0);
  for (int k = 0; k < 100; ++k) u.step(0.25, 0.01);
  EXPECT_NEAR(u.output(), 2.0 * 0.25 * 1.0, kTol);
}

TEST(LeakyIntegrator, ZeroErrorDecaysExponentially) {
  LeakyIntegrator u = make(1.0, 2.0);
  u.reset(0.5);
  for (int k = 0; k < 100; ++k) u.step(0.0, 0.005);
  EXPECT_NEAR(u.output(), 0.5 * std::exp(-2.0 * 0.5), kTol);
}

TEST(LeakyIntegrator, ClampIsAlsoAntiWindup) {
  LeakyIntegrator u = make(10.0, 0.0, -0.1, 0.2);
  for (int k = 0; k < 1000; ++k) u.step(1.0, 0.01);
  EXPECT_DOUBLE_EQ(u.output(), 0.2);
  u.step(-1.0, 0.01);  // leaves the limit at once: no stored excess to unwind
  EXPECT_NEAR(u.output(), 0.2 - 10.0 * 0.01, kTol);
}

TEST(LeakyIntegrator, RejectsNonFiniteErrorAndBadTimeStepAndHolds) {
  LeakyIntegrator u = make(1.0, 1.0);
  u.reset(0.3);
  EXPECT_EQ(u.step(std::numeric_limits<double>::quiet_NaN(), 0.005), LeakyIntegrator::StepStatus::kRejectedInput);
  EXPECT_EQ(u.step(1.0, 0.0), LeakyIntegrator::StepStatus::kRejectedInput);
  EXPECT_EQ(u.step(1.0, -0.01), LeakyIntegrator::StepStatus::kRejectedInput);
  EXPECT_EQ(u.step(1.0, std::numeric_limits<double>::infinity()), LeakyIntegrator::StepStatus::kRejectedInput);
  EXPECT_DOUBLE_EQ(u.output(), 0.3);
}

TEST(LeakyIntegrator, GainsAreValidatedAgainstHardMaxima) {
  LeakyIntegrator u({1.0, 5.0}, {0.5, 1.0}, {-1.0, 1.0});
  EXPECT_TRUE(u.set_gains({-0.1, 1.0}).has_value());
  EXPECT_TRUE(u.set_gains({1.5, 1.0}).has_value());
  EXPECT_TRUE(u.set_gains({0.5, 6.0}).has_value());
  EXPECT_TRUE(u.set_gains({std::numeric_limits<double>::quiet_NaN(), 1.0}).has_value());
  EXPECT_DOUBLE_EQ(u.gains().kp, 0.5);  // unchanged after refusals
  EXPECT_FALSE(u.set_gains({1.0, 5.0}).has_value());
  EXPECT_DOUBLE_EQ(u.gains().kr, 5.0);
  const auto message = u.set_gains({2.0, 1.0});
  ASSERT_TRUE(message.has_value());
  EXPECT_NE(message->find("kp"), std::string::npos) << *message;
}

TEST(LeakyIntegrator, ConstructorThrowsOnBadConfiguration) {
  EXPECT_THROW(LeakyIntegrator({1.0, 1.0}, {2.0, 0.0}, {-1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(LeakyIntegrator({1.0, 1.0}, {0.5, 0.5}, {1.0, -1.0}), std::invalid_argument);
  EXPECT_THROW(LeakyIntegrator({-1.0, 1.0}, {0.0, 0.0}, {0.0, 0.0}), std::invalid_argument);
}

TEST(LeakyIntegrator, ResetClampsIntoRangeAndNarrowingRangeClampsState) {
  LeakyIntegrator u = make(1.0, 1.0, -0.1, 0.1);
  u.reset(0.5);
  EXPECT_DOUBLE_EQ(u.output(), 0.1);
  u.reset(std::numeric_limits<double>::quiet_NaN());
  EXPECT_DOUBLE_EQ(u.output(), 0.0);
  u.reset(0.08);
  EXPECT_FALSE(u.set_output_range({-0.05, 0.05}).has_value());
  EXPECT_DOUBLE_EQ(u.output(), 0.05);
}

}  // namespace
}  // namespace walk_control
