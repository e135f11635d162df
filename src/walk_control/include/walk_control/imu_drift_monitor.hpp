#pragma once
// IMU orientation drift (docs/decisions.md, "Sensor faults"): the orientation's own rate of change must
// be what the gyro measures; an orientation estimate that drifts (a filter integrating a biased gyro, or
// a fault) turns at a rate the gyro does not see. The difference, averaged with time constant tau_s, is
// the drift rate estimate (a flat walk: at most 0.0015 rad/s). It cannot say which of the two is wrong,
// nor see a drift the gyro shares, and it does not correct the orientation: it reports.
#include <Eigen/Geometry>

namespace walk_control {

struct ImuDriftMonitorConfig {
  double tau_s = 2.0;
  double drift_above_rad_s = 0.005;
  double drift_clear_rad_s = 0.0025;  ///< hysteresis: a drift near the limit is not reported on and off
};

class ImuDriftMonitor {
 public:
  using Config = ImuDriftMonitorConfig;
  explicit ImuDriftMonitor(Config config = Config{}) : config_(config) {}

  /// One sample: the orientation (body in world) and the gyro (body axes), dt_s after the previous one.
  void update(const Eigen::Quaterniond& orientation, const Eigen::Vector3d& gyro_rad_s, double dt_s);
  void reset() { *this = ImuDriftMonitor(config_); }

  /// Estimated drift of the orientation, body axes [rad/s].
  const Eigen::Vector3d& drift_rad_s() const { return drift_rad_s_; }
  bool drifting() const { return drifting_; }

 private:
  Config config_;
  bool started_ = false;
  Eigen::Quaterniond last_orientation_{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d last_gyro_rad_s_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d drift_rad_s_{Eigen::Vector3d::Zero()};
  bool drifting_ = false;
};

}  // namespace walk_control
