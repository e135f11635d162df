#pragma once

#include "walk_control/foot.hpp"
#include "walk_control/leaky_integrator.hpp"
#include "walk_control/param_table.hpp"
#include "walk_control/parameterised_law.hpp"

namespace walk_control {

/// Gains of the force layer. Defaults = the paper's Table I (these already act on newtons and metres).
struct FootForceParams {
  double kp_m_per_s_per_n = 0.00005;
  double kr_per_s = 1.0;
  double max_dz_m = 0.04;  ///< clamp of dz (so each ankle moves at most max_dz/2)
  /// The process's input screening (walk_force_layer), not the law's: a Fz spike is held at the last
  /// accepted value. Off: spikes are reported but passed (docs/decisions.md, "Sensor faults").
  bool hold_ft_spikes = false;

  static const ParamTable<FootForceParams>& describe();
  ErrorMessage set_param(std::string_view name, double value) {
    return set_param_in(*this, describe(), name, value, Edit::kConfigure);
  }
  ErrorMessage validate() const { return validate_in(*this, describe()); }
};

struct FootForceInput {
  PerFoot<double> desired_fz_n{};   ///< from the planned ZMP (desired_vertical_forces)
  PerFoot<double> measured_fz_n{};  ///< ankle F/T, Fz > 0 when loaded
  bool enabled = true;
};

struct FootForceOutput {
  double dz_m = 0.0;
  /// Eq. (3): added to each planned ankle height: -0.5 dz on the left, +0.5 dz on the right.
  PerFoot<double> ankle_dz_m{};
  UpdateStatus status = UpdateStatus::kOk;
};

/// Foot-length force layer, paper eqs. (1)-(3) after Kajita 2010:
///   e = (Fd_L - Fd_R) - (Fm_L - Fm_R),   d(dz)/dt = kp*e - kr*dz,
///   z_L += -0.5 dz,   z_R += +0.5 dz.
/// A right foot heavier than desired gives e > 0, dz grows, the right ankle rises and sheds load.
/// Disabled: keeps integrating with e = 0 so dz decays as exp(-kr t) (no jump).
class FootForceController : public ParameterisedLaw<FootForceController, FootForceParams> {
 public:
  /// Throws std::invalid_argument if params are out of their declared ranges.
  explicit FootForceController(const FootForceParams& params = FootForceParams{});

  FootForceOutput update(const FootForceInput& input, double dt_s);
  void reset() { integrator_.reset(); }

 private:
  friend ParameterisedLaw;
  void apply_params();

  LeakyIntegrator integrator_;
};

}  // namespace walk_control
