#pragma once
// Checks of the two ankle F/T sensors' Fz (docs/decisions.md, "Sensor faults").
//  - Spike: the feet's vertical forces must add up to what the pelvis accelerometer says the body
//    accelerates with, sum Fz = m (g + a_z) (measured here within 215 N on every tick of a flat walk,
//    touchdown chatter included: a rate check on Fz alone cannot tell a spike from a touchdown, which
//    moves Fz by 900 N in one 5 ms tick). A tick whose sum is off by more than spike_residual_n has the
//    foot whose Fz jumped most in that direction held at its last accepted value (at most max_held_ticks
//    in a row: a lasting offset is no spike).
//  - Bias: a foot the plan does not load (desired Fz below unloaded_below_n: the swing foot) should read
//    about 0; its average there (time constant bias_tau_s) beyond bias_above_n is reported. It is not
//    removed: the same average holds the swing foot's own inertia and early contacts (10-12 N on flat
//    ground), so subtracting it would change the healthy law.
#include "walk_control/foot.hpp"

namespace walk_control {

struct ForceSensorMonitorConfig {
  double robot_mass_kg = 0.0;  ///< 0: no spike check (no mass known)
  double spike_residual_n = 300.0;
  int max_held_ticks = 3;
  double unloaded_below_n = 1.0;
  double bias_tau_s = 1.0;
  double bias_above_n = 50.0;
};

struct ForceSensorInput {
  PerFoot<double> fz_n{};
  PerFoot<double> desired_fz_n{};
  /// Specific force along world z from the IMU (accelerometer turned by its orientation) [m/s^2].
  double vertical_specific_force_m_s2 = 0.0;
  bool accelerometer_valid = false;
};

struct ForceScreen {
  PerFoot<double> fz_n{};    ///< the measured Fz, a spiked foot's replaced by its last accepted value
  PerFoot<bool> spike{};     ///< this tick's reading was held as a spike
  PerFoot<double> bias_n{};  ///< average Fz while the plan does not load the foot
  PerFoot<bool> biased{};    ///< |bias_n| > bias_above_n
};

class ForceSensorMonitor {
 public:
  using Config = ForceSensorMonitorConfig;
  explicit ForceSensorMonitor(Config config = Config{}) : config_(config) {}

  ForceScreen screen(const ForceSensorInput& input, double dt_s);
  void reset() { *this = ForceSensorMonitor(config_); }
  unsigned long spikes() const { return spikes_; }

 private:
  /// The foot to hold this tick, or -1.
  int spiked_foot(const ForceSensorInput& input) const;

  Config config_;
  bool started_ = false;
  PerFoot<double> accepted_n_{};
  PerFoot<int> held_ticks_{};
  PerFoot<double> bias_n_{};
  unsigned long spikes_ = 0;
};

}  // namespace walk_control
