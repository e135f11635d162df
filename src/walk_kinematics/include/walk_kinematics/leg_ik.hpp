#pragma once
// Analytic inverse kinematics of one Surena V leg: yaw-roll-pitch hip, pitch knee, pitch-roll ankle.

#include "walk_kinematics/leg_chain.hpp"
#include "walk_kinematics/robot_model.hpp"

#include <Eigen/Geometry>

#include <array>

namespace walk_kinematics {

enum class LegIkStatus {
  kOk,           ///< solution within limits, residual below tolerance
  kUnreachable,  ///< hip-ankle distance outside [|thigh - shank|, thigh + shank]; q points the leg at the target
  kJointLimit,   ///< exact solution exists but `joint` is outside its position range; q is NOT clamped
};

struct LegIkResult {
  LegIkStatus status = LegIkStatus::kOk;
  int joint = -1;  ///< leg-local joint index (LegJoint) of the first limit violation, -1 if none
  LegJointVector q = LegJointVector::Zero();
  double position_residual_m = 0.0;       ///< |p_target - p_fk(q)|
  double orientation_residual_rad = 0.0;  ///< angle of R_target^T R_fk(q)
};

/// Closed-form IK in the style of Kajita et al., "Introduction to Humanoid Robotics" (2014), sec. 2.5,
/// adapted to the hip order yaw (z), roll (x), pitch (y):
///   r = R^T (p_hip - p_ankle), C = |r|
///   knee        = pi - acos((a^2 + b^2 - C^2) / (2 a b))          (knee-positive branch)
///   ankle_roll  = atan2(r_y, r_z)
///   ankle_pitch = atan2(-a sin(knee), a cos(knee) + b) - atan2(r_x, sqrt(r_y^2 + r_z^2))
///   R_hip = R Rx(ankle_roll)^T Ry(knee + ankle_pitch)^T = Rz(yaw) Rx(roll) Ry(pitch)
/// with a = thigh, b = shank. It is exact when the URDF has that ideal geometry (ours does); otherwise
/// damped Newton steps on the true chain remove the residual. Allocation-free; never clamps a joint.
class LegIk {
 public:
  struct Options {
    double tolerance_m = 1e-10;         ///< Newton stops when position and orientation errors are below
    double limit_tolerance_rad = 1e-9;  ///< slack on joint ranges for round-off only
    int max_newton_iterations = 10;
  };

  explicit LegIk(const RobotModel& model);
  LegIk(const RobotModel& model, const Options& options);

  LegIkResult solve(Foot leg, const Eigen::Isometry3d& ankle_in_pelvis) const;

  double thigh_length_m() const { return thigh_m_; }
  /// The point the hip axes meet (the hip-ankle distance is measured from it), pelvis frame.
  const Eigen::Vector3d& hip_in_pelvis(Foot leg) const { return legs_[index(leg)].hip_in_pelvis; }
  double shank_length_m() const { return shank_m_; }

 private:
  struct LegData {
    LegChain chain;
    Eigen::Vector3d hip_in_pelvis = Eigen::Vector3d::Zero();
    std::array<double, kLegJointCount> lower_rad{};
    std::array<double, kLegJointCount> upper_rad{};
  };

  LegJointVector analytic_solution(const LegData& leg, const Eigen::Isometry3d& ankle_in_pelvis, bool& reachable) const;
  void refine_with_newton(const LegData& leg, const Eigen::Isometry3d& target, LegIkResult& result) const;
  void check_limits(const LegData& leg, LegIkResult& result) const;

  Options options_;
  std::array<LegData, 2> legs_{};
  double thigh_m_ = 0.0;
  double shank_m_ = 0.0;
};

}  // namespace walk_kinematics
