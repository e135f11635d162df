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
