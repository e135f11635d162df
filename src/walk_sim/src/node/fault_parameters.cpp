#include "fault_parameters.hpp"

#include <cmath>
#include <string>

namespace walk_sim::node {
namespace {

using walk::runtime::ParameterSpec;
using walk::runtime::ParameterTable;
using Apply = std::function<void(const SensorFaultConfig&)>;

constexpr double kAllCornersMask = 255.0;
constexpr const char* kMaskBits = "bits r_A 1 r_B 2 r_C 4 r_D 8 l_A 16 l_B 32 l_C 64 l_D 128";

void declare_mask(ParameterTable& table, const std::string& name, const std::string& what, PerFootCorner<bool>& corners,
                  SensorFaultConfig& faults, const Apply& apply) {
  table.declare(
      {name, "mask", 0.0, kAllCornersMask, true, what + ": " + kMaskBits},
      [&corners] { return static_cast<double>(corner_mask(corners)); },
      [&corners, &faults, apply](double value) {
        if (value != std::floor(value)) return std::string("expected a whole number (a corner bit mask)");
        corners = corners_of_mask(static_cast<unsigned>(value));
        apply(faults);
        return std::string();
      });
}

void declare_value(ParameterTable& table, const ParameterSpec& spec, double& field, SensorFaultConfig& faults,
                   const Apply& apply) {
  table.declare(
      spec, [&field] { return field; },
      [&field, &faults, apply](double value) {
        field = value;
        apply(faults);
        return std::string();
      });
}

}  // namespace

void declare_fault_parameters(ParameterTable& table, SensorFaultConfig& faults, const Apply& apply) {
  declare_mask(table, "fault_bump_dead", "corners reading 0", faults.bump_dead, faults, apply);
  declare_mask(table, "fault_bump_stuck", "corners holding their value", faults.bump_stuck, faults, apply);
  declare_mask(table, "fault_bump_noisy", "corners with extra noise", faults.bump_noisy, faults, apply);
  declare_mask(table, "fault_bump_dropping", "corners dropping out", faults.bump_dropping, faults, apply);
  declare_value(table, {"fault_bump_noise_m", "m", 0.0, 0.02, true, "extra bump noise (std dev) on noisy corners"},
                faults.bump_noise_m, faults, apply);
  declare_value(table, {"fault_bump_dropout_rate", "1/tick", 0.0, 1.0, true, "dropout probability of dropping corners"},
                faults.bump_dropout_rate, faults, apply);
  const char* feet[] = {"r", "l"};
  for (std::size_t f = 0; f < kFootCount; ++f) {
    declare_value(table,
                  {std::string("fault_") + feet[f] + "_ft_spike_rate", "1/tick", 0.0, 1.0, true,
                   "probability per tick of a one-tick Fz spike of fault_ft_spike_n"},
                  faults.ft_spike_rate[f], faults, apply);
  }
  declare_value(table, {"fault_ft_spike_n", "N", 0.0, 2000.0, true, "F/T spike size (random sign)"}, faults.ft_spike_n,
                faults, apply);
  for (std::size_t f = 0; f < kFootCount; ++f) {
    declare_value(table,
                  {std::string("fault_") + feet[f] + "_ft_bias_n", "N", -500.0, 500.0, true, "constant offset on Fz"},
                  faults.ft_bias_n[f], faults, apply);
  }
  const char* axes[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    declare_value(table,
                  {std::string("fault_imu_drift_") + axes[i], "rad/s", -0.5, 0.5, true,
                   "IMU orientation error growth about the pelvis axis (0 on all: repaired)"},
                  faults.imu_drift_rad_per_s[i], faults, apply);
  }
}

}  // namespace walk_sim::node
