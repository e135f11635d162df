#pragma once
// Injected sensor faults (docs/decisions.md, "Sensor faults"): applied to a SensorSample after the normal
// noise, from the config (`faults:` in config/sim/sim.yaml) or live (walkctl set sim fault_...).
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string>

#include "walk_config/param_table.hpp"
#include "walk_sim/sensor_sample.hpp"

namespace walk_sim {

template <typename T>
using PerFootCorner = std::array<std::array<T, kCornerCount>, kFootCount>;

/// What is broken. Corners are [foot][corner] (0 = right; A-D as docs/conventions.md).
struct SensorFaultConfig {
  PerFootCorner<bool> bump_dead{};      ///< reads 0 (valid): looks like a corner in the air
  PerFootCorner<bool> bump_stuck{};     ///< holds the reading it had when the fault began
  PerFootCorner<bool> bump_noisy{};     ///< extra gaussian noise of bump_noise_m, clamped to the travel
  PerFootCorner<bool> bump_dropping{};  ///< flagged invalid (value NaN) with probability bump_dropout_rate
  double bump_noise_m = 0.003;
  double bump_dropout_rate = 0.3;                  ///< per tick
  std::array<double, kFootCount> ft_spike_rate{};  ///< probability per tick of a one-tick Fz spike
  double ft_spike_n = 400.0;                       ///< spike size, random sign
  std::array<double, kFootCount> ft_bias_n{};      ///< constant offset on Fz
  /// The IMU orientation's error grows at this rate (rotation vector, pelvis axes), as an orientation
  /// filter integrating a biased gyro would; the gyro itself reads true.
  Vec3 imu_drift_rad_per_s{};
  std::uint64_t seed = 1;  ///< the faults' own generator: they never shift the normal noise's draws

  bool any() const;

  /// The `faults:` section's numbers (src/sim_params.cpp); the corner lists, the per-foot pairs, the IMU
  /// drift and `seed` are read beside them.
  static const walk::config::ParamTable<SensorFaultConfig>& describe();
};

/// Corner sets as bit masks (the live parameters): bit 4 * foot + corner, r_A = 1 ... l_D = 128.
unsigned corner_mask(const PerFootCorner<bool>& corners);
PerFootCorner<bool> corners_of_mask(unsigned mask);
/// "r_A", "l_D": the names the config lists corners by.
std::string corner_name(std::size_t foot, std::size_t corner);
/// The corner called `name`, or nothing.
std::optional<std::pair<std::size_t, std::size_t>> corner_by_name(const std::string& name);

/// Applies SensorFaultConfig to each published sample. Deterministic: the same seed, config changes at
/// the same ticks and samples give the same output (lockstep runs repeat bit for bit).
class SensorFaults {
 public:
  explicit SensorFaults(const SensorFaultConfig& config = {});

  /// Live change; a corner newly stuck holds the next sample's value.
  void set_config(const SensorFaultConfig& config);
  const SensorFaultConfig& config() const { return config_; }
  /// Re-seeds and forgets held values and the IMU's accumulated error (Simulation::reset).
  void reset();
  void apply(SensorSample& sample);
  /// What is injected now, e.g. "r_B dead, l_ft spikes 0.05/tick, imu drift": for the sim's status.
  std::string describe() const;

 private:
  void apply_bump(std::size_t foot, std::size_t corner, SensorSample& sample);
  void apply_ft(std::size_t foot, SensorSample& sample);
  void apply_imu(SensorSample& sample);

  SensorFaultConfig config_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  std::uniform_real_distribution<double> unit_uniform_{0.0, 1.0};
  PerFootCorner<double> last_valid_m_{};
  PerFootCorner<std::optional<double>> held_m_{};
  Vec3 imu_error_rad_{};
  std::optional<double> last_time_s_;
};

}  // namespace walk_sim
