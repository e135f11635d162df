#include "walk_control/force_sensor_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace walk_control {
int ForceSensorMonitor::spiked_foot(const ForceSensorInput& input) const {
  if (!(config_.robot_mass_kg > 0.0) || !input.accelerometer_valid || !started_) return -1;
  const double residual_n = input.fz_n[0] + input.fz_n[1] - config_.robot_mass_kg * input.vertical_specific_force_m_s2;
  if (!(std::abs(residual_n) > config_.spike_residual_n)) return -1;
  const double sign = residual_n > 0.0 ? 1.0 : -1.0;
  const double jump0 = sign * (input.fz_n[0] - accepted_n_[0]);
  const double jump1 = sign * (input.fz_n[1] - accepted_n_[1]);
  const int foot = jump0 >= jump1 ? 0 : 1;
  return held_ticks_[static_cast<std::size_t>(foot)] < config_.max_held_ticks ? foot : -1;
}

ForceScreen ForceSensorMonitor::screen(const ForceSensorInput& input, double dt_s) {
  ForceScreen out;
  const int spiked = spiked_foot(input);
  const double a = std::isfinite(dt_s) && dt_s > 0.0 ? std::min(1.0, dt_s / config_.bias_tau_s) : 0.0;
  for (std::size_t f = 0; f < kFootCount; ++f) {
    const bool hold = spiked == static_cast<int>(f);
    out.spike[f] = hold;
    if (hold) {
      ++spikes_;
      ++held_ticks_[f];
    } else {
      accepted_n_[f] = input.fz_n[f];
      held_ticks_[f] = 0;
    }
    out.fz_n[f] = accepted_n_[f];
    if (input.desired_fz_n[f] < config_.unloaded_below_n && std::isfinite(out.fz_n[f])) {
      bias_n_[f] += a * (out.fz_n[f] - bias_n_[f]);
    }
    out.bias_n[f] = bias_n_[f];
    out.biased[f] = std::abs(bias_n_[f]) > config_.bias_above_n;
  }
  started_ = true;
  return out;
}

}  // namespace walk_control
