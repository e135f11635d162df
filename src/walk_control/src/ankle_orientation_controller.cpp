#include "walk_control/ankle_orientation_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace walk_control {
namespace {

constexpr double kKpMax = 100.0;
constexpr double kKrMax = 50.0;
/// A bound plane (two corners in travel) guides a sole coming down; a loaded sole with two corners in
/// travel pivots on an edge, and turning it toward the bound would turn it further [N].
constexpr double kBoundOnlyBelow_n = 100.0;
/// A foot under this F/T load is in the air (the swing leg's own inertia reads 20-26 N); over it, in contact [N].
constexpr double kContact_n = 30.0;

double without_deadband(double value, double deadband) {
  return std::copysign(std::max(0.0, std::abs(value) - deadband), value);
}

/// Every corner within 2 mm of the ground (above the sensor's noise): the sole lies flat on it.
bool lies_flat(const BumpEstimate& bump) {
  constexpr double kFlat_m = 0.002;
  return bump.corners_in_travel == 4 &&
         *std::max_element(bump.corner_distance_m.begin(), bump.corner_distance_m.end()) < kFlat_m;
}

/// Integrates a rate straight into the correction (no gain, no leak), within its clamp.
void integrate(LeakyIntegrator& correction, double rate, double dt_s) {
  correction.reset(correction.output() + rate * dt_s);
}

}  // namespace

const ParamTable<AnkleOrientationParams>& AnkleOrientationParams::describe() {
  static const ParamTable<AnkleOrientationParams> table{
      {"kp_pitch", "1/s", &AnkleOrientationParams::kp_pitch_per_s, 0.0, kKpMax, true,
       "pitch-angle gain; paper 0.0158 per count x 1400 counts/rad"},
      {"kp_roll", "1/s", &AnkleOrientationParams::kp_roll_per_s, 0.0, kKpMax, true,
       "roll-angle gain; paper 0.0158 per count x 840 counts/rad"},
      {"kr", "1/s", &AnkleOrientationParams::kr_per_s, 0.0, kKrMax, true, "return-to-neutral rate (paper: 6)"},
      {"max_angle", "rad", &AnkleOrientationParams::max_angle_rad, 0.0, 0.4, false, "clamp of each angle correction"},
      {"stance_above", "N", &AnkleOrientationParams::stance_above_n, 0.0, 5000.0, true,
       "above this load a foot follows the ground's measured tilt (0: the paper's law always)"},
      {"stance_deadband", "rad", &AnkleOrientationParams::stance_deadband_rad, 0.0, 0.1, true,
       "stance law: a ground tilt below this is level, larger ones are reduced by it"},
      {"stance_double_above", "rad", &AnkleOrientationParams::stance_double_above_rad, 0.0, 0.4, true,
       "in double support the stance law only for a ground tilt beyond this (0.4: single support only)"},
      {"hold_above", "N", &AnkleOrientationParams::hold_above_n, 0.0, 5000.0, true,
       "above this load a sole that does not lie flat keeps its correction (0: off)"},
      {"balance_gain", "rad/(s m)", &AnkleOrientationParams::balance_gain, 0.0, 200.0, true,
       "balance law: stance ankle admittance toward the righting CoP (0: off)"},
      {"balance_dcm_gain", "1", &AnkleOrientationParams::balance_dcm_gain, 0.0, 5.0, true,
       "balance law: desired CoP over the body's capture offset"},
      {"balance_deadband", "m", &AnkleOrientationParams::balance_deadband_m, 0.0, 0.1, true,
       "balance law: CoP errors below this are left alone"},
      {"settle_gain", "rad/(s m)", &AnkleOrientationParams::settle_gain, 0.0, 200.0, true,
       "landing settle: a landing foot's roll yields to its CoP at this rate per metre (0: off)"},
      {"settle_deadband", "m", &AnkleOrientationParams::settle_deadband_m, 0.0, 0.085, true,
       "landing settle: a CoP this close to the ankle's line is left alone"},
      {"settle_below", "N", &AnkleOrientationParams::settle_below_n, 0.0, 5000.0, true,
       "landing settle: acts from touchdown until the landing foot carries this"},
      {"settle_gap", "m", &AnkleOrientationParams::settle_gap_m, 0.0, 0.02, true,
       "landing settle: only while a corner is farther than this from the ground"},
      {"settle_max_rate", "rad/s", &AnkleOrientationParams::settle_max_rate_rad_s, 0.0, 20.0, true,
       "landing settle: bound of its roll rate (an impact swings the F/T's CoP off the sole)"},
  };
  return table;
}

