#include "walk_control/zmp_estimator.hpp"

#include <gtest/gtest.h>

#include "test_helpers.hpp"

#include <limits>
#include <stdexcept>

namespace walk_control {
namespace {

constexpr double kTol = 1e-12;
using test::kL;
using test::kR;

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

/// The ankle wrench produced by a point force applied at a world point (the foot's sole, by construction).
FootWrench wrench_from_point_force(const Eigen::Isometry3d& ankle_in_world, const Eigen::Vector3d& point_in_world,
                                   const Eigen::Vector3d& force_in_world) {
  FootWrench w;
  w.ankle_in_world = ankle_in_world;
  const Eigen::Matrix3d r_t = ankle_in_world.linear().transpose();
  w.force_in_ankle_n = r_t * force_in_world;
  w.moment_in_ankle_nm = r_t * (point_in_world - ankle_in_world.translation()).cross(force_in_world);
  return w;
}

TEST(ZmpEstimator, SingleFlatFootHandComputed) {
  // Ankle at (0.10, -0.10, 0.055): sole on the ground. fz = 500 N, fx = 20 N, CoP wanted at (+0.02, +0.01)
  // in the ankle frame: mx = py*fz + d*fy = 5 N m;  my = -d*fx - px*fz = -1.1 - 10 = -11.1 N m.
  PerFoot<FootWrench> feet;
  feet[kR].ankle_in_world = at(0.10, -0.10, 0.055);
  feet[kR].force_in_ankle_n = Eigen::Vector3d(20.0, 0.0, 500.0);
  feet[kR].moment_in_ankle_nm = Eigen::Vector3d(5.0, -11.1, 0.0);
  const ZmpEstimate z = ZmpEstimator(test::zmp_config()).estimate(feet);
  ASSERT_TRUE(z.valid);
  EXPECT_TRUE(z.cop_valid[kR]);
  EXPECT_FALSE(z.cop_valid[kL]);
  EXPECT_NEAR(z.zmp_in_world.x(), 0.12, kTol);
  EXPECT_NEAR(z.zmp_in_world.y(), -0.09, kTol);
  EXPECT_NEAR(z.zmp_in_world.z(), 0.0, kTol);
  EXPECT_NEAR(z.total_fz_n, 500.0, kTol);
}

TEST(ZmpEstimator, TwoFeetAreForceWeighted) {
  PerFoot<FootWrench> feet;
  feet[kR] = wrench_from_point_force(at(0.0, -0.1, 0.055), {0.01, -0.1, 0.0}, {0.0, 0.0, 300.0});
  feet[kL] = wrench_from_point_force(at(0.25, 0.1, 0.055), {0.27, 0.12, 0.0}, {0.0, 0.0, 100.0});
  const ZmpEstimate z = ZmpEstimator(test::zmp_config()).estimate(feet);
  ASSERT_TRUE(z.valid);
  EXPECT_NEAR(z.cop_in_world[kR].x(), 0.01, kTol);
  EXPECT_NEAR(z.cop_in_world[kL].y(), 0.12, kTol);
  EXPECT_NEAR(z.zmp_in_world.x(), (300.0 * 0.01 + 100.0 * 0.27) / 400.0, kTol);
  EXPECT_NEAR(z.zmp_in_world.y(), (300.0 * -0.1 + 100.0 * 0.12) / 400.0, kTol);
}

TEST(ZmpEstimator, TiltedFootOnAnObstacleFindsThePointOfApplication) {
  // Left ankle pitched 0.1 rad and rolled -0.05 rad; the force acts at a point on its sole.
  Eigen::Isometry3d pose = at(0.3, 0.1, 0.08);
  pose.linear() =
      (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Vector3d sole_point = pose * Eigen::Vector3d(0.05, -0.02, -0.055);
  PerFoot<FootWrench> feet;
  feet[kL] = wrench_from_point_force(pose, sole_point, {5.0, -3.0, 400.0});
  const ZmpEstimate z = ZmpEstimator(test::zmp_config()).estimate(feet);
  ASSERT_TRUE(z.cop_valid[kL]);
  EXPECT_NEAR((z.cop_in_world[kL] - sole_point).norm(), 0.0, 1e-12);
  EXPECT_NEAR(z.fz_in_world_n[kL], 400.0, 1e-9);
}

TEST(ZmpEstimator, ValidOnlyAboveTheMinimumForce) {
  PerFoot<FootWrench> feet;
  feet[kR] = wrench_from_point_force(at(0.0, -0.1, 0.055), {0.0, -0.1, 0.0}, {0.0, 0.0, 20.0});
  feet[kL] = wrench_from_point_force(at(0.0, 0.1, 0.055), {0.0, 0.1, 0.0}, {0.0, 0.0, 3.0});  // below 5 N
  const ZmpEstimate z = ZmpEstimator(test::zmp_config()).estimate(feet);
  EXPECT_TRUE(z.cop_valid[kR]);
  EXPECT_FALSE(z.cop_valid[kL]);
  EXPECT_NEAR(z.total_fz_n, 20.0, kTol);
  EXPECT_FALSE(z.valid);  // 20 N < 30 N
}

TEST(ZmpEstimator, NonFiniteWrenchIsExcluded) {
  PerFoot<FootWrench> feet;
  feet[kR] = wrench_from_point_force(at(0.0, -0.1, 0.055), {0.0, -0.1, 0.0}, {0.0, 0.0, 300.0});
  feet[kL] = wrench_from_point_force(at(0.0, 0.1, 0.055), {0.0, 0.1, 0.0}, {0.0, 0.0, 300.0});
  feet[kL].moment_in_ankle_nm.x() = std::numeric_limits<double>::quiet_NaN();
  const ZmpEstimate z = ZmpEstimator(test::zmp_config()).estimate(feet);
  ASSERT_TRUE(z.valid);
  EXPECT_FALSE(z.cop_valid[kL]);
  EXPECT_NEAR(z.zmp_in_world.y(), -0.1, kTol);
}

TEST(ZmpEstimator, RejectsBadConfiguration) {
  EXPECT_THROW(ZmpEstimator({-0.01, 5.0, 30.0}), std::invalid_argument);
  EXPECT_THROW(ZmpEstimator(ZmpEstimatorConfig{}), std::invalid_argument);  // no sole depth: the URDF's is needed
  EXPECT_THROW(ZmpEstimator({0.055, 0.0, 30.0}), std::invalid_argument);
  EXPECT_THROW(ZmpEstimator({0.055, 50.0, 30.0}), std::invalid_argument);
}

}  // namespace
}  // namespace walk_control
