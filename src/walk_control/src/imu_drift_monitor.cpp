#include "walk_control/imu_drift_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace walk_control {

void ImuDriftMonitor::update(const Eigen::Quaterniond& orientation, const Eigen::Vector3d& gyro_rad_s, double dt_s) {
  if (!orientation.coeffs().allFinite() || !gyro_rad_s.allFinite()) return;
  if (started_ && std::isfinite(dt_s) && dt_s > 0.0) {
    const Eigen::AngleAxisd turn(last_orientation_.conjugate() * orientation);  // body axes
    const double angle = turn.angle() > M_PI ? turn.angle() - 2.0 * M_PI : turn.angle();
    const Eigen::Vector3d orientation_rate = turn.axis() * angle / dt_s;
    const Eigen::Vector3d gyro_mean = 0.5 * (gyro_rad_s + last_gyro_rad_s_);
    drift_rad_s_ += std::min(1.0, dt_s / config_.tau_s) * (orientation_rate - gyro_mean - drift_rad_s_);
    drifting_ = drift_rad_s_.norm() > (drifting_ ? config_.drift_clear_rad_s : config_.drift_above_rad_s);
  }
  last_orientation_ = orientation;
  last_gyro_rad_s_ = gyro_rad_s;
  started_ = true;
}

}  // namespace walk_control
