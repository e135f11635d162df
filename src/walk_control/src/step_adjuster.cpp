#include "walk_control/step_adjuster.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace walk_control {
namespace {

double beyond(double value, double deadband) { return std::copysign(std::max(std::abs(value) - deadband, 0.0), value); }

}  // namespace

const ParamTable<StepAdjusterParams>& StepAdjusterParams::describe() {
  using P = StepAdjusterParams;
  static const ParamTable<P> table{
      {"step_gain", "1", &P::gain, 0.0, 5.0, true,
       "step adjuster: the swing foothold moves by this x the DCM error beyond the deadband (0: off)"},
      {"step_deadband", "m", &P::deadband_m, 0.0, 0.1, true,
       "step adjuster: DCM errors below this (per axis of the foot frame) move nothing"},
      {"step_max_forward", "m", &P::max_forward_m, 0.0, 0.15, true, "step adjuster: at most this far forward"},
      {"step_max_backward", "m", &P::max_backward_m, 0.0, 0.15, true, "step adjuster: at most this far backward"},
      {"step_max_outward", "m", &P::max_outward_m, 0.0, 0.1, true,
       "step adjuster: at most this far away from the stance foot"},
      {"step_max_inward", "m", &P::max_inward_m, 0.0, 0.04, true,
       "step adjuster: at most this far toward the stance foot (the soles are 4.5 cm apart)"},
      {"step_ramp_fraction", "1", &P::ramp_fraction, 0.05, 1.0, true,
       "step adjuster: the swing foot leaves its lift-off offset over this much of the swing"},
      {"step_decay_time", "s", &P::decay_time_s, 0.01, 5.0, true,
       "step adjuster: disabled, the offsets fade with this time constant"},
      {"step_observer_rate", "1/s", &P::observer_rate_per_s, 1.0, 100.0, true,
       "step adjuster: the DCM observer corrects toward the kinematic CoM at this rate"},
  };
  return table;
}

StepAdjuster::StepAdjuster(const StepAdjusterParams& params) : ParameterisedLaw(params, "step adjuster") {}

Eigen::Vector2d StepAdjuster::wanted(std::size_t swing, double yaw_rad, const Eigen::Vector2d& dcm_error_m) const {
  if (!dcm_error_m.allFinite()) return offsets_.at_lift_off_m(swing);
  const Eigen::Rotation2Dd heading(yaw_rad);
  const Eigen::Vector2d error_in_foot = heading.inverse() * dcm_error_m;
  // y of the foot frame points left: outward is -y for the right foot, +y for the left.
  const bool right = swing == index(Foot::kRight);
  const double min_y = right ? -params_.max_outward_m : -params_.max_inward_m;
  const double max_y = right ? params_.max_inward_m : params_.max_outward_m;
  const Eigen::Vector2d offset_in_foot(
      std::clamp(params_.gain * beyond(error_in_foot.x(), params_.deadband_m), -params_.max_backward_m,
                 params_.max_forward_m),
      std::clamp(params_.gain * beyond(error_in_foot.y(), params_.deadband_m), min_y, max_y));
  return heading * offset_in_foot;
}

const PerFoot<Eigen::Vector2d>& StepAdjuster::update(const StepAdjusterInput& input, double dt_s) {
  const auto& plan = input.plan;
  if (!input.enabled) {
    offsets_.scale(std::exp(-std::max(dt_s, 0.0) / params_.decay_time_s));
  } else if (plan.in_air[0] != plan.in_air[1]) {
    const std::size_t swing = plan.in_air[0] ? 0 : 1;
    offsets_.note_lift_off(swing);
    offsets_.move_swing_foot(swing, wanted(swing, input.planned_yaw_rad[swing], input.dcm_error_m), plan.swing_progress,
                             params_.ramp_fraction);
  }
  offsets_.end_tick(plan.in_air);
  return offsets_.offset_m();
}

void StepAdjuster::reset() { offsets_.reset(); }

}  // namespace walk_control
