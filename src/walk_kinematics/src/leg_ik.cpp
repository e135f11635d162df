#include "walk_kinematics/leg_ik.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace walk_kinematics {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kReachSlackM = 1e-9;  // round-off slack on the reach test only
constexpr double kNewtonDampingSq = 1e-12;

double wrap_to_pi(double angle_rad) { return std::remainder(angle_rad, 2.0 * kPi); }

void measure_residual(const LegChain& chain, const Eigen::Isometry3d& target, LegIkResult& result,
                      Vector6d& error_in_pelvis) {
  const Eigen::Isometry3d reached = ankle_in_pelvis(chain, result.q);
  const Eigen::AngleAxisd rotation_error(target.linear() * reached.linear().transpose());
  error_in_pelvis.head<3>() = target.translation() - reached.translation();
  error_in_pelvis.tail<3>() = rotation_error.angle() * rotation_error.axis();
  result.position_residual_m = error_in_pelvis.head<3>().norm();
  result.orientation_residual_rad = std::abs(rotation_error.angle());
}

}  // namespace

LegIk::LegIk(const RobotModel& model) : LegIk(model, Options{}) {}

LegIk::LegIk(const RobotModel& model, const Options& options) : options_(options) {
  for (const Foot leg : {Foot::kRight, Foot::kLeft}) {
    LegData& data = legs_[index(leg)];
    data.chain = model.leg_chain(leg);
    // Ideal geometry: the hip axes meet at the sum of the yaw, roll and pitch joint offsets.
    data.hip_in_pelvis = data.chain.parent_T_joint[kHipYaw].translation() +
                         data.chain.parent_T_joint[kHipRoll].translation() +
                         data.chain.parent_T_joint[kHipPitch].translation();
    for (int k = 0; k < kLegJointCount; ++k) {
      const JointLimits& limits = model.joint_limits(first_joint_of(leg) + k);
      data.lower_rad[static_cast<std::size_t>(k)] = limits.lower_rad;
      data.upper_rad[static_cast<std::size_t>(k)] = limits.upper_rad;
    }
  }
  thigh_m_ = legs_[0].chain.parent_T_joint[kKnee].translation().norm();
  shank_m_ = legs_[0].chain.parent_T_joint[kAnklePitch].translation().norm();
}

LegIkResult LegIk::solve(Foot leg, const Eigen::Isometry3d& ankle_in_pelvis) const {
  const LegData& data = legs_[index(leg)];
  LegIkResult result;
  bool reachable = true;
  result.q = analytic_solution(data, ankle_in_pelvis, reachable);
  if (!reachable) {
    Vector6d error;
    measure_residual(data.chain, ankle_in_pelvis, result, error);
    result.status = LegIkStatus::kUnreachable;
    return result;
  }
  refine_with_newton(data, ankle_in_pelvis, result);
  check_limits(data, result);
  return result;
}

LegJointVector LegIk::analytic_solution(const LegData& leg, const Eigen::Isometry3d& ankle_in_pelvis,
                                        bool& reachable) const {
  const Eigen::Matrix3d& rotation = ankle_in_pelvis.linear();
  const Eigen::Vector3d hip_in_ankle = rotation.transpose() * (leg.hip_in_pelvis - ankle_in_pelvis.translation());
  const double a = thigh_m_;
  const double b = shank_m_;
  const double distance = hip_in_ankle.norm();
  reachable = distance <= a + b + kReachSlackM && distance >= std::abs(a - b) - kReachSlackM;
  // Clamping the cosine is a geometric guard: out of reach gives the straight (or folded) leg, flagged above.
  const double cos_inner = std::clamp((a * a + b * b - distance * distance) / (2.0 * a * b), -1.0, 1.0);

  LegJointVector q;
  q(kKnee) = kPi - std::acos(cos_inner);
  q(kAnkleRoll) = std::atan2(hip_in_ankle.y(), hip_in_ankle.z());
  q(kAnklePitch) = std::atan2(-a * std::sin(q(kKnee)), a * std::cos(q(kKnee)) + b) -
                   std::atan2(hip_in_ankle.x(), std::hypot(hip_in_ankle.y(), hip_in_ankle.z()));
  const Eigen::Matrix3d hip_rotation = rotation * rotation_about(Eigen::Vector3d::UnitX(), -q(kAnkleRoll)) *
                                       rotation_about(Eigen::Vector3d::UnitY(), -(q(kKnee) + q(kAnklePitch)));
  // hip_rotation = Rz(yaw) Rx(roll) Ry(pitch)
  q(kHipRoll) = std::asin(std::clamp(hip_rotation(2, 1), -1.0, 1.0));
  q(kHipYaw) = std::atan2(-hip_rotation(0, 1), hip_rotation(1, 1));
  q(kHipPitch) = std::atan2(-hip_rotation(2, 0), hip_rotation(2, 2));
  return q;
}

void LegIk::refine_with_newton(const LegData& leg, const Eigen::Isometry3d& target, LegIkResult& result) const {
  Vector6d error;
  measure_residual(leg.chain, target, result, error);
  for (int iteration = 0; iteration < options_.max_newton_iterations; ++iteration) {
    if (result.position_residual_m < options_.tolerance_m && result.orientation_residual_rad < options_.tolerance_m) {
      return;
    }
    const Matrix6d jacobian = ankle_jacobian_in_pelvis(leg.chain, result.q);
    const Matrix6d damped = jacobian * jacobian.transpose() + kNewtonDampingSq * Matrix6d::Identity();
    result.q += jacobian.transpose() * damped.ldlt().solve(error);
    for (int k = 0; k < kLegJointCount; ++k) {
      result.q(k) = wrap_to_pi(result.q(k));
    }
    measure_residual(leg.chain, target, result, error);
  }
}

void LegIk::check_limits(const LegData& leg, LegIkResult& result) const {
  for (int k = 0; k < kLegJointCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (result.q(k) < leg.lower_rad[i] - options_.limit_tolerance_rad ||
        result.q(k) > leg.upper_rad[i] + options_.limit_tolerance_rad) {
      result.status = LegIkStatus::kJointLimit;
      result.joint = k;
      return;
    }
  }
  result.status = LegIkStatus::kOk;
}

}  // namespace walk_kinematics
