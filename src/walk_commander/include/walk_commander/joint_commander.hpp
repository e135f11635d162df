#pragma once
// The IK / joint commander's core: a corrected gait target in, 12 joint position targets out.
//
//   1. pelvis placement: the pelvis (yaw between the feet, pitch from config) is placed so that the whole-body
//      CoM, legs from IK, is at the target CoM (the legs are about 15 kg each: pelvis != CoM);
//   2. leg IK for both ankle poses relative to the pelvis, each pulled back smoothly when it nears full
//      leg reach (soft_reach_band_m: no straight-knee snap); a layers' lift that would take a hip past
//      its flexion limit is given up as far as needed (lift_yields_to_hip_limit), so the clamp does not
//      cost the step length; a leg at a joint limit or out of reach keeps the IK's best joints, clamped
//      to the limits by step 4, and is reported;
//   3. start-up blend: from the measured joints at reset() to the IK solution over blend_time_s, so the
//      first command never jumps;
//   4. joint position and velocity limits; a NaN never leaves (walk_control::JointCommandLimiter).
// No I/O, no allocation per compute().
#include <array>

#include "walk_commander/gait_target.hpp"
#include "walk_control/joint_command_limiter.hpp"
#include "walk_kinematics/robot_model.hpp"
#include "walk_kinematics/whole_body_placement.hpp"

namespace walk_commander {

struct CommanderConfig {
  double blend_time_s = 1.0;          // start-up blend from the measured pose [s]
  double velocity_limit_scale = 1.0;  // fraction of the URDF joint velocity limits, (0, 1]
  // Constant pelvis pitch about its y axis (+ = leaning forward). A backward lean moves every hip
  // pitch towards extension, away from the -30.5 deg flexion limit a lower CoM runs into.
  double pelvis_pitch_rad = 0.0;
  // > 0: ankle targets near full leg reach are pulled back within this band (no straight-knee snap).
  // 4 mm is the measured best (docs/decisions.md, commander); config/control/commander.yaml says so too.
  double soft_reach_band_m = 0.004;
  // A layers' lift that would take a hip past its flexion limit is given up, as far as needed, before
  // the step length is (the limiter's clamp of the hip would otherwise leave the foot behind its target).
  bool lift_yields_to_hip_limit = true;
};

enum class CommandStatus {
  kOk,
  kPlacementFailed,  // IK at a joint limit / out of reach, or CoM not reached: best joints, clamped
  kRejected,         // non-finite target or dt: previous command held
  kNotReset,         // reset() was never called: no command exists yet
};
const char* to_string(CommandStatus status);

struct CommandOutput {
  walk_control::JointVector q_rad{};
  CommandStatus status = CommandStatus::kNotReset;
  std::uint16_t position_clamped_mask = 0;
  std::uint16_t rate_limited_mask = 0;
  double com_error_m = 0.0;
  int limited_joint = -1;                   // on kPlacementFailed: the first joint (0-11) at a limit, -1: out of reach
  std::array<double, 2> lift_given_up_m{};  // right, left: of the layers' lift (lift_yields_to_hip_limit)
  Eigen::Isometry3d world_T_pelvis = Eigen::Isometry3d::Identity();
};

class JointCommander {
 public:
  JointCommander(const walk_kinematics::RobotModel& model, const CommanderConfig& config);

  // Starts from the measured joint positions (activation): the blend restarts from them.
  void reset(const walk_control::JointVector& measured_q_rad);
  CommandOutput compute(const GaitTarget& target, double dt_s);

  const walk_control::LimiterCounters& limiter_counters() const { return limiter_.counters(); }
  std::uint64_t placement_failures() const { return placement_failures_; }

 private:
  static walk_control::JointLimits limits_from(const walk_kinematics::RobotModel& model, double velocity_scale);
  walk_kinematics::PlacementOutput place(const GaitTarget& target, std::array<double, 2>& lift_given_up_m);
  walk_kinematics::PlacementOutput solve(const GaitTarget& target, const std::array<double, 2>& lowered_m);
  bool hip_past_flexion_limit(const walk_kinematics::PlacementOutput& placed, std::size_t leg) const;

  CommanderConfig config_;
  walk_kinematics::WholeBodyPlacement placement_;
  walk_control::JointCommandLimiter limiter_;
  std::array<double, 2> hip_pitch_lower_rad_{};  // right, left: the flexion limits (URDF)
  walk_control::JointVector blend_start_{};
  walk_control::JointVector last_solution_{};
  walk_control::JointVector last_output_{};
  double blend_elapsed_s_ = 0.0;
  bool has_solution_ = false;
  std::uint64_t placement_failures_ = 0;
};

}  // namespace walk_commander
