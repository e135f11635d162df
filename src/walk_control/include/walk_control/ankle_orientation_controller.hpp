#pragma once

#include <Eigen/Core>

#include "walk_control/bump_geometry.hpp"
#include "walk_control/bump_sensor_layout.hpp"
#include "walk_control/foot.hpp"
#include "walk_control/leaky_integrator.hpp"
#include "walk_control/parameterised_law.hpp"
#include "walk_control/sole_tilt.hpp"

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
  /// The conversions above, for the paper's (and the URDF's) corner spacing; the unit test checks them
  /// against the corners of the robot description.
  static constexpr double kPitchCountsPerRad = 1400.0;
  static constexpr double kRollCountsPerRad = 840.0;

  double kp_pitch_per_s = kPaperKpPerCount * kPitchCountsPerRad;  // 22.12
  double kp_roll_per_s = kPaperKpPerCount * kRollCountsPerRad;    // 13.272
  double kr_per_s = kPaperKr;
  double max_angle_rad = 0.25;  ///< clamp of |d_pitch| and |d_roll|
  /// Above this load (F/T Fz) a foot is in stance and follows the stance law below. 0 (the default) = the
  /// paper's law in every phase.
  double stance_above_n = 0.0;
  /// In the stance law a ground tilt below this counts as level, and larger ones are reduced by it. Without
  /// the legs' deflection in the kinematics (no stiffness given) the sole tilt carries the unseen stance hip
  /// roll (1.5-2 deg here), and following it shortened every step (feet 5 cm behind the plan after 10 steps).
  double stance_deadband_rad = 0.02;
  /// In double support (the other foot over stance_above_n too) the stance law acts only on a ground tilt
  /// beyond this: the landing on flat ground is left to the hold and the bump layer, a sole settling onto
  /// an obstacle is not [rad]. 0 = always; 0.4 (the clamp's range) = single support only.
  double stance_double_above_rad = 0.0;
  /// Above this load (F/T Fz) a sole that does not lie flat on the ground (a corner more than 2 mm up)
  /// keeps its correction, neither integrating nor leaking, when the stance law is off [N]. 0 = off.
  /// Why: a loaded sole straddling an obstacle reads a plane that is not there, and turning toward it
  /// turns the body (docs/decisions.md, "Which layer the courses need").
  double hold_above_n = 0.0;
  /// Balance law in stance (needs stance_above_n > 0, which says what "loaded" is; replaces the stance law
  /// above when > 0; not in the paper, see the class comment): ankle admittance toward the CoP that rights
  /// the body [rad/s per m of CoP error]. 0 = off.
  double balance_gain = 0.0;
  /// Desired CoP = this x the body's capture offset (com height x (tilt + tilt rate / omega)) [-].
  double balance_dcm_gain = 1.5;
  /// A CoP error below this is left alone [m] (the F/T CoP's noise and the sole's own rocking).
  double balance_deadband_m = 0.02;
  /// Landing settle (not in the paper, see the class comment): from touchdown until the landing foot
  /// carries settle_below_n, while the other foot carries the body, its ankle roll yields to its F/T centre
  /// of pressure at this rate [rad/s per m of CoP offset from the ankle beyond settle_deadband_m]. 0 = off.
  double settle_gain = 0.0;
  double settle_deadband_m = 0.03;
  double settle_below_n = 200.0;
  double settle_gap_m = 0.0;  ///< only while a bump corner is farther than this from the ground (0: always)
  /// Bound of the settle's roll rate: during an impact the F/T's centre of pressure swings off the sole (the
  /// foot's own inertia below the sensor), which is no pressure centre. 1.6 = the gain of 40 at the sole's
  /// edge, 7 cm, beyond the 3 cm deadband.
  double settle_max_rate_rad_s = 1.6;

  static const ParamTable<AnkleOrientationParams>& describe();
  ErrorMessage set_param(std::string_view name, double value) {
    return set_param_in(*this, describe(), name, value, Edit::kConfigure);
  }
  ErrorMessage validate() const { return validate_in(*this, describe()); }
};

