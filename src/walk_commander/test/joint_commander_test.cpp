#include <gtest/gtest.h>

#include <cmath>

#include "test_targets.hpp"
#include "walk_commander/joint_commander.hpp"
#include "walk_kinematics/forward_kinematics.hpp"

using namespace walk_commander;

namespace {

const walk_kinematics::RobotModel& model() {
  static const auto m = walk_kinematics::RobotModel::load_urdf_file(WALK_SOURCE_ROOT "/config/robot/surena_v.urdf");
  return m;
}

walk_kinematics::JointVector to_eigen(const walk_control::JointVector& q) {
  walk_kinematics::JointVector out;
  for (int j = 0; j < 12; ++j) out(j) = q[static_cast<std::size_t>(j)];
  return out;
}

// Runs the commander on a constant target until the blend is over.
CommandOutput settle(JointCommander& commander, const GaitTarget& target, double seconds) {
  CommandOutput out;
  for (int i = 0; i < static_cast<int>(seconds / 0.005); ++i) out = commander.compute(target, 0.005);
  return out;
}

}  // namespace

TEST(JointCommander, NothingBeforeReset) {
  JointCommander commander(model(), {});
  EXPECT_EQ(commander.compute(standing_target(), 0.005).status, CommandStatus::kNotReset);
}

TEST(JointCommander, PlacesTheWholeBodyComAndTheAnkles) {
  JointCommander commander(model(), {0.5, 1.0});
  commander.reset({});
  const auto target = standing_target(0.61);
  const auto out = settle(commander, target, 2.0);
  ASSERT_EQ(out.status, CommandStatus::kOk);
  walk_kinematics::ForwardKinematics fk(model());
  fk.update(out.world_T_pelvis, to_eigen(out.q_rad));
  EXPECT_LT((fk.com_in_world() - target.com_in_world).norm(), 1e-6);
  const auto right = fk.world_pose(model().foot_frame(walk_kinematics::Foot::kRight));
  EXPECT_LT((right.translation() - target.ankle[0].position_in_world).norm(), 1e-6);
  EXPECT_GT(out.world_T_pelvis.translation().z(), target.com_in_world.z() + 0.05);  // heavy legs: pelvis above CoM
}

TEST(JointCommander, ABackwardPelvisLeanMovesTheHipsTowardsExtensionAndKeepsTheTargets) {
  JointCommander upright(model(), {0.5, 1.0});
  JointCommander leaning(model(), {0.5, 1.0, -0.1});
  upright.reset({});
  leaning.reset({});
  const auto target = standing_target(0.61);
  const auto straight = settle(upright, target, 2.0);
  const auto leaned = settle(leaning, target, 2.0);
  ASSERT_EQ(leaned.status, CommandStatus::kOk);
  const Eigen::Vector3d pelvis_x = leaned.world_T_pelvis.rotation().col(0);
  EXPECT_NEAR(std::atan2(pelvis_x.z(), pelvis_x.x()), 0.1, 1e-9);  // the nose is up by 0.1 rad
  for (const int hip_pitch : {2, 8}) EXPECT_GT(leaned.q_rad[hip_pitch], straight.q_rad[hip_pitch] + 0.05);
  walk_kinematics::ForwardKinematics fk(model());
  fk.update(leaned.world_T_pelvis, to_eigen(leaned.q_rad));
  EXPECT_LT((fk.com_in_world() - target.com_in_world).norm(), 1e-6);
  const auto left = fk.world_pose(model().foot_frame(walk_kinematics::Foot::kLeft));
  EXPECT_LT((left.translation() - target.ankle[1].position_in_world).norm(), 1e-6);
}

TEST(JointCommander, BlendsFromTheMeasuredPoseWithoutAJump) {
  JointCommander commander(model(), {1.0, 1.0});
  walk_control::JointVector measured{};
  measured[3] = measured[9] = 1.0;  // knees bent more than the target needs
  commander.reset(measured);
  const auto first = commander.compute(standing_target(), 0.005);
  for (std::size_t j = 0; j < 12; ++j) EXPECT_NEAR(first.q_rad[j], measured[j], 1e-3) << j;
  const auto settled = settle(commander, standing_target(), 1.5);
  EXPECT_GT(std::fabs(settled.q_rad[3] - 1.0), 0.2);  // it did move to the IK solution
}

TEST(JointCommander, UnreachableTargetIsReportedClampedAndRateLimited) {
  JointCommander commander(model(), {0.0, 1.0});
  commander.reset({});
  const auto good = settle(commander, standing_target(), 0.5);
  auto bad = standing_target();
  bad.ankle[0].position_in_world.x() = 1.5;  // far beyond the leg's reach
  const auto out = commander.compute(bad, 0.005);
  EXPECT_EQ(out.status, CommandStatus::kPlacementFailed);
  EXPECT_EQ(commander.placement_failures(), 1u);
  for (std::size_t j = 0; j < 12; ++j) {
    const auto& limits = model().joint_limits(static_cast<int>(j));
    EXPECT_LE(std::fabs(out.q_rad[j] - good.q_rad[j]), limits.velocity_rad_s * 0.005 + 1e-12) << j;
    EXPECT_GE(out.q_rad[j], limits.lower_rad);
    EXPECT_LE(out.q_rad[j], limits.upper_rad);
  }
}

