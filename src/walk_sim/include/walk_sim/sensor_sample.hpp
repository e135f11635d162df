#pragma once
// Outputs of the simulator: what a hardware driver would give, and ground truth for evaluation.
#include <array>
#include <cstdint>

#include "walk_sim/robot_names.hpp"

namespace walk_sim {

using Vec3 = std::array<double, 3>;
using QuatWxyz = std::array<double, 4>;

struct Wrench {
  Vec3 force_n{};
  Vec3 torque_nm{};
};

struct Pose {
  Vec3 position_m{};
  QuatWxyz orientation_wxyz{1, 0, 0, 0};
};

/// What the sensor driver publishes (docs/conventions.md frames), with the configured errors.
struct SensorSample {
  std::uint64_t tick = 0;  ///< physics steps since reset
  double time_s = 0.0;
  std::array<double, kJointCount> joint_position_rad{};  ///< encoder: true + offset + noise
  std::array<double, kJointCount> joint_velocity_rad_s{};
  /// Wrench the foot receives from the ground, ankle axes, about the ankle origin (Fz > 0 standing).
  std::array<Wrench, kFootCount> ankle_wrench{};
  /// Plunger compression [m], 0 = free, 0.02 = sole on the surface; NaN where !bump_valid.
  std::array<std::array<double, kCornerCount>, kFootCount> bump_compression_m{};
  std::array<std::array<bool, kCornerCount>, kFootCount> bump_valid{};
  QuatWxyz imu_orientation_wxyz{1, 0, 0, 0};  ///< pelvis in world
  Vec3 imu_angular_velocity_rad_s{};          ///< pelvis axes
  Vec3 imu_linear_acceleration_m_s2{};        ///< specific force, pelvis axes (+9.81 z at rest)
};

/// Simulator-only truth: never an input to a controller.
struct GroundTruth {
  std::uint64_t tick = 0;
  double time_s = 0.0;
  Pose base_in_world;
  Vec3 base_linear_velocity_world_m_s{};
  Vec3 base_angular_velocity_world_rad_s{};
  Vec3 com_world_m{};                                    ///< whole-body centre of mass
  std::array<double, kJointCount> joint_position_rad{};  ///< true joint angles
  /// Sum of the contact forces on each foot, world axes, torque about that foot's ankle origin.
  std::array<Wrench, kFootCount> contact_wrench_world{};
  /// Largest world-z contact force on each foot over the tick's physics steps: an impact lasts a few
  /// milliseconds, so the tick's last step (contact_wrench_world) can miss its peak.
  std::array<double, kFootCount> contact_force_peak_n{};
  std::array<bool, kFootCount> in_contact{};
  /// Height of the sole centre above the terrain straight below it (negative when pressed in).
  std::array<double, kFootCount> sole_height_m{};
  /// Exact corner-to-terrain distance along the sole's -z (what an ideal plunger measures);
  /// +infinity when nothing is below within 1 m.
  std::array<std::array<double, kCornerCount>, kFootCount> corner_distance_m{};
  std::array<Pose, kFootCount> foot_in_world;  ///< ankle frames
  /// Deflection of each joint's elastic element, link angle minus drive angle (0 where rigid).
  std::array<double, kJointCount> joint_deflection_rad{};
};

}  // namespace walk_sim
