#include "walk_sim/sensor_faults.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace walk_sim {
namespace {

constexpr double kBumpTravelM = 0.02;  // as SensorReadout::kBumpTravelM
constexpr std::array<char, kFootCount> kFootLetter{'r', 'l'};
constexpr std::array<char, kCornerCount> kCornerLetter{'A', 'B', 'C', 'D'};

bool any_of(const PerFootCorner<bool>& corners) {
  for (const auto& foot : corners) {
    for (bool c : foot) {
      if (c) return true;
    }
  }
  return false;
}

void list_corners(const PerFootCorner<bool>& corners, const char* what, std::string& out) {
  for (std::size_t f = 0; f < kFootCount; ++f) {
    for (std::size_t c = 0; c < kCornerCount; ++c) {
      if (corners[f][c]) out += (out.empty() ? "" : ", ") + corner_name(f, c) + " " + what;
    }
  }
}

}  // namespace

bool SensorFaultConfig::any() const {
  const bool ft = ft_spike_rate[0] > 0.0 || ft_spike_rate[1] > 0.0 || ft_bias_n[0] != 0.0 || ft_bias_n[1] != 0.0;
  const bool imu = imu_drift_rad_per_s[0] != 0.0 || imu_drift_rad_per_s[1] != 0.0 || imu_drift_rad_per_s[2] != 0.0;
  return ft || imu || any_of(bump_dead) || any_of(bump_stuck) || any_of(bump_noisy) || any_of(bump_dropping);
}

unsigned corner_mask(const PerFootCorner<bool>& corners) {
  unsigned mask = 0;
  for (std::size_t f = 0; f < kFootCount; ++f) {
    for (std::size_t c = 0; c < kCornerCount; ++c) {
      if (corners[f][c]) mask |= 1u << (kCornerCount * f + c);
    }
  }
  return mask;
}

PerFootCorner<bool> corners_of_mask(unsigned mask) {
  PerFootCorner<bool> out{};
  for (std::size_t f = 0; f < kFootCount; ++f) {
    for (std::size_t c = 0; c < kCornerCount; ++c) out[f][c] = (mask >> (kCornerCount * f + c)) & 1u;
  }
  return out;
}

std::string corner_name(std::size_t foot, std::size_t corner) {
  return std::string{kFootLetter[foot], '_', kCornerLetter[corner]};
}

std::optional<std::pair<std::size_t, std::size_t>> corner_by_name(const std::string& name) {
  for (std::size_t f = 0; f < kFootCount; ++f) {
    for (std::size_t c = 0; c < kCornerCount; ++c) {
      if (name == corner_name(f, c)) return std::make_pair(f, c);
    }
  }
  return std::nullopt;
}

SensorFaults::SensorFaults(const SensorFaultConfig& config) : config_(config), rng_(config.seed) {}

void SensorFaults::set_config(const SensorFaultConfig& config) {
  const bool reseed = config.seed != config_.seed;
  config_ = config;
  if (reseed) rng_.seed(config_.seed);
}

void SensorFaults::reset() {
  rng_.seed(config_.seed);
  unit_normal_.reset();
  unit_uniform_.reset();
  last_valid_m_ = {};
  held_m_ = {};
  imu_error_rad_ = {};
  last_time_s_.reset();
}

void SensorFaults::apply(SensorSample& sample) {
  for (std::size_t f = 0; f < kFootCount; ++f) {
    for (std::size_t c = 0; c < kCornerCount; ++c) apply_bump(f, c, sample);
    apply_ft(f, sample);
  }
  apply_imu(sample);
  last_time_s_ = sample.time_s;
}

// Order: extra noise, then a held value, then dead, then dropout (a dead corner can still drop out).
void SensorFaults::apply_bump(std::size_t f, std::size_t c, SensorSample& sample) {
  double& value = sample.bump_compression_m[f][c];
  bool& valid = sample.bump_valid[f][c];
  if (config_.bump_noisy[f][c] && valid) {
    value = std::clamp(value + config_.bump_noise_m * unit_normal_(rng_), 0.0, kBumpTravelM);
  }
  if (valid) last_valid_m_[f][c] = value;
  if (!config_.bump_stuck[f][c]) {
    held_m_[f][c].reset();
  } else {
    if (!held_m_[f][c]) held_m_[f][c] = last_valid_m_[f][c];
    value = *held_m_[f][c];
    valid = true;
  }
  if (config_.bump_dead[f][c]) {
    value = 0.0;
    valid = true;
  }
  if (config_.bump_dropping[f][c] && unit_uniform_(rng_) < config_.bump_dropout_rate) {
    value = std::numeric_limits<double>::quiet_NaN();
    valid = false;
  }
}

void SensorFaults::apply_ft(std::size_t f, SensorSample& sample) {
  double& fz = sample.ankle_wrench[f].force_n[2];
  fz += config_.ft_bias_n[f];
  if (config_.ft_spike_rate[f] > 0.0 && unit_uniform_(rng_) < config_.ft_spike_rate[f]) {
    fz += unit_uniform_(rng_) < 0.5 ? -config_.ft_spike_n : config_.ft_spike_n;
  }
}

void SensorFaults::apply_imu(SensorSample& sample) {
  const Eigen::Vector3d rate(config_.imu_drift_rad_per_s[0], config_.imu_drift_rad_per_s[1],
                             config_.imu_drift_rad_per_s[2]);
  Eigen::Map<Eigen::Vector3d> error(imu_error_rad_.data());
  if (rate.isZero()) {
    error.setZero();  // repaired: the filter reads true again
    return;
  }
  const double dt_s = last_time_s_ ? std::max(0.0, sample.time_s - *last_time_s_) : 0.0;
  error += rate * dt_s;
  const double angle = error.norm();
  if (angle <= 0.0) return;
  const auto& q = sample.imu_orientation_wxyz;
  const Eigen::Quaterniond drifted =
      (Eigen::Quaterniond(q[0], q[1], q[2], q[3]) * Eigen::Quaterniond(Eigen::AngleAxisd(angle, error / angle)))
          .normalized();
  sample.imu_orientation_wxyz = {drifted.w(), drifted.x(), drifted.y(), drifted.z()};
}

std::string SensorFaults::describe() const {
  std::string out;
  list_corners(config_.bump_dead, "dead", out);
  list_corners(config_.bump_stuck, "stuck", out);
  list_corners(config_.bump_noisy, "noisy", out);
  list_corners(config_.bump_dropping, "dropping", out);
  for (std::size_t f = 0; f < kFootCount; ++f) {
    const std::string ft = std::string{kFootLetter[f]} + "_ft";
    if (config_.ft_spike_rate[f] > 0.0) out += (out.empty() ? "" : ", ") + ft + " spikes";
    if (config_.ft_bias_n[f] != 0.0) out += (out.empty() ? "" : ", ") + ft + " bias";
  }
  const auto& d = config_.imu_drift_rad_per_s;
  if (d[0] != 0.0 || d[1] != 0.0 || d[2] != 0.0) out += (out.empty() ? "" : ", ") + std::string("imu drift");
  return out;
}

}  // namespace walk_sim
