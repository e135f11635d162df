#pragma once
// The target a posture already is: the whole-body CoM and both ankle poses of measured joint angles, by
// forward kinematics from the pelvis at the origin with the given orientation. A commander that starts
// while the plan is mid-walk (restarted after a crash) has no target of its own and begins its safe
// stop from here. It passes the IMU's pelvis orientation without its yaw (level_heading): the frame is
// then levelled, so "the foot in the air" and "lowered to the other's height, sole level" mean what they
// say on a robot that stands tilted on one foot. The IK places the pelvis upright again (its own pitch),
// a change the commander's start-up blend spreads over blend_time_s. Links' deflection, which the
// encoders do not see, is not in the posture.
#include <Eigen/Geometry>

#include "walk_commander/gait_target.hpp"
#include "walk_control/joint_command_limiter.hpp"
#include "walk_kinematics/robot_model.hpp"

namespace walk_commander {

GaitTarget measured_target(const walk_kinematics::RobotModel& model, const walk_control::JointVector& q_rad,
                           const Eigen::Matrix3d& pelvis_rotation_in_world);

/// The rotation without its heading (yaw about the world z axis): roll and pitch kept.
Eigen::Matrix3d level_heading(const Eigen::Matrix3d& rotation);

}  // namespace walk_commander
