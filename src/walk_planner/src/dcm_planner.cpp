#include "walk_planner/dcm_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "walk_planner/dcm_transition.hpp"

namespace walk_planner {

DcmPlanner::DcmPlanner(double com_height_m, double gravity_mps2, std::size_t max_steps)
    : omega_(std::sqrt(gravity_mps2 / com_height_m)) {
  // Standing, then per step a transition and a single support, then the stop and standing again.
  segments_.reserve(2 * max_steps + 4);
  recursion_.resize(max_steps);
  reset_standing(Eigen::Vector2d::Zero());
}

void DcmPlanner::reset_standing(const Eigen::Vector2d& midpoint_xy) {
  segments_.clear();
  segments_.push_back(make_polynomial_segment(0.0, std::numeric_limits<double>::infinity(),
                                              Polynomial2d::constant(midpoint_xy), midpoint_xy, omega_,
                                              SegmentTag{SegmentKind::kStanding, 0}));
}

const DcmSegment& DcmPlanner::segment_at(double t_s) const {
  const auto after = std::upper_bound(segments_.begin(), segments_.end(), t_s,
                                      [](double t, const DcmSegment& s) { return t < s.begin_s; });
  return after == segments_.begin() ? segments_.front() : *(after - 1);
}

void DcmPlanner::keep_before(double boundary_s) {
  // The segment holding the boundary (begin < boundary <= end) is cut there; later ones go.
  auto holder = std::upper_bound(segments_.begin(), segments_.end(), boundary_s,
                                 [](double t, const DcmSegment& s) { return t <= s.begin_s; });
  if (holder != segments_.begin()) {
    --holder;
  }
  holder->end_s = boundary_s;
  segments_.erase(holder + 1, segments_.end());
}

void DcmPlanner::run_recursion(const DcmStepInput* steps, std::size_t count, const Eigen::Vector2d& final_vrp_xy) {
  Eigen::Vector2d dcm_eos_xy = final_vrp_xy;
  for (std::size_t back = count; back-- > 0;) {
    const DcmStepInput& step = steps[back];
    StepRecursion& r = recursion_[static_cast<std::size_t>(step.step_index)];
    r.vrp_xy = step.vrp_xy;
    r.end_of_step_s = step.end_of_step_s;
    r.dcm_end_of_step_xy = dcm_eos_xy;
    const Eigen::Vector2d offset = dcm_eos_xy - step.vrp_xy;
    r.dcm_single_support_begin_xy =
        step.vrp_xy + std::exp(omega_ * (step.single_support_begin_s - step.end_of_step_s)) * offset;
    r.dcm_single_support_end_xy =
        step.vrp_xy + std::exp(omega_ * (step.single_support_end_s - step.end_of_step_s)) * offset;
    if (back > 0) {
      // xi_eos,i-1 = r_i + e^{-omega T_i} (xi_eos,i - r_i), T_i = t_eos,i - t_eos,i-1
      const double step_period_s = step.end_of_step_s - steps[back - 1].end_of_step_s;
      dcm_eos_xy = step.vrp_xy + std::exp(-omega_ * step_period_s) * offset;
    }
  }
}

Eigen::Vector2d DcmPlanner::append(const DcmSegment& segment) {
  segments_.push_back(segment);
  return evaluate_segment(segment, segment.end_s, omega_).com_xy;
}

void DcmPlanner::plan_from(double boundary_s, const DcmStepInput* steps, std::size_t count,
                           const Eigen::Vector2d& final_vrp_xy, double final_transfer_s) {
  segments_.reserve(2 * recursion_.size() + 4);  // no-op, except once in a copy
  keep_before(boundary_s);
  const DcmState handover = evaluate_segment(segments_.back(), boundary_s, omega_);
  DcmBoundary from{handover.dcm_xy, handover.dcm_velocity_xy, handover.dcm_acceleration_xy};
  Eigen::Vector2d com_xy = handover.com_xy;
  run_recursion(steps, count, final_vrp_xy);

  double t_s = boundary_s;
  for (std::size_t i = 0; i < count; ++i) {
    const DcmStepInput& step = steps[i];
    const StepRecursion& r = recursion_[static_cast<std::size_t>(step.step_index)];
    const DcmBoundary to = exponential_boundary(r.dcm_single_support_begin_xy, step.vrp_xy, omega_);
    const Polynomial2d transfer = plan_dcm_transition(from, to, step.single_support_begin_s - t_s);
    com_xy = append(make_polynomial_segment(t_s, step.single_support_begin_s, transfer, com_xy, omega_,
                                            SegmentTag{SegmentKind::kDoubleSupport, step.step_index}));
    com_xy = append(make_exponential_segment(step.single_support_begin_s, step.single_support_end_s, step.vrp_xy,
                                             r.dcm_single_support_begin_xy, com_xy, omega_,
                                             SegmentTag{SegmentKind::kSingleSupport, step.step_index}));
    from = exponential_boundary(r.dcm_single_support_end_xy, step.vrp_xy, omega_);
    t_s = step.single_support_end_s;
  }
  const int after_last = steps[count - 1].step_index + 1;
  const Polynomial2d stop = plan_dcm_stop(from, com_xy, final_vrp_xy, final_transfer_s, omega_);
  com_xy = append(make_polynomial_segment(t_s, t_s + final_transfer_s, stop, com_xy, omega_,
                                          SegmentTag{SegmentKind::kDoubleSupport, after_last}));
  segments_.push_back(make_polynomial_segment(t_s + final_transfer_s, std::numeric_limits<double>::infinity(),
                                              Polynomial2d::constant(final_vrp_xy), com_xy, omega_,
                                              SegmentTag{SegmentKind::kStanding, after_last}));
}

}  // namespace walk_planner
