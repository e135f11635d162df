#include "walk_control/bump_foot_length_controller.hpp"

#include <cmath>
#include <stdexcept>

namespace walk_control {
namespace {

constexpr double kKpMax = 100.0;
constexpr double kKrMax = 20.0;

}  // namespace

const ParamTable<BumpFootLengthParams>& BumpFootLengthParams::describe() {
  static const ParamTable<BumpFootLengthParams> table{
      {"kp", "1/s", &BumpFootLengthParams::kp_per_s, 0.0, kKpMax, true,
       "height-error gain; paper 0.005 m/s per count x 2800 counts/m = 14"},
      {"kr", "1/s", &BumpFootLengthParams::kr_per_s, 0.0, kKrMax, true, "return-to-neutral rate (paper: 1)"},
      {"max_lift", "m", &BumpFootLengthParams::max_lift_m, 0.0, 0.08, false, "clamp of du upward"},
      {"max_lower", "m", &BumpFootLengthParams::max_lower_m, 0.0, 0.05, false, "clamp of du downward"},
      {"whole_swing", "1", &BumpFootLengthParams::whole_swing, 0.0, 1.0, true,
       "1: act in the whole swing, the rising half too (a sagging swing foot is lifted before it scuffs); 0: the "
       "paper's descending swing only"},
      {"level_height", &BumpFootLengthParams::level_height, false,
       "p_m with the sole's own tilt (IMU + encoders) taken out of each corner's distance (not with nearest_corner)"},
      {"nearest_corner", &BumpFootLengthParams::nearest_corner, false,
       "p_m from the nearest corner in travel instead of the mean (not with level_height)"},
  };
  return table;
}

BumpFootLengthController::BumpFootLengthController(const BumpFootLengthParams& params)
    : ParameterisedLaw(params, "bump foot length controller") {
  for (auto& integrator : integrators_) {
    integrator = LeakyIntegrator({kKpMax, kKrMax}, {}, {});
  }
  apply_params();
}

void BumpFootLengthController::apply_params() {
  for (auto& integrator : integrators_) {
    integrator.set_gains({params_.kp_per_s, params_.kr_per_s});
    integrator.set_output_range({-params_.max_lower_m, params_.max_lift_m});
  }
}

void BumpFootLengthController::reset() {
  for (auto& integrator : integrators_) integrator.reset();
}

bool BumpFootLengthController::acts_on(Foot foot, const BumpFootLengthInput& input) const {
  return input.enabled && input.support_state.is_single_support() && input.support_state.swing_foot() == foot &&
         (input.support_state.swing_descending || params_.whole_swing > 0.5) && input.bump[index(foot)].height_valid;
}

BumpFootLengthOutput BumpFootLengthController::update(const BumpFootLengthInput& input, double dt_s) {
  BumpFootLengthOutput out;
  out.status = input.enabled ? UpdateStatus::kOk : UpdateStatus::kDisabled;
  for (Foot foot : {Foot::kRight, Foot::kLeft}) {
    const std::size_t i = index(foot);
    double error_m = 0.0;
    if (acts_on(foot, input)) {
      error_m = input.commanded_sole_height_m[i] - input.bump[i].mean_height_m;
      if (std::isfinite(error_m)) {
        out.active[i] = true;
      } else {
        error_m = 0.0;
        out.status = UpdateStatus::kRejectedInput;
      }
    }
    if (integrators_[i].step(error_m, dt_s) != LeakyIntegrator::StepStatus::kOk) {
      out.status = UpdateStatus::kRejectedTimeStep;
      out.active[i] = false;
    }
    out.du_m[i] = integrators_[i].output();
  }
  return out;
}

}  // namespace walk_control
