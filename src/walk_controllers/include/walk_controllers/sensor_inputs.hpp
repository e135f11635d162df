#pragma once
// Wire messages -> the inputs the walk_control cores take (shared by the four layer processes).
#include <string>
#include "walk_control/bump_geometry.hpp"

#include "walk_config/config_reader.hpp"
#include "walk_control/foot.hpp"
#include "walk_control/touchdown_hold.hpp"
#include "walk_controllers/kinematic_state_estimator.hpp"
#include "walk_interfaces/topics.hpp"
#include "walk_kinematics/robot_description.hpp"

namespace walk_controllers {

walk_control::PerFoot<walk_control::BumpReading> bump_readings(const walk::msg::SensorState& sensor);
// The bump estimator of a layer's config: `in_travel_threshold_m` (a corner counts as near the ground
// only above this compression: keep it above the sensor noise and quantisation, or noise alone makes
// the layers act on a foot in the air) and `min_corners_for_plane`; the corners are the robot's.
walk_control::BumpGeometry bump_geometry_from(const walk::config::ConfigReader& cfg,
                                              const walk_kinematics::RobotDescription& robot);
walk_control::SupportState support_state(const walk::msg::GaitReference& reference);
walk_control::PlannedContact planned_contact(const walk::msg::GaitReference& reference);
walk_control::PerFoot<double> measured_fz(const walk::msg::SensorState& sensor);
// Each foot's F/T centre of pressure on its sole, ankle axes [m], valid where the foot carries at least
// min_fz_n; the sole lies sole_depth_m below the ankle.
struct MeasuredCop {
  walk_control::PerFoot<Eigen::Vector2d> in_ankle_m{};
  walk_control::PerFoot<bool> valid{};
};
MeasuredCop measured_cop(const walk::msg::SensorState& sensor, double sole_depth_m, double min_fz_n);
// A per-joint stiffness list of a config (12 values in joint order, Nm/rad), all 0 when `key` is absent.
walk_kinematics::JointVector joint_stiffness_from(const walk::config::ConfigReader& cfg, const std::string& key);
// The robot model of a layer's config (`urdf`, default config/robot/surena_v.urdf).
walk_kinematics::RobotModel robot_model_from(const walk::config::ConfigReader& cfg);
// The IMU's orientation of the pelvis in world.
Eigen::Quaterniond imu_orientation(const walk::msg::SensorState& sensor);
// Encoder angles and IMU orientation; the support and the planned anchor are left at their defaults.
KinematicInput kinematic_input(const walk::msg::SensorState& sensor);
// The same, anchored where the reference puts the supporting foot (or both feet's mean).
KinematicInput kinematic_input(const walk::msg::SensorState& sensor, const walk::msg::GaitReference& reference);
// What a layer process reports for a core's update status: "" when the inputs were used (or the layer
// is disabled and decaying), else why they were refused.
std::string refusal(walk_control::UpdateStatus status, const char* layer);

}  // namespace walk_controllers
