#include "walk_commander/joint_commander.hpp"

#include <algorithm>
#include <cmath>

namespace walk_commander {

const char* to_string(CommandStatus status) {
  switch (status) {
    case CommandStatus::kOk: return "ok";
    case CommandStatus::kPlacementFailed: return "IK at a joint limit or out of reach (clamped)";
    case CommandStatus::kRejected: return "rejected";
    case CommandStatus::kNotReset: return "not reset";
  }
  return "?";
}

walk_control::JointLimits JointCommander::limits_from(const walk_kinematics::RobotModel& model, double velocity_scale) {
  walk_control::JointLimits limits;
  for (int j = 0; j < walk_kinematics::kJointCount; ++j) {
    const auto& l = model.joint_limits(j);
    const auto i = static_cast<std::size_t>(j);
    limits.position_min_rad[i] = l.lower_rad;
    limits.position_max_rad[i] = l.upper_rad;
    limits.velocity_max_rad_per_s[i] = l.velocity_rad_s * velocity_scale;
  }
  return limits;
}

JointCommander::JointCommander(const walk_kinematics::RobotModel& model, const CommanderConfig& config)
    : config_(config),
      placement_(model, {1e-9, 20, config.soft_reach_band_m}),
      limiter_(limits_from(model, config.velocity_limit_scale)) {
  for (std::size_t leg = 0; leg < 2; ++leg)
    hip_pitch_lower_rad_[leg] =
        model.joint_limits(static_cast<int>(leg) * walk_kinematics::kLegJointCount + walk_kinematics::kHipPitch)
            .lower_rad;
}

void JointCommander::reset(const walk_control::JointVector& measured_q_rad) {
  limiter_.reset(measured_q_rad);
  blend_start_ = measured_q_rad;
  last_solution_ = measured_q_rad;
  last_output_ = measured_q_rad;
  blend_elapsed_s_ = 0.0;
  has_solution_ = false;
  placement_.reset();
}

walk_kinematics::PlacementOutput JointCommander::solve(const GaitTarget& target,
                                                       const std::array<double, 2>& lowered_m) {
  walk_kinematics::PlacementInput input;
  input.com_in_world = target.com_in_world;
  input.right_ankle_in_world = target.ankle[0].pose();
  input.left_ankle_in_world = target.ankle[1].pose();
  input.right_ankle_in_world.translation().z() -= lowered_m[0];
  input.left_ankle_in_world.translation().z() -= lowered_m[1];
  const double pelvis_yaw = 0.5 * (target.ankle[0].yaw_rad() + target.ankle[1].yaw_rad());
  input.pelvis_rotation_in_world = (Eigen::AngleAxisd(pelvis_yaw, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(config_.pelvis_pitch_rad, Eigen::Vector3d::UnitY()))
                                       .toRotationMatrix();
  return placement_.solve(input);
}

bool JointCommander::hip_past_flexion_limit(const walk_kinematics::PlacementOutput& placed, std::size_t leg) const {
  const auto hip = static_cast<Eigen::Index>(leg * walk_kinematics::kLegJointCount + walk_kinematics::kHipPitch);
  return placed.q(hip) < hip_pitch_lower_rad_[leg];
}

// With the hip pitch clamped at its flexion limit the knee still bends for the lift, so the foot ends up
// behind its target: on the courses a swing foot lifted 35 mm over a board's edge landed 12 cm short
// (docs/decisions.md). So a leg the IK puts past the limit while the layers lift its ankle keeps only the
// part of the lift it can reach (bisection on the lift; never lower than the plan).
walk_kinematics::PlacementOutput JointCommander::place(const GaitTarget& target,
                                                       std::array<double, 2>& lift_given_up_m) {
  constexpr int kBisections = 8;  // 40 mm of lift to 0.16 mm
  std::array<double, 2> lowered_m{};
  auto placed = solve(target, lowered_m);
  if (!config_.lift_yields_to_hip_limit) return placed;
  for (std::size_t leg = 0; leg < 2; ++leg) {
    const double lift_m = target.ankle[leg].correction_dz_m;
    if (!(lift_m > 0.0) || !hip_past_flexion_limit(placed, leg)) continue;
    double fits_m = lift_m;  // lowered this much, the hip fits (or the whole lift is given up)
    double past_m = 0.0;     // lowered this much, it does not
    for (int i = 0; i < kBisections; ++i) {
      lowered_m[leg] = 0.5 * (fits_m + past_m);
      (hip_past_flexion_limit(solve(target, lowered_m), leg) ? past_m : fits_m) = lowered_m[leg];
    }
    lowered_m[leg] = fits_m;
    placed = solve(target, lowered_m);
  }
  lift_given_up_m = lowered_m;
  return placed;
}

CommandOutput JointCommander::compute(const GaitTarget& target, double dt_s) {
  CommandOutput out;
  if (!limiter_.initialized()) return out;
  if (dt_s == 0.0) {  // no time has passed (the first tick): the command stays where it is
    out.q_rad = last_output_;
    out.status = CommandStatus::kOk;
    return out;
  }

  const auto placed = place(target, out.lift_given_up_m);
  out.com_error_m = placed.com_error_m;
  out.world_T_pelvis = placed.world_T_pelvis;

  // A leg at a joint limit or out of reach still gets the IK's best joints (the limiter clamps them to
  // the limits and rate-limits them): freezing every joint on one limit would be worse. Reported.
  const bool placement_ok = placed.status == walk_kinematics::PlacementStatus::kOk;
  if (placed.q.allFinite()) {
    for (std::size_t j = 0; j < last_solution_.size(); ++j) last_solution_[j] = placed.q(static_cast<Eigen::Index>(j));
    has_solution_ = true;
  }
  if (!placement_ok) {
    ++placement_failures_;
    if (placed.right_leg.joint >= 0)
      out.limited_joint = placed.right_leg.joint;
    else if (placed.left_leg.joint >= 0)
      out.limited_joint = walk_kinematics::kLegJointCount + placed.left_leg.joint;
  }

  // Start-up blend (smoothstep: zero velocity at both ends) from the measured pose.
  blend_elapsed_s_ += std::isfinite(dt_s) && dt_s > 0.0 ? dt_s : 0.0;
  const double s = config_.blend_time_s > 0.0 ? std::clamp(blend_elapsed_s_ / config_.blend_time_s, 0.0, 1.0) : 1.0;
  const double w = s * s * (3.0 - 2.0 * s);
  walk_control::JointVector wanted{};
  for (std::size_t j = 0; j < wanted.size(); ++j)
    wanted[j] = blend_start_[j] + w * (last_solution_[j] - blend_start_[j]);

  const auto limited = limiter_.limit(wanted, dt_s);
  out.q_rad = limited.command_rad;
  if (limited.status == walk_control::LimiterStatus::kOk) last_output_ = limited.command_rad;
  out.position_clamped_mask = limited.position_clamped_mask;
  out.rate_limited_mask = limited.rate_limited_mask;
  if (limited.status != walk_control::LimiterStatus::kOk) {
    out.status = CommandStatus::kRejected;
  } else {
    out.status = placement_ok ? CommandStatus::kOk : CommandStatus::kPlacementFailed;
  }
  return out;
}

}  // namespace walk_commander
