#include "walk_controllers/kinematic_state_estimator.hpp"

namespace walk_controllers {

KinematicStateEstimator::KinematicStateEstimator(const walk_kinematics::RobotModel& model)
    : model_(model), fk_(model) {}

KinematicEstimate KinematicStateEstimator::estimate(const KinematicInput& input) {
  // Pass 1: orientation only, pelvis at the origin, to find where the anchor feet are relative to it.
  Eigen::Isometry3d world_T_pelvis = Eigen::Isometry3d::Identity();
  world_T_pelvis.linear() = input.pelvis_orientation_in_world.normalized().toRotationMatrix();
  fk_.update(world_T_pelvis, input.q_rad);
  const int right = model_.foot_frame(walk_kinematics::Foot::kRight);
  const int left = model_.foot_frame(walk_kinematics::Foot::kLeft);
  Eigen::Vector3d measured_anchor, planned_anchor;
  switch (input.support) {
    case walk_control::Support::kRightFoot:
      measured_anchor = fk_.world_pose(right).translation();
      planned_anchor = input.planned_ankle_in_world[0];
      break;
    case walk_control::Support::kLeftFoot:
      measured_anchor = fk_.world_pose(left).translation();
      planned_anchor = input.planned_ankle_in_world[1];
      break;
    default:
      measured_anchor = 0.5 * (fk_.world_pose(right).translation() + fk_.world_pose(left).translation());
      planned_anchor = 0.5 * (input.planned_ankle_in_world[0] + input.planned_ankle_in_world[1]);
  }
  // Pass 2: shift the pelvis so the anchor lands on its planned place.
  world_T_pelvis.translation() = planned_anchor - measured_anchor;
  fk_.update(world_T_pelvis, input.q_rad);
  KinematicEstimate out;
  out.world_T_pelvis = world_T_pelvis;
  out.com_in_world = fk_.com_in_world();
  out.ankle_in_world = {fk_.world_pose(right), fk_.world_pose(left)};
  return out;
}

}  // namespace walk_controllers
