#pragma once
// Conversions between the wire types and the commander's core types (and nothing else).
#include "walk_commander/gait_target.hpp"
#include "walk_commander/safe_stop.hpp"
#include "walk_control/correction.hpp"
#include "walk_control/joint_command_limiter.hpp"
#include "walk_control/touchdown_hold.hpp"
#include "walk_interfaces/topics.hpp"

namespace walk_commander {

GaitTarget to_gait_target(const walk::msg::GaitReference& reference);
walk_control::PlannedContact planned_contact(
    const walk::msg::GaitReference& reference);  // which foot the plan has in the air
walk_control::Correction to_correction(const walk::msg::Correction& correction);
walk_control::JointVector measured_joints(const walk::msg::SensorState& sensor);
FootForcesN measured_foot_forces(const walk::msg::SensorState& sensor);          // F/T force z, 0 right, 1 left
Eigen::Matrix3d measured_pelvis_rotation(const walk::msg::SensorState& sensor);  // the IMU's, in world
void to_message(const walk_control::Correction& correction, walk::msg::Correction& out);

}  // namespace walk_commander
