#pragma once

#include <Eigen/Core>

#include "walk_control/foot.hpp"
#include "walk_control/leaky_integrator.hpp"
#include "walk_control/parameterised_law.hpp"

namespace walk_control {

/// Gains of the ZMP-CoM admittance. The paper gives none; the defaults are the authors' code:
/// kp = diag(1.5, 1), kc = diag(4.5, 4), offset x in [-0.07, 0.09] m, y in +-0.05 m.
/// kr (our addition, 0.5 /s): a disabled layer runs with e = 0 and needs a leak to return to zero. While
/// enabled and the CoM tracks its command, e_com ~ -offset, so kc already acts as a restoring rate of
/// 4-4.5 /s; adding 0.5 /s changes the steady correction by ~10 % and gives a 2 s decay when disabled.
struct ZmpComParams {
  double kp_zmp_x_per_s = 1.5;
  double kp_zmp_y_per_s = 1.0;
  double kc_com_x_per_s = 4.5;
  double kc_com_y_per_s = 4.0;
  double kr_per_s = 0.5;
  double offset_x_min_m = -0.07;
  double offset_x_max_m = 0.09;
  double offset_y_max_m = 0.05;  ///< symmetric: y in [-max, +max]
  /// The process's estimation (walk_zmp_admittance), not the law's: the measured CoM with the legs'
  /// deflection (joint_stiffness_nm_per_rad); and the support foot anchored where an early touchdown held
  /// it, as the commander holds it (must agree with commander.yaml's touchdown_hold).
  bool deflection_in_com_estimate = false;
  bool touchdown_hold = true;

  static const ParamTable<ZmpComParams>& describe();
  ErrorMessage set_param(std::string_view name, double value) {
    return set_param_in(*this, describe(), name, value, Edit::kConfigure);
  }
  ErrorMessage validate() const { return validate_in(*this, describe()); }
};

struct ZmpComInput {
  Eigen::Vector2d desired_zmp_xy{Eigen::Vector2d::Zero()};   ///< world, from the planner
  Eigen::Vector2d measured_zmp_xy{Eigen::Vector2d::Zero()};  ///< world, from ZmpEstimator
  bool measured_zmp_valid = false;
  Eigen::Vector2d desired_com_xy{Eigen::Vector2d::Zero()};
  Eigen::Vector2d measured_com_xy{Eigen::Vector2d::Zero()};
  bool measured_com_valid = false;
  bool enabled = true;
};

struct ZmpComOutput {
  Eigen::Vector2d com_offset_xy_m{Eigen::Vector2d::Zero()};      ///< eq. (15): added to the planned CoM
  Eigen::Vector2d velocity_xy_m_per_s{Eigen::Vector2d::Zero()};  ///< eq. (14): u this tick
  UpdateStatus status = UpdateStatus::kOk;
};

/// ZMP-CoM admittance, paper eqs. (13)-(15) after Choi 2007, per horizontal axis:
///   e_zmp = r_d - r_m,   e_com = x_d - x_m,   u = -kp*e_zmp + kc*e_com,
///   d(offset)/dt = u - kr*offset   (kr = 0 is the paper's pure integral),   x_mod = x_d + offset.
/// A measured ZMP ahead of plan (e_zmp < 0) moves the CoM forward. An invalid measurement contributes
/// e = 0 for its term; disabled, both errors are 0 and the offset decays with kr.
class ZmpComAdmittance : public ParameterisedLaw<ZmpComAdmittance, ZmpComParams> {
 public:
  explicit ZmpComAdmittance(const ZmpComParams& params = ZmpComParams{});

  ZmpComOutput update(const ZmpComInput& input, double dt_s);
  void reset();

 private:
  friend ParameterisedLaw;
  void apply_params();

  // Each integrates the velocity command u directly (integrator gain 1), with the leak kr.
  LeakyIntegrator offset_x_;
  LeakyIntegrator offset_y_;
};

}  // namespace walk_control
