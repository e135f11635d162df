#include "walk_control/zmp_com_admittance.hpp"

#include <stdexcept>

namespace walk_control {
namespace {

constexpr double kGainMax = 20.0;
constexpr double kKrMax = 10.0;

}  // namespace

const ParamTable<ZmpComParams>& ZmpComParams::describe() {
  static const ParamTable<ZmpComParams> table{
      {"kp_zmp_x", "1/s", &ZmpComParams::kp_zmp_x_per_s, 0.0, kGainMax, true, "ZMP error gain, x (authors: 1.5)"},
      {"kp_zmp_y", "1/s", &ZmpComParams::kp_zmp_y_per_s, 0.0, kGainMax, true, "ZMP error gain, y (authors: 1)"},
      {"kc_com_x", "1/s", &ZmpComParams::kc_com_x_per_s, 0.0, kGainMax, true, "CoM error gain, x (authors: 4.5)"},
      {"kc_com_y", "1/s", &ZmpComParams::kc_com_y_per_s, 0.0, kGainMax, true, "CoM error gain, y (authors: 4)"},
      {"kr", "1/s", &ZmpComParams::kr_per_s, 0.0, kKrMax, true, "leak back to zero offset (ours: 0.5)"},
      {"offset_x_min", "m", &ZmpComParams::offset_x_min_m, -0.15, 0.0, false, "lower clamp of the x offset"},
      {"offset_x_max", "m", &ZmpComParams::offset_x_max_m, 0.0, 0.15, false, "upper clamp of the x offset"},
      {"offset_y_max", "m", &ZmpComParams::offset_y_max_m, 0.0, 0.1, false, "clamp of |y offset|"},
      {"deflection_in_com_estimate", &ZmpComParams::deflection_in_com_estimate, false,
       "the measured CoM with the legs' deflection (joint_stiffness_nm_per_rad) added to the encoders"},
      {"touchdown_hold", &ZmpComParams::touchdown_hold, false,
       "anchor the estimate at a foot held where it touched down early (must agree with the commander's)"},
  };
  return table;
}

ZmpComAdmittance::ZmpComAdmittance(const ZmpComParams& params)
    : ParameterisedLaw(params, "ZMP-CoM admittance"),
      offset_x_({1.0, kKrMax}, {}, {}),
      offset_y_({1.0, kKrMax}, {}, {}) {
  apply_params();
}

void ZmpComAdmittance::apply_params() {
  offset_x_.set_gains({1.0, params_.kr_per_s});
  offset_y_.set_gains({1.0, params_.kr_per_s});
  offset_x_.set_output_range({params_.offset_x_min_m, params_.offset_x_max_m});
  offset_y_.set_output_range({-params_.offset_y_max_m, params_.offset_y_max_m});
}

void ZmpComAdmittance::reset() {
  offset_x_.reset();
  offset_y_.reset();
}

ZmpComOutput ZmpComAdmittance::update(const ZmpComInput& input, double dt_s) {
  ZmpComOutput out;
  Eigen::Vector2d zmp_error = Eigen::Vector2d::Zero();
  Eigen::Vector2d com_error = Eigen::Vector2d::Zero();
  if (!input.enabled) {
    out.status = UpdateStatus::kDisabled;
  } else {
    if (input.measured_zmp_valid) zmp_error = input.desired_zmp_xy - input.measured_zmp_xy;
    if (input.measured_com_valid) com_error = input.desired_com_xy - input.measured_com_xy;
    if (!zmp_error.allFinite() || !com_error.allFinite()) {
      zmp_error.setZero();
      com_error.setZero();
      out.status = UpdateStatus::kRejectedInput;
    }
  }
  const Eigen::Vector2d kp(params_.kp_zmp_x_per_s, params_.kp_zmp_y_per_s);
  const Eigen::Vector2d kc(params_.kc_com_x_per_s, params_.kc_com_y_per_s);
  out.velocity_xy_m_per_s = -kp.cwiseProduct(zmp_error) + kc.cwiseProduct(com_error);
  const bool stepped = offset_x_.step(out.velocity_xy_m_per_s.x(), dt_s) == LeakyIntegrator::StepStatus::kOk &&
                       offset_y_.step(out.velocity_xy_m_per_s.y(), dt_s) == LeakyIntegrator::StepStatus::kOk;
  if (!stepped) out.status = UpdateStatus::kRejectedTimeStep;
  out.com_offset_xy_m = Eigen::Vector2d(offset_x_.output(), offset_y_.output());
  return out;
}

}  // namespace walk_control
