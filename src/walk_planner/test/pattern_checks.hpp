#pragma once
// Shared checks of a walking pattern, used by the pattern and command tests.

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "walk_planner/walking_pattern.hpp"

namespace walk_planner::test {

/// Sole outline around the ankle (design brief, sec. 2): 0.16 m front, 0.09 m behind, +-0.085 m.
constexpr double kSoleFront_m = 0.16;
constexpr double kSoleBack_m = 0.09;
constexpr double kSoleHalfWidth_m = 0.085;

inline bool inside_sole(const Eigen::Vector2d& point_xy, const Eigen::Vector2d& ankle_xy, double margin_m = 1e-9) {
  const Eigen::Vector2d d = point_xy - ankle_xy;
  return d.x() <= kSoleFront_m + margin_m && d.x() >= -kSoleBack_m - margin_m &&
         std::abs(d.y()) <= kSoleHalfWidth_m + margin_m;
}

/// Inside the axis-aligned bounding box of both soles (feet have yaw 0).
inline bool inside_both_soles_box(const Eigen::Vector2d& point_xy, const Eigen::Vector2d& left_xy,
                                  const Eigen::Vector2d& right_xy) {
  const double x_min = std::min(left_xy.x(), right_xy.x()) - kSoleBack_m;
  const double x_max = std::max(left_xy.x(), right_xy.x()) + kSoleFront_m;
  const double y_min = std::min(left_xy.y(), right_xy.y()) - kSoleHalfWidth_m;
  const double y_max = std::max(left_xy.y(), right_xy.y()) + kSoleHalfWidth_m;
  return point_xy.x() >= x_min && point_xy.x() <= x_max && point_xy.y() >= y_min && point_xy.y() <= y_max;
}

/// Every time at which the pattern switches phase: DCM segment starts and the end of the lowering.
inline std::vector<double> phase_boundaries(const WalkingPattern& pattern) {
  std::vector<double> times{pattern.config().com_lowering_s};
  for (const DcmSegment& segment : pattern.dcm_planner().segments()) {
    if (segment.begin_s > 0.0) {
      times.push_back(segment.begin_s);
    }
  }
  return times;
}

using Probe = std::function<Eigen::VectorXd(const GaitSample&)>;

/// Largest |probe(t + h) - probe(t - h)| over the phase boundaries.
inline double max_jump_at_boundaries(const WalkingPattern& pattern, const Probe& probe, double half_gap_s = 1e-6) {
  double worst = 0.0;
  for (const double t : phase_boundaries(pattern)) {
    const Eigen::VectorXd before = probe(pattern.sample(t - half_gap_s));
    const Eigen::VectorXd after = probe(pattern.sample(t + half_gap_s));
    worst = std::max(worst, (after - before).cwiseAbs().maxCoeff());
  }
  return worst;
}

inline Eigen::VectorXd zmp_of(const GaitSample& s) { return s.zmp_xy; }
inline Eigen::VectorXd com_of(const GaitSample& s) { return s.com_position; }
inline Eigen::VectorXd com_velocity_of(const GaitSample& s) { return s.com_velocity; }
inline Eigen::VectorXd dcm_of(const GaitSample& s) { return s.dcm_xy; }
inline Eigen::VectorXd ankles_of(const GaitSample& s) {
  Eigen::VectorXd v(6);
  v << s.left_ankle.position, s.right_ankle.position;
  return v;
}

/// End of the pattern's motion plus a margin, for sweeps over the whole walk.
inline double sweep_end_s(const WalkingPattern& pattern) { return pattern.dcm_planner().motion_end_s() + 1.0; }

}  // namespace walk_planner::test

namespace walk_planner::test {

/// First sampled time at which the ZMP leaves the stance sole in single support (or the bounding
/// box of both soles in double support); a negative value when it never does.
inline double first_zmp_outside_support_s(const WalkingPattern& pattern, double dt_s) {
  for (double t = 0.0; t < sweep_end_s(pattern); t += dt_s) {
    const GaitSample s = pattern.sample(t);
    const Eigen::Vector2d left = s.left_ankle.position.head<2>();
    const Eigen::Vector2d right = s.right_ankle.position.head<2>();
    const bool ok = s.phase == GaitPhase::single_support
                        ? inside_sole(s.zmp_xy, s.support == SupportFoot::left ? left : right)
                        : inside_both_soles_box(s.zmp_xy, left, right);
    if (!ok) {
      return t;
    }
  }
  return -1.0;
}

}  // namespace walk_planner::test
