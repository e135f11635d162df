#include "walk_kinematics/leg_ik.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

namespace walk_kinematics {
namespace {

using test::surena_model;

constexpr double kPoseTolM = 1e-6;
constexpr double kPoseTolRad = 1e-6;

double rotation_distance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return std::abs(Eigen::AngleAxisd(a.transpose() * b).angle());
}

class LegIkTest : public ::testing::Test {
 protected:
  Eigen::Isometry3d fk(Foot leg, const LegJointVector& q) const {
    return ankle_in_pelvis(surena_model().leg_chain(leg), q);
  }
  LegIk ik_{surena_model()};
};

TEST_F(LegIkTest, RoundTripsThousandRandomConfigurationsPerLeg) {
  std::mt19937 rng(2024);
  for (const Foot leg : {Foot::kRight, Foot::kLeft}) {
    double worst_m = 0.0, worst_rad = 0.0, worst_q = 0.0;
    for (int sample = 0; sample < 1000; ++sample) {
      const LegJointVector q_true = test::random_leg_joints(surena_model(), leg, rng, 1e-4);
      const Eigen::Isometry3d target = fk(leg, q_true);
      const LegIkResult result = ik_.solve(leg, target);
      ASSERT_EQ(result.status, LegIkStatus::kOk) << "sample " << sample << " joint " << result.joint;
      const Eigen::Isometry3d reached = fk(leg, result.q);
      worst_m = std::max(worst_m, (reached.translation() - target.translation()).norm());
      worst_rad = std::max(worst_rad, rotation_distance(reached.linear(), target.linear()));
      worst_q = std::max(worst_q, (result.q - q_true).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst_m, kPoseTolM);
    EXPECT_LT(worst_rad, kPoseTolRad);
    // Within the limits the knee-positive branch is the only solution: the joints come back too.
    EXPECT_LT(worst_q, 1e-6);
  }
}

TEST_F(LegIkTest, ChoosesTheKneePositiveBranch) {
  LegJointVector q;
  q << 0.0, 0.0, -0.4, 0.8, -0.4, 0.0;
  const LegIkResult result = ik_.solve(Foot::kLeft, fk(Foot::kLeft, q));
  ASSERT_EQ(result.status, LegIkStatus::kOk);
  EXPECT_NEAR(result.q(kKnee), 0.8, 1e-9);
  EXPECT_NEAR(result.q(kHipPitch), -0.4, 1e-9);
}

TEST_F(LegIkTest, TooFarIsUnreachable) {
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() << 0.0, -0.0975, -0.75;  // 0.04 m beyond the 0.71 m straight leg
  const LegIkResult result = ik_.solve(Foot::kRight, target);
  EXPECT_EQ(result.status, LegIkStatus::kUnreachable);
  EXPECT_EQ(result.joint, -1);
  EXPECT_NEAR(result.q(kKnee), 0.0, 1e-12);  // best effort: straight leg pointing at the target
  EXPECT_NEAR(result.position_residual_m, 0.04, 1e-9);
}

TEST_F(LegIkTest, TooCloseIsUnreachable) {
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() << 0.0, 0.0975, -0.005;  // closer than |thigh - shank| = 0.01 m
  EXPECT_EQ(ik_.solve(Foot::kLeft, target).status, LegIkStatus::kUnreachable);
}

TEST_F(LegIkTest, StraightLegAtFullReachIsOk) {
  const LegIkResult result = ik_.solve(Foot::kRight, fk(Foot::kRight, LegJointVector::Zero()));
  EXPECT_EQ(result.status, LegIkStatus::kOk);
  EXPECT_LT(result.q.cwiseAbs().maxCoeff(), 1e-6);
}

struct LimitCase {
  Foot leg;
  LegJoint joint;
  double angle_rad;
};

class LegIkLimitTest : public LegIkTest, public ::testing::WithParamInterface<LimitCase> {};

TEST_P(LegIkLimitTest, ViolationIsReportedAndNotClamped) {
  const LimitCase& c = GetParam();
  LegJointVector q;
  q << 0.0, 0.0, -0.3, 0.6, -0.3, 0.0;
  q(c.joint) = c.angle_rad;
  const LegIkResult result = ik_.solve(c.leg, fk(c.leg, q));
  EXPECT_EQ(result.status, LegIkStatus::kJointLimit);
  EXPECT_EQ(result.joint, c.joint);
  EXPECT_NEAR(result.q(c.joint), c.angle_rad, 1e-9);
  EXPECT_LT(result.position_residual_m, kPoseTolM);
}

INSTANTIATE_TEST_SUITE_P(OutOfRange, LegIkLimitTest,
                         ::testing::Values(LimitCase{Foot::kRight, kHipYaw, 0.30},      // right yaw upper 9.6 deg
                                           LimitCase{Foot::kLeft, kHipYaw, -0.30},      // left mirrored: lower -9.6 deg
                                           LimitCase{Foot::kRight, kHipRoll, 0.30},     // right roll upper 11.7 deg
                                           LimitCase{Foot::kLeft, kHipRoll, -0.30},     // left roll lower -11.7 deg
                                           LimitCase{Foot::kRight, kHipPitch, -0.70},   // lower -30.5 deg
                                           LimitCase{Foot::kLeft, kKnee, 1.60},         // upper 83.5 deg
                                           LimitCase{Foot::kRight, kAnklePitch, 0.80},  // upper 40 deg
                                           LimitCase{Foot::kLeft, kAnkleRoll,
                                                     0.40}));  // left ankle roll upper 19 deg (mirrored)

TEST_F(LegIkTest, MirroredRangesAcceptTheLeftCounterpart) {
  LegJointVector q;
  q << 0.25, 0.5, -0.3, 0.6, -0.3, 0.35;  // beyond the right leg's yaw, roll and ankle-roll upper limits
  EXPECT_EQ(ik_.solve(Foot::kLeft, fk(Foot::kLeft, q)).status, LegIkStatus::kOk);
  EXPECT_EQ(ik_.solve(Foot::kRight, fk(Foot::kRight, q)).status, LegIkStatus::kJointLimit);
}

TEST_F(LegIkTest, JointExactlyAtItsLimitIsOk) {
  const JointLimits& yaw = surena_model().joint_limits(kHipYaw);
  LegJointVector q;
  q << yaw.upper_rad, 0.0, -0.3, 0.6, -0.3, 0.0;
  const LegIkResult result = ik_.solve(Foot::kRight, fk(Foot::kRight, q));
  EXPECT_EQ(result.status, LegIkStatus::kOk);
  EXPECT_NEAR(result.q(kHipYaw), yaw.upper_rad, 1e-9);
}

}  // namespace
}  // namespace walk_kinematics
