#include "walk_control/foot_force_controller.hpp"

#include <cmath>
#include <stdexcept>

namespace walk_control {
namespace {

constexpr double kKpMax = 0.0005;  // 10x the paper's gain
constexpr double kKrMax = 20.0;

}  // namespace

const ParamTable<FootForceParams>& FootForceParams::describe() {
  static const ParamTable<FootForceParams> table{
      {"kp", "m/s/N", &FootForceParams::kp_m_per_s_per_n, 0.0, kKpMax, true,
       "force-difference gain (paper Table I: 0.00005)"},
      {"kr", "1/s", &FootForceParams::kr_per_s, 0.0, kKrMax, true, "return-to-neutral rate (paper: 1)"},
      {"max_dz", "m", &FootForceParams::max_dz_m, 0.0, 0.1, false, "clamp of |dz|"},
      {"hold_ft_spikes", &FootForceParams::hold_ft_spikes, false,
       "a Fz spike (the feet's sum against the accelerometer) is held at the last accepted value, not passed"},
  };
  return table;
}

FootForceController::FootForceController(const FootForceParams& params)
    : ParameterisedLaw(params, "foot force controller"),
      integrator_(LeakyIntegrator::GainMaxima{kKpMax, kKrMax}, LeakyIntegrator::Gains{},
                  LeakyIntegrator::OutputRange{}) {
  apply_params();
}

void FootForceController::apply_params() {
  // Both calls succeed: the table's ranges are within the integrator's maxima.
  integrator_.set_gains({params_.kp_m_per_s_per_n, params_.kr_per_s});
  integrator_.set_output_range({-params_.max_dz_m, params_.max_dz_m});
}

FootForceOutput FootForceController::update(const FootForceInput& input, double dt_s) {
  FootForceOutput out;
  const std::size_t l = index(Foot::kLeft);
  const std::size_t r = index(Foot::kRight);
  double error_n = 0.0;
  if (!input.enabled) {
    out.status = UpdateStatus::kDisabled;
  } else {
    error_n = (input.desired_fz_n[l] - input.desired_fz_n[r]) - (input.measured_fz_n[l] - input.measured_fz_n[r]);
    if (!std::isfinite(error_n)) {
      error_n = 0.0;
      out.status = UpdateStatus::kRejectedInput;
    }
  }
  if (integrator_.step(error_n, dt_s) != LeakyIntegrator::StepStatus::kOk) {
    out.status = UpdateStatus::kRejectedTimeStep;
  }
  out.dz_m = integrator_.output();
  out.ankle_dz_m[l] = -0.5 * out.dz_m;
  out.ankle_dz_m[r] = +0.5 * out.dz_m;
  return out;
}

}  // namespace walk_control
