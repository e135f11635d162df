#pragma once
// Step adjustment: the swing foot lands where the body is going. In single support the DCM obeys
// xi' = omega (xi - p), with p the ZMP in the stance sole: an error of the measured DCM against the plan's
// grows by e^(omega t) until the next foot takes the support, and the ZMP can move only within the sole.
// A foot placed by the error at touchdown stops that growth (the error relative to the new support is
// then zero; Englsberger et al. 2015, Khadiv et al. 2016). So the swing foot's planned foothold is moved
// by gain x the DCM error (beyond a deadband, which keeps level walking on its plan), in the foot's
// heading frame and within the leg's reach (the inward bound keeps the feet apart), ramped in over the
// first ramp_fraction of the swing and following the error after that. A landed foot keeps its offset
// through its stance and starts its next swing from it. Disabled, both offsets decay with decay_time_s.
// Not in the paper. No I/O, no allocation.
#include <Eigen/Core>

#include "walk_control/foot.hpp"
#include "walk_control/parameterised_law.hpp"
#include "walk_control/swing_foot_offsets.hpp"
#include "walk_control/touchdown_hold.hpp"

namespace walk_control {

struct StepAdjusterParams {
  double gain = 0.0;            ///< foothold offset per metre of DCM error beyond the deadband; 0 = off
  double deadband_m = 0.03;     ///< per axis of the foot's frame: smaller errors move nothing
  double max_forward_m = 0.05;  ///< offset bounds in the swing foot's heading frame
  double max_backward_m = 0.05;
  double max_outward_m = 0.04;        ///< away from the stance foot
  double max_inward_m = 0.015;        ///< toward the stance foot (the soles are 4.5 cm apart)
  double ramp_fraction = 0.5;         ///< of the swing, over which the foot leaves its lift-off offset
  double decay_time_s = 0.3;          ///< disabled: the offsets fade with this time constant
  double observer_rate_per_s = 10.0;  ///< the DCM observer's error poles (walk_control::DcmObserver)

  static const ParamTable<StepAdjusterParams>& describe();
  ErrorMessage validate() const { return validate_in(*this, describe()); }
};

struct StepAdjusterInput {
  PlannedContact plan{};
  PerFoot<double> planned_yaw_rad{};                     ///< each foot's planned heading (world)
  Eigen::Vector2d dcm_error_m{Eigen::Vector2d::Zero()};  ///< measured minus planned DCM (world xy)
  bool enabled = true;
};

class StepAdjuster : public ParameterisedLaw<StepAdjuster, StepAdjusterParams> {
 public:
  explicit StepAdjuster(const StepAdjusterParams& params = StepAdjusterParams{});

  /// One tick: each foot's foothold offset (world xy) [m].
  const PerFoot<Eigen::Vector2d>& update(const StepAdjusterInput& input, double dt_s);
  void reset();
  const PerFoot<Eigen::Vector2d>& offset_m() const { return offsets_.offset_m(); }

 private:
  friend ParameterisedLaw;
  void apply_params() {}
  /// The offset the error asks of `swing`, whose heading is yaw_rad (world xy) [m].
  Eigen::Vector2d wanted(std::size_t swing, double yaw_rad, const Eigen::Vector2d& dcm_error_m) const;

  SwingFootOffsets offsets_;
};

}  // namespace walk_control
