#pragma once

#include <Eigen/Core>

#include "walk_kinematics/foot.hpp"

namespace walk_planner {

using walk_kinematics::Support;

/// Desired vertical foot forces [N] and the share of the left foot.
struct VerticalForces {
  double left_n = 0.0;
  double right_n = 0.0;
  double left_share = 0.0;  ///< alpha in [0, 1]
};

/// Desired vertical force split after Kajita et al. 2010 ("Biped walking stabilization based on
/// linear inverted pendulum tracking"): alpha = position of the planned ZMP along the line from the
/// right to the left ankle, alpha = ((p - r_R) . (r_L - r_R)) / |r_L - r_R|^2 clamped to [0, 1];
/// F_left = alpha m g, F_right = (1 - alpha) m g. In single support the stance foot takes all.
class ForceSplit {
 public:
  ForceSplit(double total_mass_kg, double gravity_mps2) : weight_n_(total_mass_kg * gravity_mps2) {}

  VerticalForces split(const Eigen::Vector2d& zmp_xy, const Eigen::Vector2d& left_ankle_xy,
                       const Eigen::Vector2d& right_ankle_xy, Support support) const;

  double weight_n() const { return weight_n_; }

 private:
  double weight_n_;
};

}  // namespace walk_planner
