#include <gtest/gtest.h>

#include "walk_planner/swing_foot.hpp"

namespace walk_planner {
namespace {

const Eigen::Vector2d kFrom(0.0, 0.0975);
const Eigen::Vector2d kTo(0.5, 0.0975);
constexpr double kApex_m = 0.03;
constexpr double kDuration_s = 0.8;

TEST(SwingFoot, RestsAtBothEndsWithZeroVelocityAndAcceleration) {
  const SwingFoot swing(kFrom, kTo, kApex_m, kDuration_s);
  for (const double t : {0.0, kDuration_s}) {
    const FootMotion m = swing.at(t);
    EXPECT_LT(m.velocity.norm(), 1e-12) << "t = " << t;
    EXPECT_LT(m.acceleration.norm(), 1e-12) << "t = " << t;
    EXPECT_NEAR(m.position.z(), 0.0, 1e-12);
  }
  EXPECT_LT((swing.at(0.0).position.head<2>() - kFrom).norm(), 1e-12);
  EXPECT_LT((swing.at(kDuration_s).position.head<2>() - kTo).norm(), 1e-12);
  // Just inside the ends the motion starts gently: velocity O(t^2), acceleration O(t).
  EXPECT_LT(swing.at(1e-4).velocity.norm(), 1e-5);
  EXPECT_LT(swing.at(kDuration_s - 1e-4).acceleration.norm(), 0.1);
}

TEST(SwingFoot, ApexIsTheSwingHeightAtMidSwing) {
  const SwingFoot swing(kFrom, kTo, kApex_m, kDuration_s);
  EXPECT_NEAR(swing.at(0.5 * kDuration_s).position.z(), kApex_m, 1e-12);
  EXPECT_NEAR(swing.at(0.5 * kDuration_s).velocity.z(), 0.0, 1e-12);
  double highest_m = 0.0;
  for (int i = 0; i <= 800; ++i) {
    highest_m = std::max(highest_m, swing.at(i * kDuration_s / 800).position.z());
  }
  EXPECT_NEAR(highest_m, kApex_m, 1e-12);
}

TEST(SwingFoot, VelocityAndAccelerationAreTheDerivatives) {
  const SwingFoot swing(kFrom, kTo, kApex_m, kDuration_s);
  const double h = 1e-6;
  for (const double t : {0.1, 0.25, 0.4, 0.63}) {
    const Eigen::Vector3d numeric_velocity = (swing.at(t + h).position - swing.at(t - h).position) / (2 * h);
    const Eigen::Vector3d numeric_acceleration = (swing.at(t + h).velocity - swing.at(t - h).velocity) / (2 * h);
    EXPECT_LT((numeric_velocity - swing.at(t).velocity).norm(), 1e-6) << "t = " << t;
    EXPECT_LT((numeric_acceleration - swing.at(t).acceleration).norm(), 1e-5) << "t = " << t;
  }
}

TEST(SwingFoot, HoldsTheEndsOutsideTheSwing) {
  const SwingFoot swing(kFrom, kTo, kApex_m, kDuration_s);
  EXPECT_LT((swing.at(-0.3).position.head<2>() - kFrom).norm(), 1e-12);
  EXPECT_LT((swing.at(2.0).position.head<2>() - kTo).norm(), 1e-12);
  EXPECT_LT(swing.at(2.0).velocity.norm(), 1e-12);
}

}  // namespace
}  // namespace walk_planner
