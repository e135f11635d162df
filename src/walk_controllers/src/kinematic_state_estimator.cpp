#include "walk_controllers/kinematic_state_estimator.hpp"

#include "walk_control/dcm_observer.hpp"  // kGravityMps2

namespace walk_controllers {

KinematicStateEstimator::KinematicStateEstimator(const walk_kinematics::RobotModel& model,
                                                 const walk_kinematics::JointVector& joint_stiffness_nm_per_rad)
    : model_(model),
      fk_(model),
      frames_beyond_joint_(walk_kinematics::kJointCount),
      stiffness_(joint_stiffness_nm_per_rad) {
  for (int j = 0; j < walk_kinematics::kJointCount; ++j) {
    const int root = model.joint_child_frame(j);
    for (int i = 0; i < model.frame_count(); ++i) {  // frames are parents-first: walk up to the root
      int up = i;
      while (up > root) up = model.frame(up).parent;
      if (up == root) frames_beyond_joint_[static_cast<std::size_t>(j)].push_back(i);
    }
  }
}

walk_kinematics::JointVector KinematicStateEstimator::weight_torque_nm(const KinematicInput& input) {
  fk_.update(Eigen::Isometry3d::Identity(), input.q_rad);  // the pelvis frame as world
  const Eigen::Vector3d gravity_in_pelvis = input.pelvis_orientation_in_world.normalized().conjugate() *
                                            Eigen::Vector3d(0.0, 0.0, -walk_control::kGravityMps2);
  walk_kinematics::JointVector tau = walk_kinematics::JointVector::Zero();
  for (int j = 0; j < walk_kinematics::kJointCount; ++j) {
    const int joint_frame = model_.joint_child_frame(j);
    const Eigen::Isometry3d& joint = fk_.world_pose(joint_frame);
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (const int i : frames_beyond_joint_[static_cast<std::size_t>(j)]) {
      const auto& frame = model_.frame(i);
      const Eigen::Vector3d com = fk_.world_pose(i) * frame.com_in_frame;
      moment += (com - joint.translation()).cross(frame.mass_kg * gravity_in_pelvis);
    }
    tau(j) = (joint.linear() * model_.frame(joint_frame).axis_in_joint).dot(moment);
  }
  return tau;
}

walk_kinematics::JointVector KinematicStateEstimator::deflection(const KinematicInput& input) {
  walk_kinematics::JointVector deflection_rad = walk_kinematics::JointVector::Zero();
  if ((stiffness_.array() <= 0.0).all()) return deflection_rad;
  walk_kinematics::JointVector tau_nm = weight_torque_nm(input);
  for (const auto leg : {walk_kinematics::Foot::kRight, walk_kinematics::Foot::kLeft}) {
    const std::size_t f = walk_kinematics::index(leg);
    if (!(input.ankle_force_n[f].z() > kLoadedAbove_n)) continue;  // also skips a NaN reading
    const int first = walk_kinematics::first_joint_of(leg);
    const walk_kinematics::LegJointVector q = input.q_rad.segment<walk_kinematics::kLegJointCount>(first);
    const Eigen::Isometry3d pelvis_T_ankle = walk_kinematics::ankle_in_pelvis(model_.leg_chain(leg), q);
    Eigen::Matrix<double, 6, 1> wrench_in_pelvis;
    wrench_in_pelvis << pelvis_T_ankle.linear() * input.ankle_force_n[f],
        pelvis_T_ankle.linear() * input.ankle_moment_nm[f];
    tau_nm.segment<walk_kinematics::kLegJointCount>(first) +=
        walk_kinematics::ankle_jacobian_in_pelvis(model_.leg_chain(leg), q).transpose() * wrench_in_pelvis;
  }
  for (int j = 0; j < walk_kinematics::kJointCount; ++j) {
    if (stiffness_(j) > 0.0) deflection_rad(j) = tau_nm(j) / stiffness_(j);
  }
  return deflection_rad;
}

KinematicEstimate KinematicStateEstimator::estimate(const KinematicInput& input_as_measured) {
  KinematicInput input = input_as_measured;
  deflection_rad_ = deflection(input_as_measured);
  input.q_rad += deflection_rad_;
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
