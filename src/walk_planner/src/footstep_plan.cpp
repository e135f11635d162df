#include "walk_planner/footstep_plan.hpp"

namespace walk_planner {

namespace {
double lateral_sign(Foot foot) { return foot == Foot::kLeft ? 1.0 : -1.0; }
}  // namespace

FootstepPlan::FootstepPlan(const GaitConfig& config)
    : step_width_m_(config.step_width_m),
      first_step_fraction_(config.first_step_fraction),
      first_swing_(config.first_swing),
      planned_steps_(static_cast<std::size_t>(config.num_steps)) {
  steps_.reserve(planned_steps_);
  regenerate_from(0, config.step_length_m, false);
}

Eigen::Vector2d FootstepPlan::foot_before_step_xy(std::size_t index, Foot foot) const {
  if (index < steps_.size()) {
    const Footstep& s = steps_[index];
    return s.swing_foot == foot ? s.swing_from_xy : s.stance_xy;
  }
  if (steps_.empty()) {
    return Eigen::Vector2d(0.0, lateral_sign(foot) * 0.5 * step_width_m_);
  }
  const Footstep& last = steps_.back();
  return last.swing_foot == foot ? last.swing_to_xy : last.stance_xy;
}

Eigen::Vector2d FootstepPlan::final_midpoint_xy() const {
  const std::size_t end = steps_.size();
  return 0.5 * (foot_before_step_xy(end, Foot::kLeft) + foot_before_step_xy(end, Foot::kRight));
}

void FootstepPlan::regenerate_from(std::size_t first_step, double step_length_m, bool stop) {
  // A plan being built for the first time has no steps yet: the initial stance is side by side.
  const bool first_build = steps_.empty() && first_step == 0;
  if (!first_build && first_step >= steps_.size()) {
    return;
  }
  Eigen::Vector2d left_xy(0.0, 0.5 * step_width_m_);
  Eigen::Vector2d right_xy(0.0, -0.5 * step_width_m_);
  Foot swing = first_swing_;
  if (!first_build) {
    left_xy = foot_before_step_xy(first_step, Foot::kLeft);
    right_xy = foot_before_step_xy(first_step, Foot::kRight);
    swing = steps_[first_step].swing_foot;
  }
  const std::size_t total = stop ? first_step + 1 : planned_steps_;
  steps_.reserve(planned_steps_);  // no-op, except once in a copy (vector copies drop spare capacity)
  steps_.resize(first_step);
  for (std::size_t index = first_step; index < total; ++index) {
    const double length_m = index == 0 ? first_step_fraction_ * step_length_m : step_length_m;
    const Footstep step = next_step(left_xy, right_xy, swing, length_m, index + 1 == total);
    steps_.push_back(step);
    (swing == Foot::kLeft ? left_xy : right_xy) = step.swing_to_xy;
    swing = other(swing);
  }
}

Footstep FootstepPlan::next_step(const Eigen::Vector2d& left_xy, const Eigen::Vector2d& right_xy, Foot swing,
                                 double step_length_m, bool is_final) const {
  Footstep step;
  step.swing_foot = swing;
  step.swing_from_xy = swing == Foot::kLeft ? left_xy : right_xy;
  step.stance_xy = swing == Foot::kLeft ? right_xy : left_xy;
  step.is_final = is_final;
  const double forward_m = is_final ? 0.0 : step_length_m;
  step.swing_to_xy = step.stance_xy + Eigen::Vector2d(forward_m, lateral_sign(swing) * step_width_m_);
  return step;
}

}  // namespace walk_planner
