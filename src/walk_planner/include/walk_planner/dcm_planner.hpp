#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "walk_planner/dcm_segment.hpp"

namespace walk_planner {

/// One step as the DCM planner sees it: the VRP on the stance foot and the step's times.
struct DcmStepInput {
  int step_index = 0;
  Eigen::Vector2d vrp_xy = Eigen::Vector2d::Zero();  ///< stance ankle (VRP = CMP = ZMP here)
  double single_support_begin_s = 0.0;
  double single_support_end_s = 0.0;
  double end_of_step_s = 0.0;  ///< t_eos: middle of the double support after this step
};

/// The backward recursion's values for one step.
struct StepRecursion {
  Eigen::Vector2d vrp_xy = Eigen::Vector2d::Zero();
  Eigen::Vector2d dcm_end_of_step_xy = Eigen::Vector2d::Zero();  ///< xi_eos,i
  Eigen::Vector2d dcm_single_support_begin_xy = Eigen::Vector2d::Zero();
  Eigen::Vector2d dcm_single_support_end_xy = Eigen::Vector2d::Zero();
  double end_of_step_s = 0.0;
};

/// Horizontal DCM planner after Englsberger, Koolen, Mesesan, Ott 2015, "Three-dimensional bipedal
/// walking control based on divergent component of motion", at constant CoM height z_c:
///   omega = sqrt(g / z_c); one VRP r_i per step on the stance foot;
///   xi_eos,N = r_final (midpoint of the final feet), xi_eos,i-1 = r_i + e^{-omega T_i}(xi_eos,i - r_i);
///   single support: xi(t) = r_i + e^{omega (t - t_eos,i)} (xi_eos,i - r_i)  (ZMP = r_i);
///   double support: a quintic between the single-support end and begin points matching position,
///   velocity and acceleration (continuous ZMP and CoM); the walk starts with such a transition from
///   rest and ends with a degree-6 one that brings DCM and CoM to rest at r_final.
/// The CoM solves xdot = -omega (x - xi) in closed form per segment (see DcmSegment).
/// Replanning keeps everything before a boundary time and continues from the state there.
class DcmPlanner {
 public:
  /// Reserves room for max_steps steps; no later call allocates.
  DcmPlanner(double com_height_m, double gravity_mps2, std::size_t max_steps);

  double omega() const { return omega_; }

  /// Standing still with DCM = CoM = ZMP = midpoint_xy, for all time.
  void reset_standing(const Eigen::Vector2d& midpoint_xy);

  /// Keeps the pattern before boundary_s and plans from there: a transition to the first step's
  /// single support, the steps, and the final stop over final_transfer_s. steps[0] must begin its
  /// single support after boundary_s; count >= 1 and count <= max_steps.
  void plan_from(double boundary_s, const DcmStepInput* steps, std::size_t count, const Eigen::Vector2d& final_vrp_xy,
                 double final_transfer_s);

  const DcmSegment& segment_at(double t_s) const;
  DcmState evaluate(double t_s) const { return evaluate_segment(segment_at(t_s), t_s, omega_); }

  /// Recursion values of a step that has been planned (by the latest plan that included it).
  const StepRecursion& recursion(int step_index) const { return recursion_[static_cast<std::size_t>(step_index)]; }
  /// Time from which DCM and CoM rest at the final VRP.
  double motion_end_s() const { return segments_.back().begin_s; }
  const std::vector<DcmSegment>& segments() const { return segments_; }

 private:
  void keep_before(double boundary_s);
  void run_recursion(const DcmStepInput* steps, std::size_t count, const Eigen::Vector2d& final_vrp_xy);
  /// Appends a segment and returns the CoM at its end, where the next one starts.
  Eigen::Vector2d append(const DcmSegment& segment);

  double omega_;
  std::vector<DcmSegment> segments_;
  std::vector<StepRecursion> recursion_;
};

}  // namespace walk_planner
