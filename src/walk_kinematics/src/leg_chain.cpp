#include "walk_kinematics/leg_chain.hpp"

#include <cmath>

namespace walk_kinematics {

Eigen::Matrix3d rotation_about(const Eigen::Vector3d& unit_axis, double angle_rad) {
  // Rodrigues' formula; cheaper than AngleAxis for the principal axes we mostly see.
  const double s = std::sin(angle_rad);
  const double c = std::cos(angle_rad);
  Eigen::Matrix3d skew;
  skew << 0.0, -unit_axis.z(), unit_axis.y(), unit_axis.z(), 0.0, -unit_axis.x(), -unit_axis.y(), unit_axis.x(), 0.0;
  return Eigen::Matrix3d::Identity() + s * skew + (1.0 - c) * skew * skew;
}

Eigen::Isometry3d ankle_in_pelvis(const LegChain& chain, const LegJointVector& q) {
  Eigen::Isometry3d pelvis_T_link = Eigen::Isometry3d::Identity();
  for (int k = 0; k < kLegJointCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    pelvis_T_link = pelvis_T_link * chain.parent_T_joint[i];
    pelvis_T_link.linear() = pelvis_T_link.linear() * rotation_about(chain.axis_in_joint[i], q(k));
  }
  return pelvis_T_link;
}

Matrix6d ankle_jacobian_in_pelvis(const LegChain& chain, const LegJointVector& q) {
  std::array<Eigen::Vector3d, kLegJointCount> axis_in_pelvis;
  std::array<Eigen::Vector3d, kLegJointCount> joint_in_pelvis;
  Eigen::Isometry3d pelvis_T_link = Eigen::Isometry3d::Identity();
  for (int k = 0; k < kLegJointCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    pelvis_T_link = pelvis_T_link * chain.parent_T_joint[i];
    axis_in_pelvis[i] = pelvis_T_link.linear() * chain.axis_in_joint[i];
    joint_in_pelvis[i] = pelvis_T_link.translation();
    pelvis_T_link.linear() = pelvis_T_link.linear() * rotation_about(chain.axis_in_joint[i], q(k));
  }
  const Eigen::Vector3d ankle = pelvis_T_link.translation();
  Matrix6d jacobian;
  for (int k = 0; k < kLegJointCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    jacobian.block<3, 1>(0, k) = axis_in_pelvis[i].cross(ankle - joint_in_pelvis[i]);
    jacobian.block<3, 1>(3, k) = axis_in_pelvis[i];
  }
  return jacobian;
}

}  // namespace walk_kinematics