AnkleOrientationController::AnkleOrientationController(const AnkleOrientationParams& params)
    : ParameterisedLaw(params, "ankle orientation controller") {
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

Eigen::Vector2d AnkleOrientationController::righting_cop(const AnkleOrientationInput& input) const {
  constexpr double kGravity_mps2 = 9.81;
  const double h = input.com_height_m;
  if (!(h > 0.0)) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  const double omega = std::sqrt(kGravity_mps2 / h);
  const double pitch = input.body_tilt.pitch_rad + input.body_pitch_rate_rad_s / omega;
  const double roll = input.body_tilt.roll_rad + input.body_roll_rate_rad_s / omega;
  // Pitching forward moves the CoM forward; rolling (left side up) moves it to the right (-y).
  return params_.balance_dcm_gain * h * Eigen::Vector2d(pitch, -roll);
}

void AnkleOrientationController::balance(std::size_t foot, const Eigen::Vector2d& cop, const Eigen::Vector2d& cop_d,
                                         double dt_s, AnkleOrientationOutput& out) {
  if (!(dt_s > 0.0 && std::isfinite(dt_s))) {
    out.status = UpdateStatus::kRejectedTimeStep;
  } else if (!cop.allFinite() || !cop_d.allFinite()) {
    out.status = UpdateStatus::kRejectedInput;
  } else {
    // Toe down moves the CoP forward; left edge down (roll -) moves it left.
    const Eigen::Vector2d error = cop_d - cop;
    integrate(pitch_[foot], params_.balance_gain * without_deadband(error.x(), params_.balance_deadband_m), dt_s);
    integrate(roll_[foot], -params_.balance_gain * without_deadband(error.y(), params_.balance_deadband_m), dt_s);
    out.active[foot] = true;
  }
  out.d_pitch_rad[foot] = pitch_[foot].output();
  out.d_roll_rad[foot] = roll_[foot].output();
}

void AnkleOrientationController::reset() {
  for (std::size_t i = 0; i < kFootCount; ++i) {
    pitch_[i].reset();
    roll_[i].reset();
    landing_[i] = false;
  }
}

bool AnkleOrientationController::settling(std::size_t foot, const AnkleOrientationInput& input) {
  const double fz = input.fz_n[foot];
  if (fz < kContact_n) landing_[foot] = true;
  if (fz > params_.settle_below_n) landing_[foot] = false;
  const bool other_carries = input.fz_n[1 - foot] > std::max(params_.stance_above_n, kContact_n);
  // Only a sole the ground holds off somewhere (a corner over settle_gap_m from it: an edge, a slope the
  // corners saw late); one on flat ground lands within a degree of flat, and turning it slaps its edge down.
  // An excluded corner reads the full travel: it is no evidence of a gap.
  const BumpEstimate& bump = input.bump[foot];
  bool held_off = params_.settle_gap_m <= 0.0;
  for (std::size_t c = 0; c < bump_layout::kCornerCount; ++c) {
    held_off = held_off || (bump.corner_usable[c] && bump.corner_distance_m[c] > params_.settle_gap_m);
  }
  return params_.settle_gain > 0.0 && input.enabled && landing_[foot] && fz >= kContact_n && other_carries &&
         held_off && input.cop_valid[foot] && std::isfinite(input.cop_in_ankle_m[foot].y());
}

AnkleOrientationOutput AnkleOrientationController::update(const AnkleOrientationInput& input, double dt_s) {
  constexpr double kDesiredAngle_rad = 0.0;  // alpha_d: sole parallel to the ground
  AnkleOrientationOutput out;
  out.status = input.enabled ? UpdateStatus::kOk : UpdateStatus::kDisabled;
  const Eigen::Vector2d cop_d = params_.balance_gain > 0.0 ? righting_cop(input) : Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < kFootCount; ++i) {
    const bool settle = settling(i, input);  // first: it tracks the touchdowns on every tick
    const bool loaded = params_.stance_above_n > 0.0 && input.fz_n[i] > params_.stance_above_n;
    const bool double_support = input.fz_n[1 - i] > params_.stance_above_n;
    const bool single_stance = loaded && !double_support;
    if (input.enabled && loaded && params_.balance_gain > 0.0 && input.cop_valid[i]) {
      balance(i, input.cop_in_ankle_m[i], cop_d, dt_s, out);
      continue;
    }
    const BumpEstimate& bump = input.bump[i];
    // Only a plane within the travel everywhere is the ground; a sole turning about an edge (a corner
    // out of travel) gives only a bound, and following it would turn the foot further.
    const bool plane_exact = bump.plane_valid && bump.corners_in_travel >= 3;
    SoleTilt ground{};
    bool stance = loaded && plane_exact && input.sole_tilt_valid;
    if (stance) {
      ground = ground_under(input.sole_tilt[i], {bump.pitch_rad, bump.roll_rad});
      const double tilt = std::max(std::abs(ground.pitch_rad), std::abs(ground.roll_rad));
      stance = !double_support || tilt > params_.stance_double_above_rad;
    }
    double pitch_error = 0.0;
    double roll_error = 0.0;
    auto leak = LeakyIntegrator::Leak::kOn;
    // A loaded sole in single support is the stance law's; without a sole tilt (an IMU that drifts) it
    // keeps the hold, as with the stance law off.
    const bool hold = params_.hold_above_n > 0.0 && input.fz_n[i] > params_.hold_above_n && !lies_flat(bump) &&
                      !(single_stance && input.sole_tilt_valid) && !stance;
    if (input.enabled && hold) {
      leak = LeakyIntegrator::Leak::kHold;
      out.active[i] = true;
    } else if (input.enabled && bump.plane_valid && !(bump.plane_is_bound && input.fz_n[i] > kBoundOnlyBelow_n)) {
      pitch_error = bump.pitch_rad - kDesiredAngle_rad;
      roll_error = bump.roll_rad - kDesiredAngle_rad;
      if (stance) {
        pitch_error = without_deadband(ground.pitch_rad, params_.stance_deadband_rad) - pitch_[i].output();
        roll_error = without_deadband(ground.roll_rad, params_.stance_deadband_rad) - roll_[i].output();
        leak = LeakyIntegrator::Leak::kHold;
      }
      if (std::isfinite(pitch_error) && std::isfinite(roll_error)) {
        out.active[i] = true;
      } else {
        pitch_error = roll_error = 0.0;
        leak = LeakyIntegrator::Leak::kOn;
        out.status = UpdateStatus::kRejectedInput;
      }
    }
    bool stepped = pitch_[i].step(pitch_error, dt_s, leak) == LeakyIntegrator::StepStatus::kOk;
    if (settle && stepped) {
      // The loaded edge up: a CoP to the left (+y) turns the left edge up (roll +).
      const double rate =
          params_.settle_gain * without_deadband(input.cop_in_ankle_m[i].y(), params_.settle_deadband_m);
      integrate(roll_[i], std::clamp(rate, -params_.settle_max_rate_rad_s, params_.settle_max_rate_rad_s), dt_s);
      out.active[i] = true;
    } else {
      stepped = stepped && roll_[i].step(roll_error, dt_s, leak) == LeakyIntegrator::StepStatus::kOk;
    }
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