struct AnkleOrientationInput {
  PerFoot<BumpEstimate> bump{};
  PerFoot<double> fz_n{};  ///< measured F/T normal force per foot
  /// Measured sole tilt in world (IMU and forward kinematics of the encoders), for the stance law.
  PerFoot<SoleTilt> sole_tilt{};
  bool sole_tilt_valid = false;
  /// For the balance law: F/T centre of pressure on each sole (ankle axes, x forward, y left) [m], the
  /// body's tilt (IMU; planned upright) and its rates [rad, rad/s], and the CoM height above the soles [m].
  PerFoot<Eigen::Vector2d> cop_in_ankle_m{};
  PerFoot<bool> cop_valid{};
  SoleTilt body_tilt{};
  double body_pitch_rate_rad_s = 0.0;
  double body_roll_rate_rad_s = 0.0;
  double com_height_m = 0.62;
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
/// positive. Acts on a foot whenever its plane estimate is valid; otherwise e = 0 and the correction
/// decays with kr.
///
/// Stance law (not in the paper; docs/decisions.md): once a foot carries more than stance_above_n, its sole
/// lies on the ground, the corners read alike and alpha_m says nothing more. What matters then is that
/// the commander, which places an upright pelvis over a foot it believes at theta_d + dtheta, believes the
/// truth: a foot on an 8 deg slope needs dtheta = 8 deg, or the whole body tilts by what is missing (the
/// paper's leak took it back to 0 in half a second on the rolled wedge, and a held integrator wound up to
/// 7 deg on flat ground while the body rolled). So in stance
///   e = ground tilt - dtheta,   ground tilt = measured sole tilt (IMU + kinematics) turned by alpha_m,
/// without the leak: dtheta converges to the ground under the foot, and back to 0 on flat ground. It needs
/// three corners in travel (a sole turning about an edge gives only a bound); otherwise, or without a
/// sole tilt, the stance foot keeps the paper's law. In double support it acts only on a ground tilt beyond
/// stance_double_above_rad: there the landing foot is left to the hold and the bump layer (acting on every
/// landing made the bump experiment's touchdowns harder, docs/decisions.md).
///
/// Balance law (balance_gain > 0; not in the paper: the capture-point form of Kajita et al. 2010's ankle
/// torque control). In stance the corners say no more than the F/T: a sole on a ridge reads like a slope
/// (the corners beyond the ridge hang free) and turning toward that "slope" levered the body over. So a
/// loaded foot stops integrating the corners and instead drives its CoP to where it rights the body:
///   cop_d = balance_dcm_gain * h * (tilt + tilt_rate / omega),   omega = sqrt(g / h),
/// (pitch forward -> cop_d forward; roll to the right -> cop_d to the right), by an ankle admittance
///   d(dpitch)/dt = +balance_gain * (cop_d.x - cop.x),   d(droll)/dt = -balance_gain * (cop_d.y - cop.y),
/// (toe down moves the CoP forward, left edge down moves it left), errors within balance_deadband_m
/// ignored. With cop_d at the ankle instead this is a pure yield, which leans the body (measured).
///
/// Landing settle (settle_gain > 0; not in the paper). A sole that lands across an edge, or on a slope the
/// corners could not measure before contact, settles about that edge under load, and a position-controlled
/// ankle carries the settling rotation to the body (docs/decisions.md, "How the default stack falls"). While
/// the other foot still carries the body, the landing foot's roll can turn without it: from touchdown (the
/// foot's Fz over kContact_n after it was in the air) until its load passes settle_below_n, and only while
/// the other foot is loaded (over stance_above_n), d(droll)/dt = settle_gain * (cop.y beyond the deadband),
/// which turns the loaded edge up until the sole rests around its ankle. The correction it reaches is then
/// the hold's and the stance law's, as any other.
class AnkleOrientationController : public ParameterisedLaw<AnkleOrientationController, AnkleOrientationParams> {
 public:
  explicit AnkleOrientationController(const AnkleOrientationParams& params = AnkleOrientationParams{});

  AnkleOrientationOutput update(const AnkleOrientationInput& input, double dt_s);
  void reset();

 private:
  friend ParameterisedLaw;
  void apply_params();
  Eigen::Vector2d righting_cop(const AnkleOrientationInput& input) const;
  /// One step of the balance law for a loaded foot whose CoP is `cop`.
  void balance(std::size_t foot, const Eigen::Vector2d& cop, const Eigen::Vector2d& cop_d, double dt_s,
               AnkleOrientationOutput& out);

  /// Whether the landing settle acts on `foot` this tick; tracks touchdown (landing_).
  bool settling(std::size_t foot, const AnkleOrientationInput& input);

  PerFoot<LeakyIntegrator> pitch_;
  PerFoot<LeakyIntegrator> roll_;
  PerFoot<bool> landing_{};  ///< in the air since it last carried settle_below_n
};

}  // namespace walk_control
