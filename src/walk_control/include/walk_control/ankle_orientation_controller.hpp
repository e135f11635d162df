#pragma once

#include "walk_control/bump_geometry.hpp"
#include "walk_control/bump_sensor_layout.hpp"
#include "walk_control/foot.hpp"
#include "walk_control/leaky_integrator.hpp"

namespace walk_control {

/// Gains of the ankle orientation layer in SI. The paper's kp = 0.0158 (Table I) multiplies the count
/// combination of eq. (8): two corners minus the other two. For a sole-ground angle alpha (small) the
/// corners differ in distance by alpha * spacing, so the combination is
///   pitch: (front pair - rear pair) = 2 * alpha * 0.25 m * 2800 counts/m = 1400 counts/rad,
///   roll:  (left pair - right pair) = 2 * alpha * 0.15 m * 2800 counts/m =  840 counts/rad,
/// giving kp_pitch = 0.0158 * 1400 = 22.12 /s and kp_roll = 0.0158 * 840 = 13.272 /s; kr = 6 /s unchanged.
/// (The paper used one gain for both; in angle units the corner spacing makes them differ.)
struct AnkleOrientationParams {
  static constexpr double kPaperKpPerCount = 0.0158;
  static constexpr double kPaperKr = 6.0;
  static constexpr double kPitchCountsPerRad = 2.0 * bump_layout::kLengthX_m * bump_layout::kCountsPerMetre;
  static constexpr double kRollCountsPerRad = 2.0 * bump_layout::kWidthY_m * bump_layout::kCountsPerMetre;

  double kp_pitch_per_s = kPaperKpPerCount * kPitchCountsPerRad;  // 22.12
  double kp_roll_per_s = kPaperKpPerCount * kRollCountsPerRad;    // 13.272
  double kr_per_s = kPaperKr;
  double max_angle_rad = 0.25;  ///< clamp of |d_pitch| and |d_roll|

  static const ParamTable<AnkleOrientationParams>& describe();
  ErrorMessage set_param(std::string_view name, double value) {
    return set_param_in(*this, describe(), name, value, Edit::kConfigure);
  }
  ErrorMessage validate() const { return validate_in(*this, describe()); }
};

struct AnkleOrientationInput {
  PerFoot<BumpEstimate> bump{};
  bool enabled = true;
};

struct AnkleOrientationOutput {
  PerFoot<double> d_pitch_rad{};  ///< eq. (12): added to the planned ankle pitch
  PerFoot<double> d_roll_rad{};   ///< eq. (12): added to the planned ankle roll
  PerFoot<bool> active{};
  UpdateStatus status = UpdateStatus::kOk;
};

/// Ankle orientation layer, paper eqs. (8)-(12) with the fixes of design-brief §1:
///   e = alpha_m - alpha_d with alpha_d = 0 (sole parallel to the ground),
///   d(dtheta)/dt = kp*e - kr*dtheta,   theta_mod = theta_d + dtheta,
/// with alpha_m the plane-fit angles of BumpGeometry (sign conventions of docs/conventions.md), so ground
/// rising under the toe drives the pitch negative (toe up) and ground rising to the left drives the roll
/// positive. Acts on a foot whenever its plane estimate is valid (swing foot nearing the ground, or stance
/// foot on uneven ground); otherwise e = 0 and the correction decays with kr.
class AnkleOrientationController {
 public:
  explicit AnkleOrientationController(const AnkleOrientationParams& params = AnkleOrientationParams{});

  AnkleOrientationOutput update(const AnkleOrientationInput& input, double dt_s);
  void reset();

  ErrorMessage set_param(std::string_view name, double value);
  const AnkleOrientationParams& params() const { return params_; }

 private:
  void apply_params();

  AnkleOrientationParams params_;
  PerFoot<LeakyIntegrator> pitch_;
  PerFoot<LeakyIntegrator> roll_;
};

}  // namespace walk_control
