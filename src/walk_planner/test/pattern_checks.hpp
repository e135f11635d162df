#pragma once
// Shared checks of a walking pattern, used by the pattern and command tests.

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "surena_gait.hpp"
#include "walk_planner/walking_pattern.hpp"

namespace walk_planner::test {

/// Sole outline around the ankle (the URDF's sole box).
inline bool inside_sole(const Eigen::Vector2d& point_xy, const Eigen::Vector2d& ankle_xy, double margin_m = 1e-9) {
  const Eigen::Vector2d d = point_xy - ankle_xy;
  return d.x() <= surena().sole_front_m + margin_m && d.x() >= -surena().sole_back_m - margin_m &&
         std::abs(d.y()) <= 0.5 * surena().sole_width_m + margin_m;
}

/// Inside the support polygon of double support: the convex hull of both soles' corners (yaw 0).
inline bool inside_support_polygon(const Eigen::Vector2d& point_xy, const Eigen::Vector2d& left_xy,
                                   const Eigen::Vector2d& right_xy, double margin_m = 1e-9) {
  std::vector<Eigen::Vector2d> corners;
  for (const Eigen::Vector2d& ankle : {left_xy, right_xy}) {
    for (const double dx : {surena().sole_front_m, -surena().sole_back_m}) {
      for (const double dy : {0.5 * surena().sole_width_m, -0.5 * surena().sole_width_m}) {
        corners.push_back(ankle + Eigen::Vector2d(dx, dy));
      }
    }
  }
  // Andrew's monotone chain: counter-clockwise hull, then the point must be left of every edge.
  std::sort(corners.begin(), corners.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> hull(2 * corners.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], corners[i]) <= 0.0) --k;
    hull[k++] = corners[i];
  }
  for (std::size_t i = corners.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], corners[i]) <= 0.0) --k;
    hull[k++] = corners[i];
  }
  for (std::size_t i = 0; i + 1 < k; ++i) {
    const Eigen::Vector2d edge = hull[i + 1] - hull[i];
    if (cross(hull[i], hull[i + 1], point_xy) < -margin_m * edge.norm()) {
      return false;
    }
  }
  return true;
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

/// First sampled time at which the ZMP leaves the stance sole in single support (or the convex
/// hull of both soles in double support); a negative value when it never does.
inline double first_zmp_outside_support_s(const WalkingPattern& pattern, double dt_s) {
  for (double t = 0.0; t < sweep_end_s(pattern); t += dt_s) {
    const GaitSample s = pattern.sample(t);
    const Eigen::Vector2d left = s.left_ankle.position.head<2>();
    const Eigen::Vector2d right = s.right_ankle.position.head<2>();
    const bool ok = s.phase == PatternPhase::kSingleSupport
                        ? inside_sole(s.zmp_xy, s.support == Support::kLeftFoot ? left : right)
                        : inside_support_polygon(s.zmp_xy, left, right);
    if (!ok) {
      return t;
    }
  }
  return -1.0;
}

}  // namespace walk_planner::test
