#include "walk_commander/measured_target.hpp"

#include <cmath>

#include "walk_kinematics/forward_kinematics.hpp"

namespace walk_commander {

GaitTarget measured_target(const walk_kinematics::RobotModel& model, const walk_control::JointVector& q_rad,
                           const Eigen::Matrix3d& pelvis_rotation_in_world) {
  walk_kinematics::JointVector q;
  for (int j = 0; j < 12; ++j) q(j) = q_rad[static_cast<std::size_t>(j)];
  Eigen::Isometry3d world_T_pelvis = Eigen::Isometry3d::Identity();
  world_T_pelvis.linear() = pelvis_rotation_in_world;
  walk_kinematics::ForwardKinematics fk(model);
  fk.update(world_T_pelvis, q);
  GaitTarget target;
  target.com_in_world = fk.com_in_world();
  for (const auto foot : {walk_kinematics::Foot::kRight, walk_kinematics::Foot::kLeft}) {
    const Eigen::Isometry3d& ankle = fk.world_pose(model.foot_frame(foot));
    AnkleTarget& out = target.ankle[walk_kinematics::index(foot)];
    out.position_in_world = ankle.translation();
    out.rotation_in_world = ankle.linear();
  }
  return target;
}

Eigen::Matrix3d level_heading(const Eigen::Matrix3d& rotation) {
  const double yaw_rad = std::atan2(rotation(1, 0), rotation(0, 0));
  return Eigen::AngleAxisd(-yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * rotation;
}

}  // namespace walk_commander
