#include "walk_control/dcm_observer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace walk_control {
namespace {

constexpr double kDt = 0.005;
constexpr double kOmega = 3.8;

DcmObserverInput sample(const Eigen::Vector2d& com, const Eigen::Vector2d& zmp, Support support = Support::kRightFoot) {
  DcmObserverInput input;
  input.com_m = com;
  input.zmp_m = zmp;
  input.support = support;
  input.omega_per_s = kOmega;
  return input;
}

TEST(DcmObserver, TheFirstSampleTakesThePlansVelocity) {
  DcmObserver observer;
  auto input = sample({0.1, 0.0}, {0.1, 0.0});
  input.planned_velocity_mps = {0.2, 0.0};
  EXPECT_NEAR(observer.update(input, kDt).x(), 0.1 + 0.2 / kOmega, 1e-12);
}

// A LIPM falling away from its ZMP, c(t) = p + c0 cosh(w t) + v0 / w sinh(w t), seen through noisy kinematics:
// with 5 mm of noise per sample the observed DCM stays within 1 cm of the true one (a finite difference
// over one tick would err by 0.005 * sqrt(2) / (0.005 * 3.8) = 37 cm).
TEST(DcmObserver, ItFollowsALipmThroughNoisyKinematics) {
  DcmObserver observer;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.005);
  const double c0 = 0.01, v0 = -0.02;
  double worst = 0.0;
  for (int k = 0; k < 160; ++k) {
    const double t = k * kDt;
    const double c = c0 * std::cosh(kOmega * t) + v0 / kOmega * std::sinh(kOmega * t);
    const double v = c0 * kOmega * std::sinh(kOmega * t) + v0 * std::cosh(kOmega * t);
    auto input = sample({c + noise(rng), 0.0}, {0.0, 0.0});
    input.planned_velocity_mps = {v0, 0.0};
    const double dcm = observer.update(input, kDt).x();
    if (t > 0.3) worst = std::max(worst, std::abs(dcm - (c + v / kOmega)));
  }
  EXPECT_LT(worst, 0.01);
}

TEST(DcmObserver, ASupportChangeMovesThePositionAndKeepsTheVelocity) {
  DcmObserver observer;
  auto first = sample({0.0, 0.0}, {0.0, 0.0});
  first.planned_velocity_mps = {0.25, 0.0};
  observer.update(first, kDt);
  observer.update(sample({0.05, 0.0}, {0.05, 0.0}, Support::kDouble), kDt);  // the anchor moved 5 cm
  EXPECT_NEAR(observer.com_m().x(), 0.05, 1e-12);
  EXPECT_NEAR(observer.com_velocity_mps().x(), 0.25, 1e-12);
}

}  // namespace
}  // namespace walk_control
