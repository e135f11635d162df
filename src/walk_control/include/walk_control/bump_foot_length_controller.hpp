#pragma once

#include "walk_control/bump_geometry.hpp"
#include "walk_control/bump_sensor_layout.hpp"
#include "walk_control/foot.hpp"
#include "walk_control/leaky_integrator.hpp"
#include "walk_control/parameterised_law.hpp"

namespace walk_control {

/// Gains of the bump layer in SI. The paper's Table I values (kp 0.005, kr 1) act on the error in encoder
/// counts while du is in metres (the authors add du to the ankle height directly), so
///   kp_SI [m/s per m] = 0.005 [m/s per count] * 2800 [counts/m] = 14 /s;   kr is a rate, unchanged: 1 /s.
struct BumpFootLengthParams {
  static constexpr double kPaperKpPerCount = 0.005;
  static constexpr double kPaperKr = 1.0;

  double kp_per_s = kPaperKpPerCount * bump_layout::kCountsPerMetre;  // 14 /s
  double kr_per_s = kPaperKr;
  double max_lift_m = 0.04;   ///< clamp of du upward (obstacles up to 2.5 cm)
  double max_lower_m = 0.02;  ///< clamp of du downward (ground lower than planned)
  /// 1: the law acts in the whole swing, the rising half too (beyond the paper: a swing foot that sags
  /// below its plan under the stance hip's deflection, or meets ground closer than planned, is lifted
  /// before it scuffs); 0: the paper's descending swing only (the default; docs/decisions.md has both).
  double whole_swing = 0.0;
  /// How the process (walk_bump_layer) forms eq. (4)'s p_m, at most one of the two: level_height takes the
  /// sole's own tilt (IMU + encoders) out of each corner's distance (BumpGeometry::level_height_m);
  /// nearest_corner takes the nearest corner in travel instead of the mean. Both off: the paper's mean.
  bool level_height = false;
  bool nearest_corner = false;

  static const ParamTable<BumpFootLengthParams>& describe();
  ErrorMessage set_param(std::string_view name, double value) {
    return set_param_in(*this, describe(), name, value, Edit::kConfigure);
  }
  ErrorMessage validate() const { return validate_in(*this, describe()); }
};

struct BumpFootLengthInput {
  SupportState support_state;
  /// Commanded sole height above the planned ground (planned ankle height minus the sole depth, including the
  /// other layers' corrections but not this layer's du) [m].
  PerFoot<double> commanded_sole_height_m{};
  PerFoot<BumpEstimate> bump{};
  bool enabled = true;
};

struct BumpFootLengthOutput {
  PerFoot<double> du_m{};  ///< eq. (7): added to each ankle height; > 0 lifts the foot
  PerFoot<bool> active{};  ///< the error was used this tick (otherwise e = 0, decaying)
  UpdateStatus status = UpdateStatus::kOk;
};

/// Foot-length bump layer, paper eqs. (4)-(7) with the sign fix of design-brief §1:
///   e = p_mod - p_m   (commanded sole height above planned ground minus measured mean distance, eq. 4),
///   d(du)/dt = kp*e - kr*du,   p* = p_mod + du   (each foot its own p_mod, fixing the eq. 7 typo).
/// An obstacle closer than planned gives p_m < p_mod, e > 0, du > 0: the foot LIFTS. Because p_m is
/// measured from the moved foot, the loop closes: on an obstacle of height o, du -> kp/(kp + kr) * o with
/// time constant 1/(kp + kr) (67 ms at the defaults).
/// Acts only in single support, only on the swing foot while it descends (in the whole swing with
/// whole_swing 1), only while the measured mean distance is valid (a corner inside the 2 cm travel);
/// otherwise e = 0 and du decays with kr.
class BumpFootLengthController : public ParameterisedLaw<BumpFootLengthController, BumpFootLengthParams> {
 public:
  explicit BumpFootLengthController(const BumpFootLengthParams& params = BumpFootLengthParams{});

  BumpFootLengthOutput update(const BumpFootLengthInput& input, double dt_s);
  void reset();

 private:
  friend ParameterisedLaw;
  void apply_params();
  bool acts_on(Foot foot, const BumpFootLengthInput& input) const;

  PerFoot<LeakyIntegrator> integrators_;
};

}  // namespace walk_control
