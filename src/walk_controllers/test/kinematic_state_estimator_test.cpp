#include <gtest/gtest.h>

#include "walk_controllers/kinematic_state_estimator.hpp"
#include "walk_kinematics/whole_body_placement.hpp"

using namespace walk_controllers;

namespace {

const walk_kinematics::RobotModel& model() {
  static const auto m = walk_kinematics::RobotModel::load_urdf_file(WALK_SOURCE_ROOT "/config/robot/surena_v.urdf");
  return m;
}

// A placed stance (the commander's own solver), so the estimator has a known truth to recover.
walk_kinematics::PlacementOutput stance(const Eigen::Matrix3d& pelvis_rotation, double step_x) {
  walk_kinematics::WholeBodyPlacement placement(model());
  walk_kinematics::PlacementInput in;
  in.com_in_world = {0.5 * step_x + 0.01, 0.02, 0.60};
  in.right_ankle_in_world.translation() = Eigen::Vector3d(0.0, -0.0975, 0.055);
  in.left_ankle_in_world.translation() = Eigen::Vector3d(step_x, 0.0975, 0.055);
  in.pelvis_rotation_in_world = pelvis_rotation;
  return placement.solve(in);
}

}  // namespace

TEST(KinematicStateEstimator, RecoversComAndFeetOfAKnownStance) {
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const auto truth = stance(tilt, 0.1);
  ASSERT_EQ(truth.status, walk_kinematics::PlacementStatus::kOk);
  KinematicStateEstimator estimator(model());
  KinematicInput in;
  in.q_rad = truth.q;
  in.pelvis_orientation_in_world = Eigen::Quaterniond(tilt);
  in.planned_ankle_in_world = {Eigen::Vector3d(0.0, -0.0975, 0.055), Eigen::Vector3d(0.1, 0.0975, 0.055)};
  for (auto support :
       {walk_control::Support::kDouble, walk_control::Support::kRightFoot, walk_control::Support::kLeftFoot}) {
    in.support = support;
    const auto out = estimator.estimate(in);
    EXPECT_LT((out.com_in_world - Eigen::Vector3d(0.06, 0.02, 0.60)).norm(), 1e-6);
    EXPECT_LT((out.world_T_pelvis.translation() - truth.world_T_pelvis.translation()).norm(), 1e-6);
    EXPECT_LT((out.ankle_in_world[1].translation() - in.planned_ankle_in_world[1]).norm(), 1e-6);
  }
}

TEST(KinematicStateEstimator, AnchorsOnTheSupportFootWhenTheOtherIsOff) {
  const auto truth = stance(Eigen::Matrix3d::Identity(), 0.0);
  KinematicStateEstimator estimator(model());
  KinematicInput in;
  in.q_rad = truth.q;
  in.support = walk_control::Support::kRightFoot;
  // The plan put the (swinging) left foot elsewhere: only the right one anchors.
  in.planned_ankle_in_world = {Eigen::Vector3d(0.0, -0.0975, 0.055), Eigen::Vector3d(0.3, 0.0975, 0.1)};
  const auto out = estimator.estimate(in);
  EXPECT_LT((out.ankle_in_world[0].translation() - in.planned_ankle_in_world[0]).norm(), 1e-9);
  EXPECT_LT((out.ankle_in_world[1].translation() - Eigen::Vector3d(0.0, 0.0975, 0.055)).norm(), 1e-6);
}

// The torque of the links' weight about joint j, from the potential energy: tau = -dV/dq_j with
// V = m g z_com (the pelvis held, upright), by central differences of the forward kinematics.
double weight_torque_by_energy(const walk_kinematics::JointVector& q, int j) {
  walk_kinematics::ForwardKinematics fk(model());
  const double h = 1e-6;
  auto potential = [&](double dq) {
    walk_kinematics::JointVector moved = q;
    moved(j) += dq;
    fk.update(Eigen::Isometry3d::Identity(), moved);
    return model().total_mass_kg() * 9.81 * fk.com_in_world().z();
  };
  return -(potential(h) - potential(-h)) / (2.0 * h);
}

// A leg's joints deflect by (J^T w + the links' weight) / k. Checked for the loaded right hip roll against
// the torque of the ankle's load about the joint's own axis, tau = a . ((p_ankle - p_joint) x F), from the
// forward kinematics, plus the weight's torque from the potential energy; the unloaded left hip roll gets
// its weight's alone, and a rigid joint (k = 0) nothing.
TEST(KinematicStateEstimator, AddsTheLegsDeflectionToTheEncoders) {
  const auto truth = stance(Eigen::Matrix3d::Identity(), 0.1);
  ASSERT_EQ(truth.status, walk_kinematics::PlacementStatus::kOk);
  walk_kinematics::JointVector stiffness = walk_kinematics::JointVector::Zero();
  stiffness(1) = 1500.0;  // r_hip_roll
  stiffness(7) = 1500.0;  // l_hip_roll
  KinematicStateEstimator estimator(model(), stiffness);
  KinematicInput in;
  in.q_rad = truth.q;
  in.support = walk_control::Support::kRightFoot;
  in.planned_ankle_in_world = {Eigen::Vector3d(0.0, -0.0975, 0.055), Eigen::Vector3d(0.1, 0.0975, 0.055)};
  in.ankle_force_n[0] = {5.0, -20.0, 430.0};  // ankle axes, the ground's push
  in.ankle_moment_nm[0] = {1.0, -2.0, 0.0};
  estimator.estimate(in);

  walk_kinematics::ForwardKinematics fk(model());
  fk.update(Eigen::Isometry3d::Identity(), truth.q);  // the pelvis frame as world
  const int foot = model().foot_frame(walk_kinematics::Foot::kRight);
  const Eigen::Isometry3d& hip = fk.world_pose(model().joint_child_frame(1));
  const Eigen::Vector3d axis = hip.linear() * model().frame(model().joint_child_frame(1)).axis_in_joint;
  const Eigen::Matrix3d ankle_rotation = fk.world_pose(foot).linear();
  const Eigen::Vector3d force = ankle_rotation * in.ankle_force_n[0];
  const Eigen::Vector3d moment = ankle_rotation * in.ankle_moment_nm[0];
  const Eigen::Vector3d lever = fk.world_pose(foot).translation() - hip.translation();
  const double tau = axis.dot(moment + lever.cross(force));
  EXPECT_GT(std::abs(tau), 1.0);
  const double right_weight = weight_torque_by_energy(truth.q, 1);
  const double left_weight = weight_torque_by_energy(truth.q, 7);
  EXPECT_GT(std::abs(left_weight), 0.1);  // the stance pose's legs are not plumb under their hips
  EXPECT_NEAR(estimator.deflection_rad()(1), (tau + right_weight) / 1500.0, 1e-8);
  EXPECT_NEAR(estimator.deflection_rad()(7), left_weight / 1500.0, 1e-8);
  for (int j : {0, 2, 3, 4, 5, 6, 8, 9, 10, 11}) EXPECT_EQ(estimator.deflection_rad()(j), 0.0) << j;
}
