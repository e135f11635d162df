#pragma once

#include <algorithm>

namespace walk_planner {

/// CoM height over time: a minimum-jerk blend from the initial height at t = 0 to the walking height
/// at t = duration (zero velocity and acceleration at both ends), then constant. The horizontal DCM
/// plan assumes the constant walking height, so walking starts only after the lowering.
class ComHeightProfile {
 public:
  ComHeightProfile(double initial_height_m, double final_height_m, double duration_s)
      : initial_m_(initial_height_m), final_m_(final_height_m), duration_s_(duration_s) {}

  double height_m(double t_s) const {
    const double u = progress(t_s);
    return initial_m_ + (final_m_ - initial_m_) * u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
  }
  double vertical_velocity_mps(double t_s) const {
    const double u = progress(t_s);
    return (final_m_ - initial_m_) * 30.0 * u * u * (1.0 - u) * (1.0 - u) / duration_s_;
  }
  double duration_s() const { return duration_s_; }

 private:
  double progress(double t_s) const { return std::clamp(t_s / duration_s_, 0.0, 1.0); }

  double initial_m_;
  double final_m_;
  double duration_s_;
};

}  // namespace walk_planner
