#pragma once
// The measured divergent component of motion (DCM) xi = c + c' / omega, horizontal, in world, from the
// kinematic CoM estimate (walk_controllers::KinematicStateEstimator: encoders, IMU, the support foot
// anchored at its planned pose). The CoM velocity is the estimate's finite difference, low-passed with
// velocity_filter_s. The anchor moves when the support changes, so the estimate jumps then: the velocity
// restarts from the plan's instead of differentiating the jump. No I/O, no allocation.
#include <optional>

#include <Eigen/Core>

#include "walk_control/foot.hpp"

namespace walk_control {

inline constexpr double kGravityMps2 = 9.81;

class DcmObserver {
 public:
  explicit DcmObserver(double velocity_filter_s = 0.03) : velocity_filter_s_(velocity_filter_s) {}

  /// One tick: com_m the measured CoM (world xy), planned_velocity_mps the plan's CoM velocity (the
  /// restart value), omega_per_s = sqrt(g / CoM height). Returns the measured DCM (world xy) [m].
  Eigen::Vector2d update(const Eigen::Vector2d& com_m, Support support, const Eigen::Vector2d& planned_velocity_mps,
                         double omega_per_s, double dt_s);
  void reset() { last_.reset(); }

  Eigen::Vector2d com_velocity_mps() const { return velocity_mps_; }

 private:
  struct Sample {
    Eigen::Vector2d com_m;
    Support support;
  };
  double velocity_filter_s_;
  std::optional<Sample> last_;
  Eigen::Vector2d velocity_mps_ = Eigen::Vector2d::Zero();
};

}  // namespace walk_control
