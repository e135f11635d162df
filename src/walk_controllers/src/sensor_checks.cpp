#include "walk_controllers/sensor_checks.hpp"

#include "walk_controllers/sensor_inputs.hpp"

namespace walk_controllers {
namespace {

constexpr const char* kFootName[] = {"r", "l"};
constexpr const char* kCornerName[] = {"A", "B", "C", "D"};
constexpr double kSpikeShownS = 1.0;

}  // namespace

std::string join_faults(const std::string& a, const std::string& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return a + "; " + b;
}

walk_control::PerFoot<walk_control::BumpEstimate> BumpScreening::estimate(const walk::msg::SensorState& sensor,
                                                                          const walk_control::BumpGeometry& geometry,
                                                                          double dt_s) {
  const auto readings = bump_readings(sensor);
  walk_control::PerFoot<walk_control::BumpEstimate> out{};
  for (std::size_t f = 0; f < 2; ++f) {
    screens_[f] = monitors_[f].screen(readings[f], dt_s);
    out[f] = walk_control::screened_estimate(geometry, screens_[f]);
  }
  return out;
}

void BumpScreening::reset() {
  for (auto& m : monitors_) m.reset();
  screens_ = {};
}

std::string BumpScreening::faults() const {
  std::string corners, feet;
  for (std::size_t f = 0; f < 2; ++f) {
    for (std::size_t c = 0; c < 4; ++c) {
      const auto fault = screens_[f].fault[c];
      if (fault == walk_control::CornerFault::kNone) continue;
      corners += (corners.empty() ? "" : ", ") + std::string(kFootName[f]) + "_" + kCornerName[c] + " " +
                 walk_control::to_string(fault);
    }
    if (!screens_[f].usable) feet += (feet.empty() ? "" : ", ") + std::string(kFootName[f]) + " foot: no estimate";
  }
  return join_faults(corners, feet);
}

ForceScreening::ForceScreening(double robot_mass_kg)
    : monitor_(walk_control::ForceSensorMonitorConfig{robot_mass_kg}) {}

walk_control::PerFoot<double> ForceScreening::fz_n(const walk::msg::SensorState& sensor,
                                                   const walk::msg::GaitReference& reference, double dt_s) {
  walk_control::ForceSensorInput input;
  input.fz_n = measured_fz(sensor);
  input.desired_fz_n = {reference.desired_force_z()[0], reference.desired_force_z()[1]};
  const auto& a = sensor.imu().linear_acceleration();
  const Eigen::Vector3d specific_force = imu_orientation(sensor).normalized() * Eigen::Vector3d(a.x(), a.y(), a.z());
  input.vertical_specific_force_m_s2 = specific_force.z();
  input.accelerometer_valid = specific_force.allFinite();
  last_ = monitor_.screen(input, dt_s);
  for (std::size_t f = 0; f < 2; ++f) since_spike_s_[f] = last_.spike[f] ? 0.0 : since_spike_s_[f] + dt_s;
  return last_.fz_n;
}

std::string ForceScreening::faults() const {
  std::string out;
  for (std::size_t f = 0; f < 2; ++f) {
    const std::string ft = std::string(kFootName[f]) + "_ft";
    if (since_spike_s_[f] < kSpikeShownS) out = join_faults(out, ft + " spikes");
    if (last_.biased[f]) out = join_faults(out, ft + " bias (not removed)");
  }
  return out;
}

void ImuScreening::update(const walk::msg::SensorState& sensor, double dt_s) {
  const auto& w = sensor.imu().angular_velocity();
  monitor_.update(imu_orientation(sensor), Eigen::Vector3d(w.x(), w.y(), w.z()), dt_s);
}

std::string ImuScreening::faults() const {
  return monitor_.drifting() ? "imu drift (orientation vs gyro, not corrected)" : "";
}

}  // namespace walk_controllers
