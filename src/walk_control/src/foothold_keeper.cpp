#include "walk_control/foothold_keeper.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace walk_control {

const ParamTable<FootholdKeeperParams>& FootholdKeeperParams::describe() {
  using P = FootholdKeeperParams;
  static const ParamTable<P> table{
      {"keep_gain", "1", &P::gain, 0.0, 1.0, true,
       "foothold keeper: share of the measured landing drift taken out of the swing foot, CoM and ZMP (0: off)"},
      {"keep_lateral_gain", "1", &P::lateral_gain, 0.0, 1.0, true,
       "foothold keeper: of keep_gain, the share across the walking direction"},
      {"keep_max_offset", "m", &P::max_offset_m, 0.0, 0.1, true,
       "foothold keeper: bound per axis on each foot's offset and on the drift"},
      {"keep_ramp_fraction", "1", &P::ramp_fraction, 0.05, 1.0, true,
       "foothold keeper: the swing foot leaves its lift-off offset over this much of the swing"},
      {"keep_loaded_above", "N", &P::loaded_above_n, 10.0, 1000.0, true,
       "foothold keeper: a foot with more F/T normal force carries load"},
      {"keep_decay_time", "s", &P::decay_time_s, 0.01, 5.0, true,
       "foothold keeper: disabled, the offsets and the drift fade with this time constant"},
      {"keep_reference_time", "s", &P::reference_time_s, 0.0, 1.0, true,
       "foothold keeper: low-pass time constant on the CoM and ZMP references' shift by the drift"},
  };
  return table;
}

FootholdKeeper::FootholdKeeper(const FootholdKeeperParams& params) : ParameterisedLaw(params, "foothold keeper") {}

Eigen::Vector2d FootholdKeeper::clamped(const Eigen::Vector2d& v) const {
  const double bound = params_.max_offset_m;
  return v.cwiseMax(-bound).cwiseMin(bound);
}

Eigen::Vector2d FootholdKeeper::against(const Eigen::Vector2d& correction_m, double heading_rad) const {
  const Eigen::Rotation2Dd heading(heading_rad);
  Eigen::Vector2d in_heading = heading.inverse() * correction_m;
  in_heading.y() *= params_.lateral_gain;
  return -params_.gain * (heading * in_heading);
}

// Double support after a single support on last_stance_: the new foot's landing error is the measured
// vector from the old foot to it minus the commanded one, collected while both feet carry load (its
// median joins the drift when the next single support starts).
void FootholdKeeper::measure_landing(const FootholdKeeperInput& input) {
  if (last_stance_ < 0) return;
  const auto old_foot = static_cast<std::size_t>(last_stance_);
  const std::size_t new_foot = 1 - old_foot;
  const bool both_loaded = input.force_z_n[0] > params_.loaded_above_n && input.force_z_n[1] > params_.loaded_above_n;
  const Eigen::Vector2d error = (input.measured_ankle_xy_m[new_foot] - input.measured_ankle_xy_m[old_foot]) -
                                (input.target_ankle_xy_m[new_foot] - input.target_ankle_xy_m[old_foot]);
  if (!both_loaded || !error.allFinite() || landing_samples_ == kMaxLandingSamples) return;
  landing_error_m_[landing_samples_++] = error;
}

Eigen::Vector2d FootholdKeeper::median_landing_error() {
  Eigen::Vector2d median;
  for (int axis = 0; axis < 2; ++axis) {
    std::array<double, kMaxLandingSamples> values{};
    for (std::size_t i = 0; i < landing_samples_; ++i) values[i] = landing_error_m_[i](axis);
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(landing_samples_ / 2);
    std::nth_element(values.begin(), middle, values.begin() + static_cast<std::ptrdiff_t>(landing_samples_));
    median(axis) = *middle;
  }
  return median;
}

void FootholdKeeper::place_swing_foot(const FootholdKeeperInput& input, std::size_t swing) {
  offsets_.note_lift_off(swing);
  if (input.force_z_n[swing] > params_.loaded_above_n) return;  // landed early: it stays where it is
  Eigen::Vector2d wanted = against(drift_m_, input.heading_rad);
  if (!wanted.allFinite()) wanted = offsets_.at_lift_off_m(swing);
  offsets_.move_swing_foot(swing, clamped(wanted), input.plan.swing_progress, params_.ramp_fraction);
}

const PerFoot<Eigen::Vector2d>& FootholdKeeper::update(const FootholdKeeperInput& input, double dt_s) {
  const auto& plan = input.plan;
  if (!plan.in_air[0] && !plan.in_air[1]) {
    if (input.enabled) measure_landing(input);
  } else {
    // The stance is followed while disabled too, so that the first landing after an enable is measured
    // from the foot that really stood.
    const int stance = plan.in_air[0] ? 1 : 0;
    if (stance != last_stance_) {
      if (last_stance_ >= 0 && landing_samples_ > 0) drift_m_ = clamped(drift_m_ + median_landing_error());
      landing_samples_ = 0;
      last_stance_ = stance;
    }
    if (input.enabled) place_swing_foot(input, static_cast<std::size_t>(1 - stance));
  }
  if (!input.enabled) {
    const double keep = std::exp(-std::max(dt_s, 0.0) / params_.decay_time_s);
    offsets_.scale(keep);
    drift_m_ *= keep;
  }
  offsets_.end_tick(plan.in_air);
  const double beta = dt_s / (std::max(params_.reference_time_s, 0.0) + dt_s);
  reference_shift_m_ += beta * (against(drift_m_, input.heading_rad) - reference_shift_m_);
  return offsets_.offset_m();
}

void FootholdKeeper::reset() {
  offsets_.reset();
  drift_m_.setZero();
  reference_shift_m_.setZero();
  landing_samples_ = 0;
  last_stance_ = -1;
}

}  // namespace walk_control
