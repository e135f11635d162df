#pragma once
// The measured divergent component of motion (DCM) xi = c + c' / omega, horizontal, in world. The CoM and
// its velocity are a LIPM state observer's (Luenberger, per axis):
//   predicted:  c'' = omega^2 (c - p),  p the ZMP measured by the F/T sensors (the plan's when unloaded),
//   corrected:  c  += l1 dt (c_m - c),   c' += l2 dt (c_m - c),
// with c_m the kinematic CoM (walk_controllers::KinematicStateEstimator: encoders, IMU, the support foot
// anchored where it stands by the plan). The gains put both error poles at -observer_rate:
// l1 = 2 a, l2 = a^2 + omega^2. The velocity comes from the model and the F/T, not from differentiating
// the kinematic CoM, whose IMU and encoder noise made a finite difference swing by +-4 cm of DCM within
// 0.1 s (docs/decisions.md, "Step adjustment"). When the support changes the anchor moves and the kinematic
// CoM jumps: the position restarts from the measurement, the velocity is kept. No I/O, no allocation.
#include <optional>

#include <Eigen/Core>

#include "walk_control/foot.hpp"

namespace walk_control {

inline constexpr double kGravityMps2 = 9.81;

struct DcmObserverInput {
  Eigen::Vector2d com_m{Eigen::Vector2d::Zero()};                 ///< kinematic CoM (world xy)
  Support support = Support::kDouble;                             ///< the estimator's anchor
  Eigen::Vector2d zmp_m{Eigen::Vector2d::Zero()};                 ///< measured (or planned) ZMP (world xy)
  Eigen::Vector2d planned_velocity_mps{Eigen::Vector2d::Zero()};  ///< the first sample's velocity
  double omega_per_s = 3.8;                                       ///< sqrt(g / CoM height)
  double observer_rate_per_s = 10.0;                              ///< the error poles, at -this
};

class DcmObserver {
 public:
  /// One tick: the observed DCM (world xy) [m].
  Eigen::Vector2d update(const DcmObserverInput& input, double dt_s);
  void reset() { support_.reset(); }

  Eigen::Vector2d com_m() const { return com_m_; }
  Eigen::Vector2d com_velocity_mps() const { return velocity_mps_; }

 private:
  std::optional<Support> support_;
  Eigen::Vector2d com_m_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_mps_ = Eigen::Vector2d::Zero();
};

}  // namespace walk_control
