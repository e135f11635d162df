// The configured initial stance: the CoM height the planner expects (0.61-0.62 m), soles flat, feet
// 0.195 m apart, within the joint ranges; and in the simulator it stands.
#include <gtest/gtest.h>

#include <cmath>

#include "initial_pose.hpp"
#include "node_test_support.hpp"
#include "walk_kinematics/forward_kinematics.hpp"
#include "walk_sim/simulation.hpp"

namespace walk_sim::node {
namespace {

using walk_kinematics::Foot;

class InitialPose : public ::testing::Test {
 protected:
  SimNodeConfig config = test::repo_sim_config();
  walk_kinematics::RobotModel model = walk_kinematics::RobotModel::load_urdf_file(config.urdf_path);
};

TEST_F(InitialPose, KinematicsStandsAtThePlannedCoMHeightWithFeetFlat) {
  const JointArray q = standing_pose(config.stance, model);
  walk_kinematics::ForwardKinematics fk(model);
  walk_kinematics::JointVector qv;
  for (std::size_t j = 0; j < kJointCount; ++j) qv[j] = q[j];
  fk.update(Eigen::Isometry3d::Identity(), qv);
  const auto right_sole = fk.world_pose(model.require_frame("r_sole"));
  const auto left_sole = fk.world_pose(model.require_frame("l_sole"));
  const double ground_z = right_sole.translation().z();
  EXPECT_NEAR(left_sole.translation().z(), ground_z, 1e-9);
  const double com_height = fk.com_in_world().z() - ground_z;
  EXPECT_GT(com_height, 0.61);
  EXPECT_LT(com_height, 0.62);
  for (const auto& sole : {right_sole, left_sole}) {
    EXPECT_LT(Eigen::AngleAxisd(sole.rotation()).angle(), 1e-9) << "sole parallel to the pelvis (flat)";
  }
  const double left_y = fk.world_pose(model.foot_frame(Foot::kLeft)).translation().y();
  const double right_y = fk.world_pose(model.foot_frame(Foot::kRight)).translation().y();
  EXPECT_NEAR(left_y - right_y, 0.195, 1e-9);
  // CoM over the support: between the heels (-0.09) and the toes (+0.16) of the ankles.
  const double com_ahead_of_ankle =
      fk.com_in_world().x() - fk.world_pose(model.foot_frame(Foot::kLeft)).translation().x();
  EXPECT_GT(com_ahead_of_ankle, 0.0);
  EXPECT_LT(com_ahead_of_ankle, 0.05);
  const JointRanges ranges = joint_ranges(model);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    EXPECT_GE(q[j], ranges.lower_rad[j]);
    EXPECT_LE(q[j], ranges.upper_rad[j]);
  }
  EXPECT_NEAR(q[2], -0.275, 1e-9);
  EXPECT_NEAR(q[3], 0.55, 1e-9);
  EXPECT_NEAR(q[1], 0.0, 1e-9) << "feet under the hips: no hip roll";
}

TEST_F(InitialPose, WiderStanceRollsTheLegsAndKeepsSolesFlat) {
  StancePose wide = config.stance;
  wide.feet_y_separation_m = 0.25;
  const JointArray q = standing_pose(wide, model);
  walk_kinematics::ForwardKinematics fk(model);
  walk_kinematics::JointVector qv;
  for (std::size_t j = 0; j < kJointCount; ++j) qv[j] = q[j];
  fk.update(Eigen::Isometry3d::Identity(), qv);
  EXPECT_NEAR(fk.world_pose(model.foot_frame(Foot::kLeft)).translation().y(), 0.125, 1e-9);
  EXPECT_NEAR(fk.world_pose(model.foot_frame(Foot::kRight)).translation().y(), -0.125, 1e-9);
  EXPECT_GT(std::abs(q[1]), 0.01);
  EXPECT_LT(Eigen::AngleAxisd(fk.world_pose(model.require_frame("l_sole")).rotation()).angle(), 1e-9);
}

TEST_F(InitialPose, SimulatedRobotStandsInIt) {
  config.sim.noise = SensorNoise{};
  Simulation sim(config.urdf_path, config.sim);
  sim.reset(standing_pose(config.stance, model));
  GroundTruth start;
  sim.read_ground_truth(start);
  ASSERT_EQ(sim.step(3000), StepStatus::kOk);
  GroundTruth end;
  sim.read_ground_truth(end);
  EXPECT_GT(end.com_world_m[2], 0.60) << "whole-body CoM stays at the stance height (sag < 1 cm)";
  EXPECT_LT(end.com_world_m[2], 0.62);
  EXPECT_NEAR(end.base_in_world.position_m[2], start.base_in_world.position_m[2], 0.01);
  EXPECT_GT(end.base_in_world.orientation_wxyz[0], std::cos(0.5 * 1.0 * M_PI / 180.0)) << "pelvis tilt < 1 deg";
  for (std::size_t f = 0; f < kFootCount; ++f) {
    EXPECT_TRUE(end.in_contact[f]);
    EXPECT_NEAR(end.sole_height_m[f], 0.0, 0.001);
  }
}

}  // namespace
}  // namespace walk_sim::node
