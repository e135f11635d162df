#include "walk_control/force_distribution.hpp"

#include <gtest/gtest.h>

namespace walk_control {
namespace {

constexpr double kTol = 1e-9;
const PerFoot<Eigen::Vector2d> kAnkles{Eigen::Vector2d(0.1, -0.1), Eigen::Vector2d(0.3, 0.1)};  // right, left
const double kTotal_n = 500.0;

TEST(ForceDistribution, ZmpOnAnAnkleLoadsOnlyThatFoot) {
  auto fz = desired_vertical_forces(kAnkles[index(Foot::kRight)], kAnkles, kTotal_n);
  EXPECT_NEAR(fz[index(Foot::kRight)], kTotal_n, kTol);
  EXPECT_NEAR(fz[index(Foot::kLeft)], 0.0, kTol);
  fz = desired_vertical_forces(kAnkles[index(Foot::kLeft)], kAnkles, kTotal_n);
  EXPECT_NEAR(fz[index(Foot::kLeft)], kTotal_n, kTol);
}

TEST(ForceDistribution, SplitIsTheZmpPositionAlongTheAnkleSegment) {
  // A quarter of the way from the right ankle, and off the segment sideways (projection ignores that).
  const Eigen::Vector2d zmp = Eigen::Vector2d(0.15, -0.05) + Eigen::Vector2d(0.02, -0.02);
  const auto fz = desired_vertical_forces(zmp, kAnkles, kTotal_n);
  EXPECT_NEAR(fz[index(Foot::kLeft)], 0.25 * kTotal_n, kTol);
  EXPECT_NEAR(fz[index(Foot::kRight)], 0.75 * kTotal_n, kTol);
}

TEST(ForceDistribution, ZmpBeyondAnAnkleIsClamped) {
  const auto fz = desired_vertical_forces(Eigen::Vector2d(0.5, 0.3), kAnkles, kTotal_n);
  EXPECT_NEAR(fz[index(Foot::kLeft)], kTotal_n, kTol);
  EXPECT_NEAR(fz[index(Foot::kRight)], 0.0, kTol);
}

TEST(ForceDistribution, CoincidentAnklesSplitEqually) {
  const PerFoot<Eigen::Vector2d> same{Eigen::Vector2d(0.1, 0.0), Eigen::Vector2d(0.1, 0.0)};
  const auto fz = desired_vertical_forces(Eigen::Vector2d(0.3, 0.0), same, kTotal_n);
  EXPECT_NEAR(fz[0], 250.0, kTol);
  EXPECT_NEAR(fz[1], 250.0, kTol);
}

}  // namespace
}  // namespace walk_control
