#include "walk_control/joint_command_limiter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace walk_control {

JointCommandLimiter::JointCommandLimiter(const JointLimits& limits) : limits_(limits) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const double lo = limits.position_min_rad[j];
    const double hi = limits.position_max_rad[j];
    const double v = limits.velocity_max_rad_per_s[j];
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi)) {
      throw std::invalid_argument("joint command limiter: joint " + std::to_string(j) + " position range [" +
                                  std::to_string(lo) + ", " + std::to_string(hi) + "] rad is invalid");
    }
    if (!(std::isfinite(v) && v > 0.0)) {
      throw std::invalid_argument("joint command limiter: joint " + std::to_string(j) + " velocity limit " +
                                  std::to_string(v) + " rad/s must be finite and > 0");
    }
  }
}

void JointCommandLimiter::reset(const JointVector& measured_rad) {
  previous_rad_ = measured_rad;
  initialized_ = std::all_of(measured_rad.begin(), measured_rad.end(), [](double q) { return std::isfinite(q); });
}

LimiterOutput JointCommandLimiter::limit(const JointVector& target_rad, double dt_s) {
  ++counters_.ticks;
  LimiterOutput out;
  out.command_rad = previous_rad_;
  if (!initialized_) {
    out.status = LimiterStatus::kNotInitialized;
    return out;
  }
  const bool dt_ok = std::isfinite(dt_s) && dt_s > 0.0;
  const auto bad = std::find_if(target_rad.begin(), target_rad.end(), [](double q) { return !std::isfinite(q); });
  if (bad != target_rad.end()) out.first_bad_joint = static_cast<int>(bad - target_rad.begin());
  if (bad != target_rad.end() || !dt_ok) {
    out.status = LimiterStatus::kRejectedNonFinite;
    ++counters_.rejected_non_finite;
    return out;
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const std::uint16_t bit = static_cast<std::uint16_t>(1u << j);
    const double in_range = std::clamp(target_rad[j], limits_.position_min_rad[j], limits_.position_max_rad[j]);
    if (in_range != target_rad[j]) {
      out.position_clamped_mask |= bit;
      ++counters_.position_clamps;
    }
    const double max_step = limits_.velocity_max_rad_per_s[j] * dt_s;
    const double step = std::clamp(in_range - previous_rad_[j], -max_step, max_step);
    if (step != in_range - previous_rad_[j]) {
      out.rate_limited_mask |= bit;
      ++counters_.rate_limits;
    }
    out.command_rad[j] = previous_rad_[j] + step;
  }
  previous_rad_ = out.command_rad;
  return out;
}

}  // namespace walk_control
