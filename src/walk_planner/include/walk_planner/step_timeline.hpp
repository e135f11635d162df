#pragma once

#include <cstddef>

#include "walk_planner/gait_config.hpp"

namespace walk_planner {

/// When each step happens, counted from the walk's start t_walk (the initial transfer begins then):
///   single support of step k: [t_walk + T_init + k T_step, ... + T_step - T_ds]
///   double support after step k: T_ds long; its middle is the step's end t_eos,k (the paper's
///   transition time, alpha_ds = 0.5 split of the double support between the two steps).
/// Replans keep the cadence, so the times of a step never change once the walk has started.
class StepTimeline {
 public:
  StepTimeline(const GaitConfig& config, double walk_start_s)
      : walk_start_s_(walk_start_s),
        initial_transfer_s_(config.initial_transfer_s),
        step_time_s_(config.step_time_s),
        double_support_s_(config.double_support_s) {}

  double walk_start_s() const { return walk_start_s_; }
  double single_support_begin_s(std::size_t step) const {
    return walk_start_s_ + initial_transfer_s_ + static_cast<double>(step) * step_time_s_;
  }
  double single_support_end_s(std::size_t step) const {
    return single_support_begin_s(step) + single_support_duration_s();
  }
  double end_of_step_s(std::size_t step) const { return single_support_end_s(step) + 0.5 * double_support_s_; }
  double single_support_duration_s() const { return step_time_s_ - double_support_s_; }

 private:
  double walk_start_s_;
  double initial_transfer_s_;
  double step_time_s_;
  double double_support_s_;
};

}  // namespace walk_planner