TEST(JointCommander, FirstTickWithoutElapsedTimeKeepsTheMeasuredPose) {
  JointCommander commander(model(), {1.0, 1.0});
  walk_control::JointVector measured{};
  measured[3] = 0.4;
  commander.reset(measured);
  const auto out = commander.compute(standing_target(), 0.0);
  EXPECT_EQ(out.status, CommandStatus::kOk);
  EXPECT_EQ(out.q_rad, measured);
}

TEST(JointCommander, NanTargetNeverReachesTheJoints) {
  JointCommander commander(model(), {0.0, 1.0});
  commander.reset({});
  const auto good = settle(commander, standing_target(), 0.5);
  auto bad = standing_target();
  bad.com_in_world.x() = std::nan("");
  const auto held = commander.compute(bad, 0.005);
  EXPECT_NE(held.status, CommandStatus::kOk);
  for (std::size_t j = 0; j < 12; ++j) {
    EXPECT_TRUE(std::isfinite(held.q_rad[j]));
    EXPECT_NEAR(held.q_rad[j], good.q_rad[j], 1e-12);
  }
}

TEST(JointCommander, RespectsJointVelocityLimits) {
  JointCommander commander(model(), {0.0, 0.5});  // no blend: only the limiter stands in the way
  walk_control::JointVector measured{};
  measured[3] = measured[9] = 1.2;
  commander.reset(measured);
  const auto out = commander.compute(standing_target(), 0.005);
  const double max_step = model().joint_limits(3).velocity_rad_s * 0.5 * 0.005;
  EXPECT_NEAR(std::fabs(out.q_rad[3] - 1.2), max_step, 1e-12);
  EXPECT_NE(out.rate_limited_mask, 0);
}

namespace {

// Left foot a little forward in the air, right foot supporting, CoM over it; the layers lift the left ankle by
// lift_m on top of the plan, which asks the left hip for more flexion than its limit allows.
GaitTarget forward_swing_lifted_by(double lift_m) {
  GaitTarget t = standing_target(0.61);
  t.com_in_world = {0.03, -0.06, 0.61};
  t.ankle[1].position_in_world = {0.02, 0.0975, 0.055 + 0.03 + lift_m};
  t.ankle[1].correction_dz_m = lift_m;
  return t;
}

constexpr int kLeftHipPitch = 8;

}  // namespace

TEST(JointCommander, ALiftTheHipCannotReachIsGivenUpBeforeTheStepLength) {
  const double hip_lower_rad = model().joint_limits(kLeftHipPitch).lower_rad;
  const auto target = forward_swing_lifted_by(0.03);
  JointCommander yielding(model(), {0.5, 1.0});
  CommanderConfig clamping_config{0.5, 1.0};
  clamping_config.lift_yields_to_hip_limit = false;
  JointCommander clamping(model(), clamping_config);
  yielding.reset({});
  clamping.reset({});
  const auto yielded = settle(yielding, target, 2.0);
  const auto clamped = settle(clamping, target, 2.0);
  walk_kinematics::ForwardKinematics fk(model());
  const auto left_ankle = [&](const CommandOutput& out) {
    fk.update(out.world_T_pelvis, to_eigen(out.q_rad));
    return fk.world_pose(model().foot_frame(walk_kinematics::Foot::kLeft)).translation();
  };

  // Without yielding the hip is clamped at its limit and the foot ends up behind its target.
  ASSERT_NEAR(clamped.q_rad[kLeftHipPitch], hip_lower_rad, 1e-9);
  EXPECT_EQ(clamped.lift_given_up_m[1], 0.0);
  EXPECT_LT(left_ankle(clamped).x(), target.ankle[1].position_in_world.x() - 0.01);

  // Yielding keeps x and y and gives up only part of the lift: the hip just fits.
  const double given_up_m = yielded.lift_given_up_m[1];
  EXPECT_GT(given_up_m, 0.0);
  EXPECT_LT(given_up_m, 0.03);
  EXPECT_EQ(yielded.lift_given_up_m[0], 0.0);
  EXPECT_GE(yielded.q_rad[kLeftHipPitch], hip_lower_rad);
  EXPECT_LT(yielded.q_rad[kLeftHipPitch], hip_lower_rad + 0.01);
  const Eigen::Vector3d reached = left_ankle(yielded);
  EXPECT_NEAR(reached.x(), target.ankle[1].position_in_world.x(), 1e-6);
  EXPECT_NEAR(reached.y(), target.ankle[1].position_in_world.y(), 1e-6);
  EXPECT_NEAR(reached.z(), target.ankle[1].position_in_world.z() - given_up_m, 1e-6);
}

TEST(JointCommander, APlannedHeightIsNeverGivenUp) {
  // The same reach with no layer lift: nothing to give up, the hip is clamped as before.
  GaitTarget target = forward_swing_lifted_by(0.03);
  target.ankle[1].correction_dz_m = 0.0;
  JointCommander commander(model(), {0.5, 1.0});
  commander.reset({});
  const auto out = settle(commander, target, 2.0);
  EXPECT_EQ(out.lift_given_up_m[1], 0.0);
  EXPECT_EQ(out.status, CommandStatus::kPlacementFailed);
}
