#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "walk_planner/gait_config.hpp"

namespace walk_planner {

/// One swing of the plan. Positions are horizontal (x, y) in world of the sole/ankle origin; every
/// foothold is on the nominal ground z = 0 with yaw 0 (walking along +x).
struct Footstep {
  Foot swing_foot = Foot::kLeft;
  Eigen::Vector2d swing_from_xy = Eigen::Vector2d::Zero();  ///< swing foot before lift-off
  Eigen::Vector2d swing_to_xy = Eigen::Vector2d::Zero();    ///< swing foot at touchdown
  Eigen::Vector2d stance_xy = Eigen::Vector2d::Zero();      ///< the stance foot, fixed during the step
  bool is_final = false;                                    ///< the step that brings the feet side by side
};

/// Footholds of a straight walk: the robot starts with the feet side by side at x = 0,
/// y = +-step_width/2. Each step places the swing foot step_length ahead of the stance foot at the
/// stance foot's y +- step_width; the last step places it beside the stance foot (final stop).
/// Steps can be regenerated from an index on (step-length change, stop) without touching earlier ones.
class FootstepPlan {
 public:
  /// Expects a validated config. Reserves room for config.num_steps steps, the most it ever holds.
  explicit FootstepPlan(const GaitConfig& config);

  std::size_t size() const { return steps_.size(); }
  const Footstep& step(std::size_t index) const { return steps_[index]; }
  const std::vector<Footstep>& steps() const { return steps_; }

  /// Foot position before step `index` (index == size() gives the final stance).
  Eigen::Vector2d foot_before_step_xy(std::size_t index, Foot foot) const;
  /// Midpoint of the two feet after the last step: where the walk comes to rest.
  Eigen::Vector2d final_midpoint_xy() const;

  /// Replaces steps [first_step, end) with steps of `step_length_m` (step 0, from standstill, with
  /// first_step_fraction of it). With `stop`, step first_step
  /// becomes the final side-by-side step; otherwise the total stays at the configured num_steps.
  /// No-op when first_step >= size(). Does not allocate (capacity reserved at construction).
  void regenerate_from(std::size_t first_step, double step_length_m, bool stop);

 private:
  Footstep next_step(const Eigen::Vector2d& left_xy, const Eigen::Vector2d& right_xy, Foot swing, double step_length_m,
                     bool is_final) const;

  double step_width_m_;
  double first_step_fraction_;
  Foot first_swing_;
  std::size_t planned_steps_;
  std::vector<Footstep> steps_;
};

}  // namespace walk_planner
