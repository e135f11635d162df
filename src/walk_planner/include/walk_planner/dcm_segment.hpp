#pragma once

#include <Eigen/Core>

#include "walk_planner/polynomial2d.hpp"

namespace walk_planner {

enum class SegmentKind { kStanding, kDoubleSupport, kSingleSupport };

/// What the robot does during a segment. step_index: the step whose swing this is (single support),
/// the step whose swing follows (double support, standing before the walk), or the number of steps
/// (final transfer and standing after the walk).
struct SegmentTag {
  SegmentKind kind = SegmentKind::kStanding;
  int step_index = 0;
};

/// Horizontal DCM / CoM / ZMP state at one instant, world frame [m, m/s, m/s^2].
struct DcmState {
  Eigen::Vector2d dcm_xy = Eigen::Vector2d::Zero();
  Eigen::Vector2d dcm_velocity_xy = Eigen::Vector2d::Zero();
  Eigen::Vector2d dcm_acceleration_xy = Eigen::Vector2d::Zero();
  Eigen::Vector2d zmp_xy = Eigen::Vector2d::Zero();
  Eigen::Vector2d com_xy = Eigen::Vector2d::Zero();
  Eigen::Vector2d com_velocity_xy = Eigen::Vector2d::Zero();
};

/// One piece of the horizontal pattern on [begin_s, end_s], tau = t - begin_s:
///   DCM  xi(tau) = P(tau) + E e^{omega tau}
///   CoM  x(tau)  = Q(tau) + E/2 e^{omega tau} + H e^{-omega tau},  Q = sum_k (-1/omega)^k P^(k)
///   ZMP  p(tau)  = xi - xi'/omega = P(tau) - P'(tau)/omega
/// The CoM expression is the exact solution of xdot = -omega (x - xi) (Englsberger 2015, eq. 4 with
/// the VRP as CMP), H chosen so the CoM is continuous with the previous segment. An exponential
/// single-support segment is P = r_vrp (constant), E = xi(0) - r_vrp; a double-support transition is
/// a polynomial P with E = 0; standing is P = const, E = 0.
struct DcmSegment {
  double begin_s = 0.0;
  double end_s = 0.0;
  SegmentTag tag;
  Polynomial2d dcm_polynomial;                                ///< P
  Polynomial2d com_polynomial;                                ///< Q
  Polynomial2d zmp_polynomial;                                ///< P - P'/omega
  Eigen::Vector2d dcm_exponential = Eigen::Vector2d::Zero();  ///< E
  Eigen::Vector2d com_decay = Eigen::Vector2d::Zero();        ///< H
};

/// Q = sum_k (-1/omega)^k P^(k): the polynomial CoM response to a polynomial DCM.
Polynomial2d com_particular_solution(const Polynomial2d& dcm, double omega);

/// Single support with a fixed VRP: xi(tau) = r + e^{omega tau} (xi_begin - r).
DcmSegment make_exponential_segment(double begin_s, double end_s, const Eigen::Vector2d& vrp_xy,
                                    const Eigen::Vector2d& dcm_begin_xy, const Eigen::Vector2d& com_begin_xy,
                                    double omega, SegmentTag tag);

/// Polynomial DCM (double support, standing); the CoM starts at com_begin_xy.
DcmSegment make_polynomial_segment(double begin_s, double end_s, const Polynomial2d& dcm,
                                   const Eigen::Vector2d& com_begin_xy, double omega, SegmentTag tag);

/// State at t_s (any t: the formulas extend past the segment's ends).
DcmState evaluate_segment(const DcmSegment& segment, double t_s, double omega);

}  // namespace walk_planner
