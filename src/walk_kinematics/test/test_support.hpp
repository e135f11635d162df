#pragma once
// Shared fixtures of the walk_kinematics tests: the project URDF and random joint samples within limits.

#include "walk_kinematics/robot_model.hpp"

#include <random>

namespace walk_kinematics::test {

inline constexpr const char* kUrdfPath = WALK_SOURCE_ROOT "/config/robot/surena_v.urdf";

inline const RobotModel& surena_model() {
  static const RobotModel model = RobotModel::load_urdf_file(kUrdfPath);
  return model;
}

/// Uniform sample of a leg's joints, `margin_rad` inside every limit.
inline LegJointVector random_leg_joints(const RobotModel& model, Foot leg, std::mt19937& rng, double margin_rad) {
  LegJointVector q;
  for (int k = 0; k < kLegJointCount; ++k) {
    const JointLimits& limits = model.joint_limits(first_joint_of(leg) + k);
    q(k) = std::uniform_real_distribution<double>(limits.lower_rad + margin_rad, limits.upper_rad - margin_rad)(rng);
  }
  return q;
}

inline double deg_to_rad(double deg) { return deg * 3.14159265358979323846 / 180.0; }

}  // namespace walk_kinematics::test
