#include "walk_control/leaky_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace walk_control {
namespace {

ErrorMessage check_gain(const char* name, double value, double max) {
  if (std::isfinite(value) && value >= 0.0 && value <= max) return std::nullopt;
  return std::string("leaky integrator gain ") + name + " = " + std::to_string(value) + " must be finite and in [0, " +
         std::to_string(max) + "]";
}

}  // namespace

LeakyIntegrator::LeakyIntegrator(GainMaxima maxima, Gains gains, OutputRange range) : maxima_(maxima) {
  if (!(std::isfinite(maxima.kp_max) && maxima.kp_max >= 0.0 && std::isfinite(maxima.kr_max) && maxima.kr_max >= 0.0)) {
    throw std::invalid_argument("leaky integrator: gain maxima must be finite and >= 0");
  }
  if (auto error = set_gains(gains)) throw std::invalid_argument(*error);
  if (auto error = set_output_range(range)) throw std::invalid_argument(*error);
}

ErrorMessage LeakyIntegrator::set_gains(Gains gains) {
  if (auto error = check_gain("kp", gains.kp, maxima_.kp_max)) return error;
  if (auto error = check_gain("kr", gains.kr, maxima_.kr_max)) return error;
  gains_ = gains;
  return std::nullopt;
}

ErrorMessage LeakyIntegrator::set_output_range(OutputRange range) {
  if (!(std::isfinite(range.lower) && std::isfinite(range.upper) && range.lower <= range.upper)) {
    return "leaky integrator output range [" + std::to_string(range.lower) + ", " + std::to_string(range.upper) +
           "] must be finite with lower <= upper";
  }
  range_ = range;
  output_ = std::clamp(output_, range_.lower, range_.upper);
  return std::nullopt;
}

LeakyIntegrator::StepStatus LeakyIntegrator::step(double error, double dt_s, Leak leak) {
  if (!std::isfinite(error) || !std::isfinite(dt_s) || !(dt_s > 0.0)) return StepStatus::kRejectedInput;
  const double kr = leak == Leak::kOn ? gains_.kr : 0.0;
  const double kr_dt = kr * dt_s;
  const double decay = std::exp(-kr_dt);
  // (1 - exp(-kr dt)) / kr, written with expm1 so that it stays accurate as kr -> 0.
  const double input_weight = kr > 0.0 ? -std::expm1(-kr_dt) / kr : dt_s;
  output_ = decay * output_ + gains_.kp * input_weight * error;
  output_ = std::clamp(output_, range_.lower, range_.upper);
  return StepStatus::kOk;
}

void LeakyIntegrator::reset(double value) {
  output_ = std::clamp(std::isfinite(value) ? value : 0.0, range_.lower, range_.upper);
}

}  // namespace walk_control
