#pragma once
// Joint order and names of the Surena V lower limb (docs/conventions.md, "Joints").

#include "walk_kinematics/foot.hpp"

#include <Eigen/Core>

#include <array>
#include <string_view>

namespace walk_kinematics {

inline constexpr int kLegJointCount = 6;
inline constexpr int kJointCount = 12;

/// Per-leg joint order: hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll.
enum LegJoint : int { kHipYaw = 0, kHipRoll, kHipPitch, kKnee, kAnklePitch, kAnkleRoll };

using JointVector = Eigen::Matrix<double, kJointCount, 1>;
using LegJointVector = Eigen::Matrix<double, kLegJointCount, 1>;

inline constexpr std::array<std::string_view, kJointCount> kJointNames = {
    "r_hip_yaw", "r_hip_roll", "r_hip_pitch", "r_knee", "r_ankle_pitch", "r_ankle_roll",
    "l_hip_yaw", "l_hip_roll", "l_hip_pitch", "l_knee", "l_ankle_pitch", "l_ankle_roll"};

/// Index of a leg's first joint in the 12-vector (0 for right, 6 for left).
constexpr int first_joint_of(Foot leg) { return static_cast<int>(index(leg)) * kLegJointCount; }

/// Link / frame name prefix of a leg: "r_" or "l_".
constexpr std::string_view prefix_of(Foot leg) { return leg == Foot::kRight ? "r_" : "l_"; }

}  // namespace walk_kinematics
