#include "walk_commander/measured_target.hpp"

#include <gtest/gtest.h>

#include "test_targets.hpp"
#include "walk_commander/joint_commander.hpp"

using namespace walk_commander;

namespace {

const walk_kinematics::RobotModel& model() {
  static const auto m = walk_kinematics::RobotModel::load_urdf_file(WALK_SOURCE_ROOT "/config/robot/surena_v.urdf");
  return m;
}

// Early in a swing, as a restarted commander may find the robot: the left foot 2 cm up, 3 cm behind, toe
// down 0.1 rad, the CoM towards the right foot.
GaitTarget mid_swing() {
  GaitTarget t = standing_target(0.61);
  t.ankle[1].position_in_world = {-0.03, 0.0975, 0.075};
  t.ankle[1].rotation_in_world = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  t.com_in_world = {0.0, -0.03, 0.61};
  return t;
}

CommandOutput settle(JointCommander& commander, const GaitTarget& target) {
  CommandOutput out;
  for (int i = 0; i < 400; ++i) out = commander.compute(target, 0.005);
  return out;
}

}  // namespace

TEST(MeasuredTarget, IsThePostureOfTheJointsUpToWhereTheWorldIs) {
  for (const double pitch_rad : {0.0, -0.1}) {
    JointCommander commander(model(), {0.5, 1.0, pitch_rad});
    commander.reset({});
    const auto placed = settle(commander, mid_swing());
    ASSERT_EQ(placed.status, CommandStatus::kOk) << "joint " << placed.limited_joint;
    const GaitTarget measured = measured_target(
        model(), placed.q_rad, Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix());
    // The pelvis frame stands in for the world: the same posture, shifted.
    const Eigen::Vector3d shift = measured.ankle[0].position_in_world - mid_swing().ankle[0].position_in_world;
    EXPECT_LT((measured.ankle[1].position_in_world - shift - mid_swing().ankle[1].position_in_world).norm(), 1e-6);
    EXPECT_LT((measured.com_in_world - shift - mid_swing().com_in_world).norm(), 1e-6);
    EXPECT_LT((measured.ankle[1].rotation_in_world - mid_swing().ankle[1].rotation_in_world).norm(), 1e-6);
  }
}

TEST(MeasuredTarget, PlacingItKeepsTheJointsWhereTheyAre) {
  JointCommander first(model(), {0.5, 1.0});
  first.reset({});
  const auto placed = settle(first, mid_swing());
  JointCommander restarted(model(), {0.5, 1.0});
  restarted.reset(placed.q_rad);
  const auto again = settle(restarted, measured_target(model(), placed.q_rad, Eigen::Matrix3d::Identity()));
  ASSERT_EQ(again.status, CommandStatus::kOk);
  for (std::size_t j = 0; j < 12; ++j) EXPECT_NEAR(again.q_rad[j], placed.q_rad[j], 1e-6) << "joint " << j;
}

TEST(MeasuredTarget, ATiltedPelvisShowsTheFootInTheAirHigherThanTheUprightFrameDoes) {
  JointCommander commander(model(), {0.5, 1.0});
  commander.reset({});
  const auto placed = settle(commander, mid_swing());
  // The robot leans 2 deg towards its stance (right) foot (roll +, left side up), as when held on it: in the
  // levelled frame the left foot is higher above the right one by about 0.195 m x sin(2 deg).
  const Eigen::Matrix3d rolled = Eigen::AngleAxisd(0.035, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto rise = [](const GaitTarget& t) {
    return t.ankle[1].position_in_world.z() - t.ankle[0].position_in_world.z();
  };
  const double upright = rise(measured_target(model(), placed.q_rad, Eigen::Matrix3d::Identity()));
  const double tilted = rise(measured_target(model(), placed.q_rad, rolled));
  EXPECT_NEAR(tilted - upright, 0.195 * std::sin(0.035), 1e-3);
}

TEST(MeasuredTarget, LevelHeadingDropsTheYawAndKeepsTheTilt) {
  const Eigen::Matrix3d tilt =
      (Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix() * tilt;
  EXPECT_LT((level_heading(turned) - tilt).norm(), 1e-12);
}
