#pragma once
// What the commander places the robot on: the planned CoM and both ankle poses (world), after the
// controllers' corrections are added. Eq. (3), (7), (12), (15) of the paper all end here:
//   ankle z      += sum of ankle_dz        (force layer -/+dz/2, bump layer du)
//   ankle pitch  += sum of d_pitch, ankle roll += sum of d_roll  (orientation layer), applied about
//                   the ankle's own y then x axes: R = R_planned * Ry(d_pitch) * Rx(d_roll), which is
//                   eq. (12) exactly for the planned soles (flat: R_planned = Rz(yaw))
//   CoM          += com_offset             (ZMP-CoM admittance, integrated velocity)
#include <array>

#include <Eigen/Geometry>

#include "walk_control/correction.hpp"
#include "walk_control/foot.hpp"

namespace walk_commander {

/// Heading of a frame's x axis in the world xy plane [rad] (exact for R = Rz(yaw) Ry(pitch) Rx(roll)).
double heading_rad(const Eigen::Matrix3d& rotation_in_world);

struct AnkleTarget {
  Eigen::Vector3d position_in_world = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation_in_world = Eigen::Matrix3d::Identity();
  // The layers' part of position_in_world.z (ankle_dz summed): a lift the commander may give up where
  // the leg cannot reach it (JointCommander, lift_yields_to_hip_limit).
  double correction_dz_m = 0.0;
  Eigen::Isometry3d pose() const;
  double yaw_rad() const;  // heading of the ankle's x axis in the world xy plane
};

struct GaitTarget {
  Eigen::Vector3d com_in_world = Eigen::Vector3d::Zero();
  std::array<AnkleTarget, 2> ankle{};  // 0 = right, 1 = left (docs/conventions.md)
};

GaitTarget apply_correction(const GaitTarget& planned, const walk_control::Correction& correction);

/// Both ankles' horizontal positions (world xy), and the target with them moved by offset_m.
walk_control::PerFoot<Eigen::Vector2d> ankle_xy(const GaitTarget& target);
GaitTarget with_ankles_moved(const GaitTarget& target, const walk_control::PerFoot<Eigen::Vector2d>& offset_m);

}  // namespace walk_commander
