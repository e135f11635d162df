#include "walk_planner/walking_pattern.hpp"

#include <algorithm>
#include <cmath>

#include "walk_planner/heel_strike.hpp"
#include "walk_planner/swing_foot.hpp"

namespace walk_planner {

const char* to_string(CommandStatus status) {
  switch (status) {
    case CommandStatus::kAccepted: return "accepted";
    case CommandStatus::kNotWalking: return "not walking";
    case CommandStatus::kAlreadyWalking: return "already walking";
    case CommandStatus::kNothingLeftToChange: return "every remaining step has begun";
    case CommandStatus::kInvalidStepLength: return "step length not finite or outside [0, 0.40] m";
  }
  return "unknown";
}

namespace {
const GaitConfig& validated(const GaitConfig& config) {
  validate_or_throw(config);
  return config;
}
}  // namespace

WalkingPattern::WalkingPattern(const GaitConfig& config)
    : config_(validated(config)),
      footsteps_(config_),
      dcm_(config_.com_height_m, config_.gravity_mps2, static_cast<std::size_t>(config_.num_steps)),
      height_(config_.initial_com_height_m, config_.com_height_m, config_.com_lowering_s),
      force_split_(config_.total_mass_kg, config_.gravity_mps2),
      timeline_(config_, config_.com_lowering_s),
      step_length_m_(config_.step_length_m) {
  step_inputs_.reserve(static_cast<std::size_t>(config_.num_steps));
  dcm_.reset_standing(initial_midpoint_xy());
}

GaitSample WalkingPattern::sample(double t_s) const {
  const double t = std::max(t_s, 0.0);
  const DcmSegment& segment = dcm_.segment_at(t);
  const DcmState state = evaluate_segment(segment, t, dcm_.omega());
  GaitSample out;
  out.time_s = t_s;
  fill_phase(segment, t, out);
  fill_feet(segment, t, out);
  out.com_position << state.com_xy, height_.height_m(t);
  out.com_velocity << state.com_velocity_xy, height_.vertical_velocity_mps(t);
  out.dcm_xy = state.dcm_xy;
  out.dcm_velocity_xy = state.dcm_velocity_xy;
  out.zmp_xy = state.zmp_xy;
  out.desired_forces = force_split_.split(out.zmp_xy, out.left_ankle.position.head<2>(),
                                          out.right_ankle.position.head<2>(), out.support);
  return out;
}

void WalkingPattern::fill_phase(const DcmSegment& segment, double t_s, GaitSample& out) const {
  out.step_index = segment.tag.step_index;
  const double duration_s = segment.end_s - segment.begin_s;
  switch (segment.tag.kind) {
    case SegmentKind::kStanding: {
      const bool before_walk = segment.tag.step_index == 0;
      out.support = Support::kDouble;
      out.walking_finished = started_ && !before_walk;
      out.phase = before_walk && t_s < height_.duration_s() ? PatternPhase::kLowering : PatternPhase::kStanding;
      out.phase_progress =
          out.phase == PatternPhase::kLowering ? t_s / height_.duration_s() : (out.walking_finished ? 1.0 : 0.0);
      return;
    }
    case SegmentKind::kDoubleSupport:
      out.phase = PatternPhase::kDoubleSupport;
      out.support = Support::kDouble;
      break;
    case SegmentKind::kSingleSupport:
      out.phase = PatternPhase::kSingleSupport;
      out.support = footsteps_.step(static_cast<std::size_t>(segment.tag.step_index)).swing_foot == Foot::kLeft
                        ? Support::kRightFoot
                        : Support::kLeftFoot;
      break;
  }
  out.phase_progress = std::clamp((t_s - segment.begin_s) / duration_s, 0.0, 1.0);
}

void WalkingPattern::fill_feet(const DcmSegment& segment, double t_s, GaitSample& out) const {
  const std::size_t step_index = static_cast<std::size_t>(segment.tag.step_index);
  const HeelStrike heel{config_.touchdown_toe_up_rad, config_.heel_back_m, config_.ankle_height_m};
  const double progress = std::clamp((t_s - segment.begin_s) / (segment.end_s - segment.begin_s), 0.0, 1.0);
  FootMotion left;
  FootMotion right;
  double left_pitch = 0.0;
  double right_pitch = 0.0;
  if (segment.tag.kind == SegmentKind::kSingleSupport) {
    const Footstep& step = footsteps_.step(step_index);
    const SwingFoot swing(step.swing_from_xy, step.swing_to_xy, config_.swing_height_m,
                          segment.end_s - segment.begin_s);
    FootMotion& swing_motion = step.swing_foot == Foot::kLeft ? left : right;
    FootMotion& stance_motion = step.swing_foot == Foot::kLeft ? right : left;
    swing_motion = swing.at(t_s - segment.begin_s);
    stance_motion.position << step.stance_xy, 0.0;
    (step.swing_foot == Foot::kLeft ? left_pitch : right_pitch) = heel.swing_pitch_rad(progress);
  } else {
    left.position << footsteps_.foot_before_step_xy(step_index, Foot::kLeft), 0.0;
    right.position << footsteps_.foot_before_step_xy(step_index, Foot::kRight), 0.0;
    // Between two steps: the foot that has just landed rolls flat about its heel.
    if (segment.tag.kind == SegmentKind::kDoubleSupport && step_index > 0) {
      const Foot landed = footsteps_.step(step_index - 1).swing_foot;
      (landed == Foot::kLeft ? left_pitch : right_pitch) = heel.landing_pitch_rad(progress);
    }
  }
  const Eigen::Vector3d sole_to_ankle(0.0, 0.0, config_.ankle_height_m);
  out.left_ankle.position = left.position + sole_to_ankle + heel.ankle_offset_m(left_pitch, out.left_ankle.yaw);
  out.left_ankle.velocity = left.velocity;
  out.left_ankle.pitch = left_pitch;
  out.right_ankle.position = right.position + sole_to_ankle + heel.ankle_offset_m(right_pitch, out.right_ankle.yaw);
  out.right_ankle.velocity = right.velocity;
  out.right_ankle.pitch = right_pitch;
}

CommandStatus WalkingPattern::start(double now_s) {
  if (started_) {
    return CommandStatus::kAlreadyWalking;
  }
  started_ = true;
  timeline_ = StepTimeline(config_, std::max(now_s, height_.duration_s()));
  plan_dcm_from(timeline_.walk_start_s(), 0);
  return CommandStatus::kAccepted;
}

CommandStatus WalkingPattern::stop(double now_s) {
  if (!started_) {
    return CommandStatus::kNotWalking;
  }
  const ReplanPoint point = replan_point(now_s);
  if (point.status != CommandStatus::kAccepted) {
    return point.status;
  }
  if (point.first_step == 0) {  // the walk has not begun yet: cancel it, keep standing
    started_ = false;
    dcm_.reset_standing(initial_midpoint_xy());
    return CommandStatus::kAccepted;
  }
  stopping_ = true;
  footsteps_.regenerate_from(point.first_step, step_length_m_, true);
  plan_dcm_from(point.boundary_s, point.first_step);
  return CommandStatus::kAccepted;
}

CommandStatus WalkingPattern::set_step_length(double now_s, double step_length_m) {
  if (!std::isfinite(step_length_m) || step_length_m < 0.0 || step_length_m > kMaxStepLength_m) {
    return CommandStatus::kInvalidStepLength;
  }
  if (!started_) {
    step_length_m_ = step_length_m;
    footsteps_.regenerate_from(0, step_length_m_, false);
    return CommandStatus::kAccepted;
  }
  const ReplanPoint point = replan_point(now_s);
  if (point.status != CommandStatus::kAccepted) {
    return point.status;
  }
  step_length_m_ = step_length_m;
  footsteps_.regenerate_from(point.first_step, step_length_m_, stopping_);
  plan_dcm_from(point.boundary_s, point.first_step);
  return CommandStatus::kAccepted;
}

Eigen::Vector2d WalkingPattern::initial_midpoint_xy() const {
  return 0.5 * (footsteps_.foot_before_step_xy(0, Foot::kLeft) + footsteps_.foot_before_step_xy(0, Foot::kRight));
}

WalkingPattern::ReplanPoint WalkingPattern::replan_point(double now_s) const {
  const SegmentTag tag = dcm_.segment_at(std::max(now_s, 0.0)).tag;
  ReplanPoint point;
  if (tag.kind == SegmentKind::kStanding && tag.step_index == 0) {
    point.boundary_s = timeline_.walk_start_s();  // walk planned but not begun
    point.first_step = 0;
    return point;
  }
  // A step has begun once the double support before its swing has: the earliest change is the
  // step after the current one, and the pattern is kept up to the current step's single-support end.
  const std::size_t current = static_cast<std::size_t>(tag.step_index);
  point.first_step = current + 1;
  if (point.first_step >= footsteps_.size()) {
    point.status = CommandStatus::kNothingLeftToChange;
    return point;
  }
  point.boundary_s = timeline_.single_support_end_s(current);
  return point;
}

void WalkingPattern::plan_dcm_from(double boundary_s, std::size_t first_step) {
  step_inputs_.clear();
  step_inputs_.reserve(static_cast<std::size_t>(config_.num_steps));  // no-op, except once in a copy
  for (std::size_t k = first_step; k < footsteps_.size(); ++k) {
    DcmStepInput input;
    input.step_index = static_cast<int>(k);
    input.vrp_xy = footsteps_.step(k).stance_xy;
    input.single_support_begin_s = timeline_.single_support_begin_s(k);
    input.single_support_end_s = timeline_.single_support_end_s(k);
    input.end_of_step_s = timeline_.end_of_step_s(k);
    step_inputs_.push_back(input);
  }
  dcm_.plan_from(boundary_s, step_inputs_.data(), step_inputs_.size(), footsteps_.final_midpoint_xy(),
                 config_.final_transfer_s);
}

}  // namespace walk_planner
