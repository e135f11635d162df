#pragma once
// The initial standing pose and the joint ranges, both from the URDF through walk_kinematics (the
// same description the controllers use).
#include <array>

#include "sim_node_config.hpp"
#include "walk_kinematics/robot_model.hpp"

namespace walk_sim::node {

using JointArray = std::array<double, kJointCount>;

using JointRanges = walk::runtime::JointRanges;

JointRanges joint_ranges(const walk_kinematics::RobotModel& model);

/// Joint angles of the stance: the sagittal angles of `stance` on both legs, then each ankle moved
/// sideways to +-feet_y_separation_m / 2 (same height, sole flat) by the leg IK, which sets the hip
/// and ankle roll. Throws std::runtime_error when the IK has no in-range solution.
JointArray standing_pose(const StancePose& stance, const walk_kinematics::RobotModel& model);

}  // namespace walk_sim::node
