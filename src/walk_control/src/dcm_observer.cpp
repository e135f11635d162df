#include "walk_control/dcm_observer.hpp"

#include <algorithm>
#include <cmath>

namespace walk_control {

Eigen::Vector2d DcmObserver::update(const Eigen::Vector2d& com_m, Support support,
                                    const Eigen::Vector2d& planned_velocity_mps, double omega_per_s, double dt_s) {
  if (!last_ || last_->support != support || !(dt_s > 0.0)) {
    velocity_mps_ = planned_velocity_mps;
  } else {
    const Eigen::Vector2d raw = (com_m - last_->com_m) / dt_s;
    const double alpha = std::clamp(dt_s / (velocity_filter_s_ + dt_s), 0.0, 1.0);
    velocity_mps_ += alpha * (raw - velocity_mps_);
  }
  last_ = Sample{com_m, support};
  return com_m + velocity_mps_ / omega_per_s;
}

}  // namespace walk_control
