#include "initial_pose.hpp"

#include <stdexcept>
#include <string>

#include "walk_kinematics/leg_ik.hpp"

namespace walk_sim::node {

using walk_kinematics::Foot;

JointRanges joint_ranges(const walk_kinematics::RobotModel& model) {
  JointRanges ranges;
  for (int j = 0; j < static_cast<int>(kJointCount); ++j) {
    ranges.lower_rad[j] = model.joint_limits(j).lower_rad;
    ranges.upper_rad[j] = model.joint_limits(j).upper_rad;
  }
  return ranges;
}

JointArray standing_pose(const StancePose& stance, const walk_kinematics::RobotModel& model) {
  walk_kinematics::LegJointVector sagittal = walk_kinematics::LegJointVector::Zero();
  sagittal[walk_kinematics::kHipPitch] = stance.hip_pitch_rad;
  sagittal[walk_kinematics::kKnee] = stance.knee_rad;
  sagittal[walk_kinematics::kAnklePitch] = stance.ankle_pitch_rad;
  const walk_kinematics::LegIk ik(model);
  JointArray q{};
  for (const Foot leg : {Foot::kRight, Foot::kLeft}) {
    Eigen::Isometry3d ankle_in_pelvis = walk_kinematics::ankle_in_pelvis(model.leg_chain(leg), sagittal);
    const double side = leg == Foot::kLeft ? 1.0 : -1.0;
    ankle_in_pelvis.translation().y() = side * stance.feet_y_separation_m / 2.0;
    const auto result = ik.solve(leg, ankle_in_pelvis);
    if (result.status != walk_kinematics::LegIkStatus::kOk) {
      throw std::runtime_error("initial_pose: no in-range leg IK solution for feet " +
                               std::to_string(stance.feet_y_separation_m) + " m apart (status " +
                               std::to_string(static_cast<int>(result.status)) + ", joint " +
                               std::to_string(result.joint) + ")");
    }
    const int offset = static_cast<int>(leg) * 6;
    for (int j = 0; j < 6; ++j) q[offset + j] = result.q[j];
  }
  return q;
}

}  // namespace walk_sim::node
