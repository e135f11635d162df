#pragma once
// Serial chain of one leg, pelvis -> foot link (ankle frame), extracted from the URDF.

#include "walk_kinematics/joint_layout.hpp"

#include <Eigen/Geometry>

#include <array>

namespace walk_kinematics {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Joint k moves link k+1: pelvis_T_foot = prod_k (parent_T_joint[k] * Rot(axis[k], q[k])).
struct LegChain {
  std::array<Eigen::Isometry3d, kLegJointCount> parent_T_joint{};
  std::array<Eigen::Vector3d, kLegJointCount> axis_in_joint{};
};

/// Ankle (foot link origin) pose in the pelvis frame.
Eigen::Isometry3d ankle_in_pelvis(const LegChain& chain, const LegJointVector& q);

/// Geometric Jacobian of the ankle w.r.t. the 6 leg joints, expressed in the pelvis frame:
/// rows 0-2 linear velocity of the foot origin, rows 3-5 angular velocity of the foot.
Matrix6d ankle_jacobian_in_pelvis(const LegChain& chain, const LegJointVector& q);

/// Rotation of angle_rad about a unit axis (right-handed).
Eigen::Matrix3d rotation_about(const Eigen::Vector3d& unit_axis, double angle_rad);

}  // namespace walk_kinematics
