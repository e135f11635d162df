#pragma once

#include <cstddef>
#include <vector>

#include "walk_planner/com_height_profile.hpp"
#include "walk_planner/dcm_planner.hpp"
#include "walk_planner/footstep_plan.hpp"
#include "walk_planner/force_split.hpp"
#include "walk_planner/gait_config.hpp"
#include "walk_planner/gait_sample.hpp"
#include "walk_planner/step_timeline.hpp"

namespace walk_planner {

enum class CommandStatus {
  kAccepted,
  kNotWalking,           ///< stop before start
  kAlreadyWalking,       ///< start while a walk is planned or running
  kNothingLeftToChange,  ///< every remaining step has begun (or the walk is over)
  kInvalidStepLength,    ///< not finite or outside [0, kMaxStepLength_m]
};
const char* to_string(CommandStatus status);

/// The walking reference as a function of time. t = 0 starts the CoM lowering (ComHeightProfile);
/// the robot then stands until start(); the walk is the FootstepPlan, the horizontal CoM/DCM/ZMP
/// come from the DcmPlanner (Englsberger 2015), the feet from SwingFoot, the force split from
/// ForceSplit (Kajita 2010).
///
/// Commands take the current time and replan only steps that have not begun; a step begins with
/// the double support before its swing (its weight transfer). The pattern before the next
/// single-support end is kept untouched, so sample() at any time before it, the current time
/// included, is the same before and after a command, and the new pattern starts from the kept
/// state there (DCM position, velocity, acceleration and CoM): no jump in CoM, DCM or ZMP.
///
/// sample() is const, allocation-free and O(log segments); commands do not allocate either
/// (every buffer is reserved at construction; a copy of a pattern allocates once, at its first command).
class WalkingPattern {
 public:
  /// Throws std::invalid_argument naming the bad field when the config is invalid.
  explicit WalkingPattern(const GaitConfig& config);

  GaitSample sample(double t_s) const;

  /// Walking begins at max(now, end of the CoM lowering).
  CommandStatus start(double now_s);
  /// The first step that has not begun becomes the final side-by-side step. Before the walk has
  /// begun (start given, lowering still going), cancels the start.
  CommandStatus stop(double now_s);
  /// Applies to steps that have not begun; before start() it sets the length of the whole walk.
  CommandStatus set_step_length(double now_s, double step_length_m);

  const GaitConfig& config() const { return config_; }
  const FootstepPlan& footsteps() const { return footsteps_; }
  const DcmPlanner& dcm_planner() const { return dcm_; }
  const StepTimeline& timeline() const { return timeline_; }
  bool has_started() const { return started_; }

 private:
  /// Where a command takes effect: keep the pattern before boundary_s, replan from first_step.
  struct ReplanPoint {
    CommandStatus status = CommandStatus::kAccepted;
    double boundary_s = 0.0;
    std::size_t first_step = 0;
  };
  ReplanPoint replan_point(double now_s) const;
  void plan_dcm_from(double boundary_s, std::size_t first_step);
  Eigen::Vector2d initial_midpoint_xy() const;
  void fill_feet(const DcmSegment& segment, double t_s, GaitSample& sample) const;
  void fill_phase(const DcmSegment& segment, double t_s, GaitSample& sample) const;

  GaitConfig config_;
  FootstepPlan footsteps_;
  DcmPlanner dcm_;
  ComHeightProfile height_;
  ForceSplit force_split_;
  StepTimeline timeline_;
  double step_length_m_;
  bool started_ = false;
  bool stopping_ = false;
  std::vector<DcmStepInput> step_inputs_;
};

}  // namespace walk_planner
