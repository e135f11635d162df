#pragma once
// Configuration-time checks of a RobotModel under construction (internal to walk_kinematics).

#include "walk_kinematics/robot_model.hpp"

#include <string>
#include <vector>

namespace walk_kinematics::detail {

/// "URDF '<path>': " — every error message starts with it.
std::string urdf_context(const std::string& path);

/// Throws if the inertial of a frame is not physically valid: negative mass, non-symmetric or not
/// positive definite inertia, or principal moments violating the triangle inequality.
void validate_inertial(const Frame& frame, const std::string& path);

/// Throws listing every name of `required` that is not a frame of `frames`.
void require_frames_present(const std::vector<Frame>& frames, const std::vector<std::string>& required,
                            const std::string& what, const std::string& path);

/// Throws if actuated joint `joint_index` does not connect the expected parent and child links.
void validate_leg_joint(const std::vector<Frame>& frames, int child_frame, int joint_index, const std::string& path);

/// Throws if the limits are empty (lower >= upper) or the velocity limit is not positive.
void validate_limits(const JointLimits& limits, int joint_index, const std::string& path);

/// Expected child link name of an actuated joint, e.g. 2 -> "r_thigh".
std::string expected_child_link(int joint_index);
/// Expected parent link name of an actuated joint, e.g. 0 -> "pelvis", 3 -> "r_thigh".
std::string expected_parent_link(int joint_index);

}  // namespace walk_kinematics::detail
