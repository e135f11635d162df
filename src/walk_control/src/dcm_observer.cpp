#include "walk_control/dcm_observer.hpp"

namespace walk_control {

Eigen::Vector2d DcmObserver::update(const DcmObserverInput& input, double dt_s) {
  const double omega2 = input.omega_per_s * input.omega_per_s;
  if (!support_) {
    com_m_ = input.com_m;
    velocity_mps_ = input.planned_velocity_mps;
  } else if (*support_ != input.support) {
    com_m_ = input.com_m;  // the anchor moved: a new frame for the position, the same body velocity
  } else if (dt_s > 0.0 && input.com_m.allFinite() && input.zmp_m.allFinite()) {
    const Eigen::Vector2d acceleration = omega2 * (com_m_ - input.zmp_m);
    com_m_ += velocity_mps_ * dt_s + 0.5 * acceleration * dt_s * dt_s;
    velocity_mps_ += acceleration * dt_s;
    const Eigen::Vector2d innovation = input.com_m - com_m_;
    com_m_ += 2.0 * input.observer_rate_per_s * dt_s * innovation;
    velocity_mps_ += (input.observer_rate_per_s * input.observer_rate_per_s + omega2) * dt_s * innovation;
  }
  support_ = input.support;
  return com_m_ + velocity_mps_ / input.omega_per_s;
}

}  // namespace walk_control
