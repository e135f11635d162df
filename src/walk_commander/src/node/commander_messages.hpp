#pragma once
// Conversions between the wire types and the commander's core types (and nothing else). The readings
// every process takes alike (F/T forces, the plan's contact) are walk_controllers/sensor_inputs.hpp's.
#include "walk_commander/gait_target.hpp"
#include "walk_commander/safe_stop.hpp"
#include "walk_control/correction.hpp"
#include "walk_control/joint_command_limiter.hpp"
#include "walk_interfaces/topics.hpp"

namespace walk_commander {

GaitTarget to_gait_target(const walk::msg::GaitReference& reference);
walk_control::Correction to_correction(const walk::msg::Correction& correction);
walk_control::JointVector measured_joints(const walk::msg::SensorState& sensor);
Eigen::Matrix3d measured_pelvis_rotation(const walk::msg::SensorState& sensor);  // the IMU's, in world
void to_message(const walk_control::Correction& correction, walk::msg::Correction& out);

}  // namespace walk_commander
