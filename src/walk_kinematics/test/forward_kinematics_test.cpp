#include "walk_kinematics/forward_kinematics.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace walk_kinematics {
namespace {

using test::surena_model;

constexpr double kTolM = 1e-12;
constexpr double kHalfPi = 1.57079632679489661923;

class ForwardKinematicsTest : public ::testing::Test {
 protected:
  Eigen::Vector3d position_of(const std::string& frame) const {
    return fk_.world_pose(surena_model().require_frame(frame)).translation();
  }
  Eigen::Matrix3d rotation_of(const std::string& frame) const {
    return fk_.world_pose(surena_model().require_frame(frame)).linear();
  }
  ForwardKinematics fk_{surena_model()};
  JointVector q_ = JointVector::Zero();
};

TEST_F(ForwardKinematicsTest, ZeroPoseStraightLegs) {
  fk_.update(Eigen::Isometry3d::Identity(), q_);
  EXPECT_TRUE(position_of("r_foot").isApprox(Eigen::Vector3d(0, -0.0975, -0.71), kTolM));
  EXPECT_TRUE(position_of("r_ft").isApprox(Eigen::Vector3d(0, -0.0975, -0.71), kTolM));
  EXPECT_TRUE(position_of("l_sole").isApprox(Eigen::Vector3d(0, 0.0975, -0.765), kTolM));
  EXPECT_TRUE(position_of("r_bump_A").isApprox(Eigen::Vector3d(0.165, -0.0225, -0.765), kTolM));
  EXPECT_TRUE(position_of("l_bump_C").isApprox(Eigen::Vector3d(-0.085, 0.0225, -0.765), kTolM));
  EXPECT_TRUE(position_of("l_hip_yaw_link").isApprox(Eigen::Vector3d(0, 0.0975, 0.11), kTolM));
  EXPECT_LT(position_of("imu").norm(), kTolM);
  EXPECT_TRUE(rotation_of("l_foot").isIdentity(kTolM));
}

TEST_F(ForwardKinematicsTest, KneeAtNinetyDegreesPutsTheShankHorizontalBackwards) {
  q_(kKnee) = kHalfPi;
  fk_.update(Eigen::Isometry3d::Identity(), q_);
  EXPECT_TRUE(position_of("r_foot").isApprox(Eigen::Vector3d(-0.35, -0.0975, -0.36), kTolM));
  Eigen::Matrix3d ry90;
  ry90 << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  EXPECT_TRUE(rotation_of("r_foot").isApprox(ry90, kTolM));
  // The foot z axis now points along world +x, so the sole (at foot -z) is 0.055 m behind the ankle.
  EXPECT_TRUE(position_of("r_sole").isApprox(Eigen::Vector3d(-0.405, -0.0975, -0.36), kTolM));
}

TEST_F(ForwardKinematicsTest, PositiveHipRollSwingsTheLegTowardPlusY) {
  q_(kHipRoll) = 0.2;
  fk_.update(Eigen::Isometry3d::Identity(), q_);
  const Eigen::Vector3d expected(0.0, -0.0975 + 0.71 * std::sin(0.2), -0.71 * std::cos(0.2));
  EXPECT_TRUE(position_of("r_foot").isApprox(expected, kTolM));
}

TEST_F(ForwardKinematicsTest, HipYawTurnsTheFootAboutTheLegAxis) {
  q_(first_joint_of(Foot::kLeft) + kHipYaw) = 0.2;
  fk_.update(Eigen::Isometry3d::Identity(), q_);
  EXPECT_TRUE(position_of("l_foot").isApprox(Eigen::Vector3d(0, 0.0975, -0.71), kTolM));
  const double c = std::cos(0.2), s = std::sin(0.2);
  const Eigen::Vector3d bump_a(0.165 * c - 0.075 * s, 0.0975 + 0.165 * s + 0.075 * c, -0.765);
  EXPECT_TRUE(position_of("l_bump_A").isApprox(bump_a, kTolM));
}

TEST_F(ForwardKinematicsTest, FloatingBasePoseComposes) {
  Eigen::Isometry3d world_T_pelvis = Eigen::Isometry3d::Identity();
  world_T_pelvis.translation() << 1.0, 2.0, 0.7;
  world_T_pelvis.linear() = Eigen::AngleAxisd(kHalfPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  fk_.update(world_T_pelvis, q_);
  // Pelvis +x points along world +y: the right hip (pelvis -y) lies at world +x.
  EXPECT_TRUE(position_of("r_foot").isApprox(Eigen::Vector3d(1.0975, 2.0, -0.01), kTolM));
}

TEST_F(ForwardKinematicsTest, ZeroPoseComMatchesHandSum) {
  fk_.update(Eigen::Isometry3d::Identity(), q_);
  // Link masses [kg] and their CoM in pelvis at zero pose [m], from the URDF's comment block.
  const double leg_z = 3.17 * 0.055 + 2.44 * 0.0 + 5.4 * -0.18 + 2.24 * -0.535 + 0.19 * -0.71 + 1.81 * -0.74;
  const double leg_x = 1.81 * 0.035;
  const Eigen::Vector3d expected(2.0 * leg_x / 43.75, 0.0, (13.25 * 0.10 + 2.0 * leg_z) / 43.75);
  EXPECT_TRUE(fk_.com_in_world().isApprox(expected, 1e-12)) << fk_.com_in_world().transpose();

  Eigen::Isometry3d world_T_pelvis = Eigen::Isometry3d::Identity();
  world_T_pelvis.translation() << 0.3, -0.1, 0.8;
  world_T_pelvis.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  fk_.update(world_T_pelvis, q_);
  EXPECT_TRUE(fk_.com_in_world().isApprox(world_T_pelvis * expected, 1e-12));
}

TEST_F(ForwardKinematicsTest, LegChainAgreesWithWholeBodyFk) {
  std::mt19937 rng(7);
  for (int sample = 0; sample < 50; ++sample) {
    q_.head<6>() = test::random_leg_joints(surena_model(), Foot::kRight, rng, 0.0);
    q_.tail<6>() = test::random_leg_joints(surena_model(), Foot::kLeft, rng, 0.0);
    fk_.update(Eigen::Isometry3d::Identity(), q_);
    for (const Foot leg : {Foot::kRight, Foot::kLeft}) {
      const Eigen::Isometry3d chain =
          ankle_in_pelvis(surena_model().leg_chain(leg), q_.segment<6>(first_joint_of(leg)));
      EXPECT_TRUE(chain.isApprox(fk_.world_pose(surena_model().foot_frame(leg)), 1e-12));
    }
  }
}

TEST(LegJacobian, MatchesCentralFiniteDifferences) {
  constexpr double kStep = 1e-6;
  constexpr double kTol = 1e-7;  // central differences: O(h^2) truncation plus round-off ~1e-10
  std::mt19937 rng(11);
  for (const Foot leg : {Foot::kRight, Foot::kLeft}) {
    const LegChain& chain = surena_model().leg_chain(leg);
    for (int sample = 0; sample < 100; ++sample) {
      const LegJointVector q = test::random_leg_joints(surena_model(), leg, rng, 0.0);
      const Matrix6d jacobian = ankle_jacobian_in_pelvis(chain, q);
      for (int k = 0; k < kLegJointCount; ++k) {
        LegJointVector plus = q, minus = q;
        plus(k) += kStep;
        minus(k) -= kStep;
        const Eigen::Isometry3d a = ankle_in_pelvis(chain, plus), b = ankle_in_pelvis(chain, minus);
        const Eigen::Vector3d linear = (a.translation() - b.translation()) / (2.0 * kStep);
        const Eigen::AngleAxisd delta(a.linear() * b.linear().transpose());
        const Eigen::Vector3d angular = delta.angle() * delta.axis() / (2.0 * kStep);
        EXPECT_LT((jacobian.block<3, 1>(0, k) - linear).norm(), kTol) << "joint " << k;
        EXPECT_LT((jacobian.block<3, 1>(3, k) - angular).norm(), kTol) << "joint " << k;
      }
    }
  }
}

}  // namespace
}  // namespace walk_kinematics
