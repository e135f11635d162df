#pragma once

#include <Eigen/Core>

#include "walk_planner/polynomial2d.hpp"

namespace walk_planner {

/// DCM position, velocity and acceleration at one end of a transition [m, m/s, m/s^2].
struct DcmBoundary {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();
};

/// DCM on an exponential segment with VRP r: xi' = omega (xi - r), xi'' = omega^2 (xi - r).
DcmBoundary exponential_boundary(const Eigen::Vector2d& dcm_xy, const Eigen::Vector2d& vrp_xy, double omega);

/// Quintic DCM transition over [0, duration_s] matching position, velocity and acceleration at
/// both ends: Englsberger et al. 2015, sec. IV-B "continuous double support" (their 'heel-to-toe'
/// polynomial). Matching position and velocity keeps the ZMP p = xi - xi'/omega, and with it the CoM
/// acceleration omega^2 (x - p), continuous; matching the acceleration also keeps the ZMP rate
/// continuous (no kink in the ZMP, no step in the CoM jerk).
Polynomial2d plan_dcm_transition(const DcmBoundary& begin, const DcmBoundary& end, double duration_s);

/// Degree-6 final transition: from `begin` to rest at rest_xy (zero DCM velocity and acceleration)
/// with one more condition, that the CoM (starting at com_begin_xy, xdot = -omega (x - xi)) also
/// reaches rest_xy at the end. Then DCM = CoM = rest_xy and both are at rest: the walk ends still.
Polynomial2d plan_dcm_stop(const DcmBoundary& begin, const Eigen::Vector2d& com_begin_xy,
                           const Eigen::Vector2d& rest_xy, double duration_s, double omega);

}  // namespace walk_planner
