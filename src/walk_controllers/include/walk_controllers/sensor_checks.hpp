#pragma once
// The layers' sensor-fault checks on the wire messages (walk_control's monitors; docs/decisions.md,
// "Sensor faults"), and the text each layer reports in its status (ControllerAdapter::sensor_faults).
#include <string>

#include "walk_control/bump_corner_monitor.hpp"
#include "walk_control/force_sensor_monitor.hpp"
#include "walk_control/imu_drift_monitor.hpp"
#include "walk_interfaces/topics.hpp"

namespace walk_controllers {

/// Both feet's bump corners: the estimate from the trusted corners of each foot.
class BumpScreening {
 public:
  walk_control::PerFoot<walk_control::BumpEstimate> estimate(const walk::msg::SensorState& sensor,
                                                             const walk_control::BumpGeometry& geometry, double dt_s);
  void reset();
  /// "r_B frozen, l_A noisy; l foot: no estimate (2 trusted corners)", "" when every corner is trusted.
  std::string faults() const;

 private:
  walk_control::PerFoot<walk_control::BumpCornerMonitor> monitors_;
  walk_control::PerFoot<walk_control::CornerScreen> screens_{};
};

/// Both ankle F/T sensors' Fz: spikes detected (held when the layer asks), biases reported.
class ForceScreening {
 public:
  explicit ForceScreening(double robot_mass_kg = 0.0);
  /// Fz per foot, a spiked foot's held at its last accepted value.
  walk_control::PerFoot<double> fz_n(const walk::msg::SensorState& sensor, const walk::msg::GaitReference& reference,
                                     double dt_s);
  void reset() { monitor_.reset(); }
  /// "r_ft spikes, l_ft bias (not removed)": a spike is reported for 1 s after it was seen.
  std::string faults() const;

 private:
  walk_control::ForceSensorMonitor monitor_;
  walk_control::ForceScreen last_{};
  walk_control::PerFoot<double> since_spike_s_{{1e9, 1e9}};
};

/// The IMU's orientation against its gyro.
class ImuScreening {
 public:
  void update(const walk::msg::SensorState& sensor, double dt_s);
  void reset() { monitor_.reset(); }
  /// "imu drift (orientation vs gyro, not corrected)" while drifting.
  std::string faults() const;
  bool drifting() const { return monitor_.drifting(); }

 private:
  walk_control::ImuDriftMonitor monitor_;
};

/// Joins non-empty reports with "; ".
std::string join_faults(const std::string& a, const std::string& b);

}  // namespace walk_controllers
