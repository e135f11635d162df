#include "walk_kinematics/whole_body_placement.hpp"

#include <cmath>

#include "walk_kinematics/soft_reach.hpp"

namespace walk_kinematics {

namespace {
constexpr double kNominalLegExtension = 0.9;  // ankle at 90 % of full leg length below the hip: knees bent
constexpr double kDifferenceStepM = 1e-4;
constexpr double kMinJacobianDeterminant = 1e-6;
}  // namespace

WholeBodyPlacement::WholeBodyPlacement(const RobotModel& model) : WholeBodyPlacement(model, Options{}) {}

WholeBodyPlacement::WholeBodyPlacement(const RobotModel& model, const Options& options)
    : options_(options), leg_ik_(model), fk_(model) {
  measure_nominal_stance(model);
  reset();
}

void WholeBodyPlacement::measure_nominal_stance(const RobotModel& model) {
  // Pelvis upright at the world origin; each ankle straight under its hip, raised so the knees bend.
  fk_.update(Eigen::Isometry3d::Identity(), JointVector::Zero());
  const double raise_m = (1.0 - kNominalLegExtension) * (leg_ik_.thigh_length_m() + leg_ik_.shank_length_m());
  PlacementInput stance;
  stance.right_ankle_in_world = fk_.world_pose(model.foot_frame(Foot::kRight));
  stance.left_ankle_in_world = fk_.world_pose(model.foot_frame(Foot::kLeft));
  stance.right_ankle_in_world.translation().z() += raise_m;
  stance.left_ankle_in_world.translation().z() += raise_m;

  PlacementOutput scratch;
  const Eigen::Vector3d pelvis = Eigen::Vector3d::Zero();
  nominal_pelvis_minus_com_in_pelvis_ = pelvis - evaluate(stance, pelvis, scratch);
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d step = kDifferenceStepM * Eigen::Vector3d::Unit(axis);
    const Eigen::Vector3d com_plus = evaluate(stance, pelvis + step, scratch);
    const Eigen::Vector3d com_minus = evaluate(stance, pelvis - step, scratch);
    nominal_dcom_dpelvis_.col(axis) = (com_plus - com_minus) / (2.0 * kDifferenceStepM);
  }
}

Eigen::Vector3d WholeBodyPlacement::evaluate(const PlacementInput& input, const Eigen::Vector3d& pelvis_in_world,
                                             PlacementOutput& output) {
  output.world_T_pelvis.linear() = input.pelvis_rotation_in_world;
  output.world_T_pelvis.translation() = pelvis_in_world;
  const Eigen::Isometry3d pelvis_T_world = output.world_T_pelvis.inverse(Eigen::Isometry);
  output.right_leg = solve_leg(Foot::kRight, pelvis_T_world * input.right_ankle_in_world, output.reach_shortened_m[0]);
  output.left_leg = solve_leg(Foot::kLeft, pelvis_T_world * input.left_ankle_in_world, output.reach_shortened_m[1]);
  output.q.segment<kLegJointCount>(first_joint_of(Foot::kRight)) = output.right_leg.q;
  output.q.segment<kLegJointCount>(first_joint_of(Foot::kLeft)) = output.left_leg.q;
  fk_.update(output.world_T_pelvis, output.q);
  return fk_.com_in_world();
}

LegIkResult WholeBodyPlacement::solve_leg(Foot leg, const Eigen::Isometry3d& ankle_in_pelvis,
                                          double& shortened_m) const {
  const double full_reach_m = leg_ik_.thigh_length_m() + leg_ik_.shank_length_m();
  return leg_ik_.solve(leg, soften_reach(ankle_in_pelvis, leg_ik_.hip_in_pelvis(leg), full_reach_m,
                                         options_.soft_reach_band_m, shortened_m));
}

PlacementOutput WholeBodyPlacement::solve(const PlacementInput& input) {
  const Eigen::Matrix3d& rotation = input.pelvis_rotation_in_world;
  PlacementOutput output;
  Eigen::Vector3d pelvis = input.com_in_world + rotation * pelvis_minus_com_in_pelvis_;
  const Eigen::Matrix3d nominal_jacobian = rotation * nominal_dcom_dpelvis_ * rotation.transpose();
  Eigen::Matrix3d jacobian = nominal_jacobian;
  Eigen::Vector3d error = input.com_in_world - evaluate(input, pelvis, output);
  while (error.norm() >= options_.tolerance_m && output.iterations < options_.max_iterations) {
    if (std::abs(jacobian.determinant()) < kMinJacobianDeterminant) {
      jacobian = nominal_jacobian;
    }
    const Eigen::Vector3d step = jacobian.inverse() * error;
    pelvis += step;
    const Eigen::Vector3d next_error = input.com_in_world - evaluate(input, pelvis, output);
    // Broyden's update: make the Jacobian reproduce the CoM change just observed along `step`.
    const Eigen::Vector3d com_change = error - next_error;
    jacobian += (com_change - jacobian * step) * step.transpose() / step.squaredNorm();
    error = next_error;
    ++output.iterations;
  }
  output.com_error_m = error.norm();
  const bool legs_ok = output.right_leg.status == LegIkStatus::kOk && output.left_leg.status == LegIkStatus::kOk;
  if (!legs_ok) {
    output.status = PlacementStatus::kLegIkFailed;
  } else if (output.com_error_m >= options_.tolerance_m) {
    output.status = PlacementStatus::kNotConverged;
  } else {
    output.status = PlacementStatus::kOk;
    pelvis_minus_com_in_pelvis_ = rotation.transpose() * (pelvis - input.com_in_world);
  }
  return output;
}

}  // namespace walk_kinematics
