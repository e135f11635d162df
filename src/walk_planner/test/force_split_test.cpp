#include <gtest/gtest.h>

#include "walk_planner/force_split.hpp"

namespace walk_planner {
namespace {

constexpr double kMass_kg = 43.8;
constexpr double kG = 9.81;
constexpr double kTol_n = 1e-9;
const Eigen::Vector2d kLeft(0.25, 0.0975);
const Eigen::Vector2d kRight(0.0, -0.0975);

TEST(ForceSplit, SharesFollowTheZmpAlongTheAnkleLineAndSumToWeight) {
  const ForceSplit split(kMass_kg, kG);
  for (const double alpha : {0.0, 0.2, 0.5, 0.77, 1.0}) {
    const Eigen::Vector2d zmp = kRight + alpha * (kLeft - kRight);
    const VerticalForces f = split.split(zmp, kLeft, kRight, Support::kDouble);
    EXPECT_NEAR(f.left_share, alpha, 1e-12);
    EXPECT_NEAR(f.left_n, alpha * kMass_kg * kG, kTol_n);
    EXPECT_NEAR(f.left_n + f.right_n, kMass_kg * kG, kTol_n);
  }
}

TEST(ForceSplit, OffLineZmpUsesItsProjection) {
  const ForceSplit split(kMass_kg, kG);
  const Eigen::Vector2d line = kLeft - kRight;
  const Eigen::Vector2d normal(-line.y(), line.x());
  const Eigen::Vector2d zmp = kRight + 0.3 * line + 0.2 * normal;
  EXPECT_NEAR(split.split(zmp, kLeft, kRight, Support::kDouble).left_share, 0.3, 1e-12);
}

TEST(ForceSplit, ClampsOutsideTheAnkles) {
  const ForceSplit split(kMass_kg, kG);
  const VerticalForces beyond_left = split.split(kLeft + (kLeft - kRight), kLeft, kRight, Support::kDouble);
  EXPECT_DOUBLE_EQ(beyond_left.left_share, 1.0);
  EXPECT_NEAR(beyond_left.right_n, 0.0, kTol_n);
  const VerticalForces beyond_right = split.split(kRight - (kLeft - kRight), kLeft, kRight, Support::kDouble);
  EXPECT_DOUBLE_EQ(beyond_right.left_share, 0.0);
  EXPECT_NEAR(beyond_right.right_n, kMass_kg * kG, kTol_n);
}

TEST(ForceSplit, StanceFootTakesAllInSingleSupport) {
  const ForceSplit split(kMass_kg, kG);
  const Eigen::Vector2d middle = 0.5 * (kLeft + kRight);
  EXPECT_NEAR(split.split(middle, kLeft, kRight, Support::kLeftFoot).left_n, kMass_kg * kG, kTol_n);
  EXPECT_NEAR(split.split(middle, kLeft, kRight, Support::kLeftFoot).right_n, 0.0, kTol_n);
  EXPECT_NEAR(split.split(middle, kLeft, kRight, Support::kRightFoot).right_n, kMass_kg * kG, kTol_n);
  EXPECT_NEAR(split.split(middle, kLeft, kRight, Support::kRightFoot).left_n, 0.0, kTol_n);
}

}  // namespace
}  // namespace walk_planner
