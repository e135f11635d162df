#include "walk_control/ankle_orientation_controller.hpp"

#include <cmath>
#include <stdexcept>

namespace walk_control {
namespace {

constexpr double kKpMax = 100.0;
constexpr double kKrMax = 50.0;

}  // namespace

const ParamTable<AnkleOrientationParams>& AnkleOrientationParams::describe() {
  static const ParamTable<AnkleOrientationParams> table{
      {"kp_pitch", "1/s", &AnkleOrientationParams::kp_pitch_per_s, 0.0, kKpMax, true,
       "pitch-angle gain; paper 0.0158 per count x 1400 counts/rad"},
      {"kp_roll", "1/s", &AnkleOrientationParams::kp_roll_per_s, 0.0, kKpMax, true,
       "roll-angle gain; paper 0.0158 per count x 840 counts/rad"},
      {"kr", "1/s", &AnkleOrientationParams::kr_per_s, 0.0, kKrMax, true, "return-to-neutral rate (paper: 6)"},
      {"max_angle", "rad", &AnkleOrientationParams::max_angle_rad, 0.0, 0.4, false,
       "clamp of each angle correction"},
  };
  return table;
}

AnkleOrientationController::AnkleOrientationController(const AnkleOrientationParams& params) : params_(params) {
  if (auto error = params_.validate()) throw std::invalid_argument("ankle orientation controller: " + *error);
  for (std::size_t i = 0; i < kFootCount; ++i) {
    pitch_[i] = LeakyIntegrator({kKpMax, kKrMax}, {}, {});
    roll_[i] = LeakyIntegrator({kKpMax, kKrMax}, {}, {});
  }
  apply_params();
}

void AnkleOrientationController::apply_params() {
  const LeakyIntegrator::OutputRange range{-params_.max_angle_rad, params_.max_angle_rad};
  for (std::size_t i = 0; i < kFootCount; ++i) {
    pitch_[i].set_gains({params_.kp_pitch_per_s, params_.kr_per_s});
    roll_[i].set_gains({params_.kp_roll_per_s, params_.kr_per_s});
    pitch_[i].set_output_range(range);
    roll_[i].set_output_range(range);
  }
}

ErrorMessage AnkleOrientationController::set_param(std::string_view name, double value) {
  if (auto error = set_param_in(params_, AnkleOrientationParams::describe(), name, value, Edit::kLive)) {
    return error;
  }
  apply_params();
  return std::nullopt;
}

void AnkleOrientationController::reset() {
  for (std::size_t i = 0; i < kFootCount; ++i) {
    pitch_[i].reset();
    roll_[i].reset();
  }
}

AnkleOrientationOutput AnkleOrientationController::update(const AnkleOrientationInput& input, double dt_s) {
  constexpr double kDesiredAngle_rad = 0.0;  // alpha_d: sole parallel to the ground
  AnkleOrientationOutput out;
  out.status = input.enabled ? UpdateStatus::kOk : UpdateStatus::kDisabled;
  for (std::size_t i = 0; i < kFootCount; ++i) {
    const BumpEstimate& bump = input.bump[i];
    double pitch_error = 0.0;
    double roll_error = 0.0;
    if (input.enabled && bump.plane_valid) {
      pitch_error = bump.pitch_rad - kDesiredAngle_rad;
      roll_error = bump.roll_rad - kDesiredAngle_rad;
      if (std::isfinite(pitch_error) && std::isfinite(roll_error)) {
        out.active[i] = true;
      } else {
        pitch_error = roll_error = 0.0;
        out.status = UpdateStatus::kRejectedInput;
      }
    }
    const bool stepped = pitch_[i].step(pitch_error, dt_s) == LeakyIntegrator::StepStatus::kOk &&
                         roll_[i].step(roll_error, dt_s) == LeakyIntegrator::StepStatus::kOk;
    if (!stepped) {
      out.status = UpdateStatus::kRejectedTimeStep;
      out.active[i] = false;
    }
    out.d_pitch_rad[i] = pitch_[i].output();
    out.d_roll_rad[i] = roll_[i].output();
  }
  return out;
}

}  // namespace walk_control
