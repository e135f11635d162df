#include "walk_controllers/sensor_inputs.hpp"
#include "walk_config/robot_description_key.hpp"

#include "walk_control/zmp_estimator.hpp"

namespace walk_controllers {

walk_control::PerFoot<walk_control::BumpReading> bump_readings(const walk::msg::SensorState& sensor) {
  walk_control::PerFoot<walk_control::BumpReading> out{};
  for (std::size_t f = 0; f < 2; ++f) {
    for (std::size_t c = 0; c < 4; ++c) {
      out[f].compression_m[c] = sensor.feet()[f].bump_compression_m()[c];
      out[f].valid[c] = sensor.feet()[f].bump_valid()[c];
    }
  }
  return out;
}

walk_control::BumpGeometry bump_geometry_from(const walk::config::ConfigReader& cfg,
                                              const walk_kinematics::RobotDescription& robot) {
  walk_control::BumpGeometryConfig config;
  config.corner_in_ankle = robot.bump_corner_in_ankle;
  walk::config::read_params(cfg, walk_control::BumpGeometryConfig::describe(), config);
  return walk_control::BumpGeometry(config);
}

walk_control::SupportState support_state(const walk::msg::GaitReference& reference) {
  walk_control::SupportState state;
  state.support = reference.support() == walk::msg::SUPPORT_RIGHT  ? walk_control::Support::kRightFoot
                  : reference.support() == walk::msg::SUPPORT_LEFT ? walk_control::Support::kLeftFoot
                                                                   : walk_control::Support::kDouble;
  state.swing_descending = reference.swing_descending() != 0;
  return state;
}

walk_control::PlannedContact planned_contact(const walk::msg::GaitReference& reference) {
  return walk_control::planned_contact(support_state(reference), reference.phase_progress());
}

walk_control::PerFoot<double> measured_fz(const walk::msg::SensorState& sensor) {
  return {sensor.feet()[0].ankle_wrench().force().z(), sensor.feet()[1].ankle_wrench().force().z()};
}

MeasuredCop measured_cop(const walk::msg::SensorState& sensor, double sole_depth_m, double min_fz_n) {
  MeasuredCop out;
  for (std::size_t f = 0; f < 2; ++f) {
    const auto& wrench = sensor.feet()[f].ankle_wrench();
    const Eigen::Vector3d force(wrench.force().x(), wrench.force().y(), wrench.force().z());
    const Eigen::Vector3d moment(wrench.torque().x(), wrench.torque().y(), wrench.torque().z());
    if (!(force.z() >= min_fz_n) || !force.allFinite() || !moment.allFinite()) continue;
    out.in_ankle_m[f] = walk_control::cop_in_ankle(force, moment, sole_depth_m).head<2>();
    out.valid[f] = true;
  }
  return out;
}

std::string refusal(walk_control::UpdateStatus status, const char* layer) {
  if (status == walk_control::UpdateStatus::kOk || status == walk_control::UpdateStatus::kDisabled) return "";
  return std::string(layer) +
         (status == walk_control::UpdateStatus::kRejectedTimeStep ? ": bad time step" : ": bad input");
}

walk_kinematics::JointVector joint_stiffness_from(const walk::config::ConfigReader& cfg, const std::string& key) {
  walk_kinematics::JointVector k = walk_kinematics::JointVector::Zero();
  if (!cfg.has(key)) return k;
  const auto values = cfg.numbers(key, walk_kinematics::kJointCount, 0.0, 1e7);
  for (int j = 0; j < walk_kinematics::kJointCount; ++j) k(j) = values[static_cast<std::size_t>(j)];
  return k;
}

walk_kinematics::RobotModel robot_model_from(const walk::config::ConfigReader& cfg) {
  return walk_kinematics::RobotModel::load_urdf_file(walk::config::robot_description_path(cfg));
}

Eigen::Quaterniond imu_orientation(const walk::msg::SensorState& sensor) {
  const auto& q = sensor.imu().orientation();
  return {q.w(), q.x(), q.y(), q.z()};
}

KinematicInput kinematic_input(const walk::msg::SensorState& sensor) {
  KinematicInput kin;
  for (int j = 0; j < 12; ++j) kin.q_rad(j) = sensor.joint_position()[static_cast<std::size_t>(j)];
  kin.pelvis_orientation_in_world = imu_orientation(sensor);
  for (std::size_t f = 0; f < 2; ++f) {
    const auto& w = sensor.feet()[f].ankle_wrench();
    kin.ankle_force_n[f] = {w.force().x(), w.force().y(), w.force().z()};
    kin.ankle_moment_nm[f] = {w.torque().x(), w.torque().y(), w.torque().z()};
  }
  return kin;
}

KinematicInput kinematic_input(const walk::msg::SensorState& sensor, const walk::msg::GaitReference& reference) {
  KinematicInput kin = kinematic_input(sensor);
  kin.support = support_state(reference).support;
  for (std::size_t f = 0; f < 2; ++f) {
    const auto& p = reference.ankle_pose()[f].position();
    kin.planned_ankle_in_world[f] = Eigen::Vector3d(p.x(), p.y(), p.z());
  }
  return kin;
}

}  // namespace walk_controllers
