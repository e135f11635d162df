#include "walk_control/dcm_observer.hpp"

#include <gtest/gtest.h>

namespace walk_control {
namespace {

constexpr double kDt = 0.005;
constexpr double kOmega = 4.0;

TEST(DcmObserver, TheFirstSampleTakesThePlansVelocity) {
  DcmObserver observer(0.05);
  const Eigen::Vector2d dcm = observer.update({0.1, 0.0}, Support::kRightFoot, {0.2, 0.0}, kOmega, kDt);
  EXPECT_NEAR(dcm.x(), 0.1 + 0.2 / kOmega, 1e-12);
}

TEST(DcmObserver, AConstantVelocityIsFoundFromTheCom) {
  DcmObserver observer(0.02);
  Eigen::Vector2d dcm;
  for (int k = 0; k < 200; ++k)
    dcm = observer.update({0.3 * k * kDt, -0.1 * k * kDt}, Support::kLeftFoot, {0.0, 0.0}, kOmega, kDt);
  EXPECT_NEAR(observer.com_velocity_mps().x(), 0.3, 1e-6);
  EXPECT_NEAR(dcm.y(), -0.1 * 199 * kDt - 0.1 / kOmega, 1e-6);
}

TEST(DcmObserver, ASupportChangeRestartsTheVelocityInsteadOfDifferentiatingTheJump) {
  DcmObserver observer(0.02);
  observer.update({0.0, 0.0}, Support::kRightFoot, {0.0, 0.0}, kOmega, kDt);
  observer.update({0.05, 0.0}, Support::kDouble, {0.25, 0.0}, kOmega, kDt);  // the anchor moved 5 cm
  EXPECT_NEAR(observer.com_velocity_mps().x(), 0.25, 1e-12);
}

}  // namespace
}  // namespace walk_control
