#include <gtest/gtest.h>

#include <cmath>

#include "walk_kinematics/soft_reach.hpp"

namespace walk_kinematics {
namespace {

constexpr double kFull = 0.71;
constexpr double kBand = 0.005;

TEST(SoftReach, LeavesDistancesInsideTheFreeRangeAlone) {
  EXPECT_DOUBLE_EQ(soft_reach_distance(0.5, kFull, kBand), 0.5);
  EXPECT_DOUBLE_EQ(soft_reach_distance(kFull - 2 * kBand, kFull, kBand), kFull - 2 * kBand);
  EXPECT_DOUBLE_EQ(soft_reach_distance(0.8, kFull, 0.0), 0.8);  // disabled
}

TEST(SoftReach, NeverReachesFullExtensionAndIsSmoothAndMonotonic) {
  double previous = 0.0;
  const double h = 1e-7;
  for (double d = 0.6; d < 0.9; d += 0.0005) {
    const double s = soft_reach_distance(d, kFull, kBand);
    EXPECT_LT(s, kFull - kBand + 1e-12) << d;
    EXPECT_GE(s, previous) << d;
    previous = s;
    const double slope =
        (soft_reach_distance(d + h, kFull, kBand) - soft_reach_distance(d - h, kFull, kBand)) / (2 * h);
    EXPECT_GE(slope, 0.0) << d;
    if (d < kFull) EXPECT_GT(slope, 0.05) << d;  // still moving inside the leg's reach
    EXPECT_LE(slope, 1.0 + 1e-6) << d;
  }
  // Continuous slope at the start of the band.
  const double start = kFull - 2 * kBand;
  const double slope_in = (soft_reach_distance(start + h, kFull, kBand) - soft_reach_distance(start, kFull, kBand)) / h;
  EXPECT_NEAR(slope_in, 1.0, 1e-3);
}

TEST(SoftReach, MovesTheAnkleAlongTheHipAnkleLineOnly) {
  const Eigen::Vector3d hip(0.0, -0.0975, 0.0);
  Eigen::Isometry3d ankle = Eigen::Isometry3d::Identity();
  ankle.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  ankle.translation() = hip + Eigen::Vector3d(-0.2, 0.0, -0.69);  // 0.718 m: out of reach
  double shortened = 0.0;
  const Eigen::Isometry3d soft = soften_reach(ankle, hip, kFull, kBand, shortened);
  const Eigen::Vector3d before = ankle.translation() - hip;
  const Eigen::Vector3d after = soft.translation() - hip;
  EXPECT_GT(shortened, 0.0);
  EXPECT_NEAR(before.norm() - after.norm(), shortened, 1e-12);
  EXPECT_LT(after.norm(), kFull - kBand);
  EXPECT_NEAR(after.normalized().dot(before.normalized()), 1.0, 1e-12);
  EXPECT_TRUE(soft.linear().isApprox(ankle.linear()));

  ankle.translation() = hip + Eigen::Vector3d(0.0, 0.0, -0.6);  // inside: untouched
  const Eigen::Isometry3d same = soften_reach(ankle, hip, kFull, kBand, shortened);
  EXPECT_EQ(shortened, 0.0);
  EXPECT_TRUE(same.isApprox(ankle));
}

}  // namespace
}  // namespace walk_kinematics
