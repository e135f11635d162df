#pragma once
// Foothold keeping: the feet land where the plan put them in the world, not where the last landing's
// error carries them. The commander places every target relative to the supporting foot as if it stood on
// its target; a foot that lands e off therefore carries the body and every later foothold by e (with the
// bump layer on, each step lands 2.5-3 mm long and the errors add up to 2.3-3 cm over ten steps;
// docs/decisions.md "Foothold keeping"). In double support, the measured vector between the loaded feet
// (the deflection-aware kinematics: KinematicStateEstimator with the identified joint stiffness, never
// ground truth) minus the commanded one is the new foot's landing error: the median over the loaded ticks,
// as at the impact and at the rear foot's toe-off the quasi-static deflection estimate is off by 3-8 mm
// and in between within 0.5 mm. Summed over the steps it is how far the real world has moved from the
// commander's (the drift d, world xy); the swing foot is commanded at plan - d, and so are the CoM and the
// ZMP references (through a low-pass: d steps at each landing).
// Along the walking direction in full; across it by lateral_gain (0 by default): the lateral landing
// errors do not add up (the left foot lands about 2 cm inward, the right one's error has the other sign),
// and a swing foot moved outward under the rolled pelvis meets the ground later and harder, which undoes
// the bump layer's soft touchdowns. The swing foot leaves its lift-off offset over the first ramp_fraction
// of the swing and freezes when it carries load; a landed foot keeps its offset through its stance.
// Disabled, offsets and drift fade with decay_time_s. Not in the paper. No I/O, no allocation.
#include <array>

#include <Eigen/Core>

#include "walk_control/foot.hpp"
#include "walk_control/parameterised_law.hpp"
#include "walk_control/swing_foot_offsets.hpp"
#include "walk_control/touchdown_hold.hpp"

namespace walk_control {

struct FootholdKeeperParams {
  double gain = 1.0;              ///< share of the drift taken out; 0 = off, 1 = all
  double lateral_gain = 0.0;      ///< of that, the share across the walking direction
  double max_offset_m = 0.05;     ///< per axis, on each foot's offset and on the drift
  double ramp_fraction = 0.5;     ///< of the swing, over which the foot leaves its lift-off offset
  double loaded_above_n = 100.0;  ///< a foot with more F/T normal force carries load
  double decay_time_s = 0.3;      ///< disabled: offsets and drift fade with this time constant
  double reference_time_s = 0.1;  ///< low-pass on the CoM and ZMP references' shift

  static const ParamTable<FootholdKeeperParams>& describe();
  ErrorMessage validate() const { return validate_in(*this, describe()); }
};

struct FootholdKeeperInput {
  PlannedContact plan{};
  PerFoot<double> force_z_n{};                     ///< each ankle F/T's normal force (NaN: unknown)
  PerFoot<Eigen::Vector2d> measured_ankle_xy_m{};  ///< deflection-aware kinematics, anchored at the target
  PerFoot<Eigen::Vector2d> target_ankle_xy_m{};    ///< what the commander is asked to hold (world)
  double heading_rad = 0.0;                        ///< the plan's walking direction (world yaw)
  bool enabled = true;
};

class FootholdKeeper : public ParameterisedLaw<FootholdKeeper, FootholdKeeperParams> {
 public:
  explicit FootholdKeeper(const FootholdKeeperParams& params = FootholdKeeperParams{});

  /// One tick: each foot's foothold offset (world xy) [m].
  const PerFoot<Eigen::Vector2d>& update(const FootholdKeeperInput& input, double dt_s);
  void reset();
  const PerFoot<Eigen::Vector2d>& offset_m() const { return offsets_.offset_m(); }
  /// The real world's shift from the commander's, as measured (world xy) [m].
  const Eigen::Vector2d& drift_m() const { return drift_m_; }
  /// What the CoM and ZMP references move by: -gain x the drift, low-passed over reference_time_s (the
  /// drift steps at each landing) (world xy) [m].
  const Eigen::Vector2d& reference_shift_m() const { return reference_shift_m_; }

 private:
  friend ParameterisedLaw;
  void apply_params() {}
  void measure_landing(const FootholdKeeperInput& input);
  Eigen::Vector2d median_landing_error();
  void place_swing_foot(const FootholdKeeperInput& input, std::size_t swing);
  Eigen::Vector2d clamped(const Eigen::Vector2d& v) const;
  /// -gain x the correction, its lateral part (in the heading frame) scaled by lateral_gain.
  Eigen::Vector2d against(const Eigen::Vector2d& correction_m, double heading_rad) const;

  SwingFootOffsets offsets_;
  Eigen::Vector2d drift_m_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d reference_shift_m_ = Eigen::Vector2d::Zero();
  static constexpr std::size_t kMaxLandingSamples = 256;  ///< 0.26 s of double support at 1 kHz
  std::array<Eigen::Vector2d, kMaxLandingSamples> landing_error_m_{};
  std::size_t landing_samples_ = 0;
  int last_stance_ = -1;  ///< the foot of the last single support; -1 before the first
};

}  // namespace walk_control
