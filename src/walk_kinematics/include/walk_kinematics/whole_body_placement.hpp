#pragma once
// Pelvis placement so that the whole-body CoM (legs from IK) is at the planned CoM.

#include "walk_kinematics/forward_kinematics.hpp"
#include "walk_kinematics/leg_ik.hpp"

#include <Eigen/Geometry>

namespace walk_kinematics {

struct PlacementInput {
  Eigen::Vector3d com_in_world = Eigen::Vector3d::Zero();  ///< desired whole-body CoM
  Eigen::Isometry3d right_ankle_in_world = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d left_ankle_in_world = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d pelvis_rotation_in_world = Eigen::Matrix3d::Identity();
};

enum class PlacementStatus {
  kOk,            ///< CoM error below tolerance and both legs' IK ok
  kLegIkFailed,   ///< converged or not, a leg's IK is unreachable or out of limits: see right_leg / left_leg
  kNotConverged,  ///< legs fine but the CoM error is still above tolerance after max_iterations
};

struct PlacementOutput {
  PlacementStatus status = PlacementStatus::kOk;
  Eigen::Isometry3d world_T_pelvis = Eigen::Isometry3d::Identity();
  JointVector q = JointVector::Zero();  ///< right 0-5, left 6-11 (copied from the leg results)
  LegIkResult right_leg;
  LegIkResult left_leg;
  double com_error_m = 0.0;                  ///< |c_desired - c(q, world_T_pelvis)|
  double reach_shortened_m[2] = {0.0, 0.0};  ///< right, left: how far soft reach pulled each ankle back
  int iterations = 0;
};

/// Solves c(p) = c_desired for the pelvis position p, with feet and pelvis orientation given; the legs
/// (about 15 kg each against a 13 kg pelvis, design-brief.md section 2) make the pelvis differ from the
/// CoM. Quasi-Newton (Broyden) iteration on the 3x3 map p -> c, starting from the previous call's
/// pelvis-minus-CoM offset and a Jacobian dc/dp measured once at construction in a nominal stance.
/// Allocation-free per call; keeps only the warm-start offset as state.
class WholeBodyPlacement {
 public:
  struct Options {
    double tolerance_m = 1e-9;
    int max_iterations = 20;
    /// > 0: ankle targets within 2 bands of full leg reach are pulled back smoothly (soft_reach.hpp),
    /// so a knee never snaps straight; 0: exact targets, the IK reports them unreachable.
    double soft_reach_band_m = 0.0;
  };

  explicit WholeBodyPlacement(const RobotModel& model);
  WholeBodyPlacement(const RobotModel& model, const Options& options);

  PlacementOutput solve(const PlacementInput& input);
  /// Forget the warm start (use the nominal-stance offset again).
  void reset() { pelvis_minus_com_in_pelvis_ = nominal_pelvis_minus_com_in_pelvis_; }

 private:
  /// IK of both legs and FK + CoM for a pelvis position; returns the CoM in world.
  Eigen::Vector3d evaluate(const PlacementInput& input, const Eigen::Vector3d& pelvis_in_world,
                           PlacementOutput& output);
  void measure_nominal_stance(const RobotModel& model);
  LegIkResult solve_leg(Foot leg, const Eigen::Isometry3d& ankle_in_pelvis, double& shortened_m) const;

  Options options_;
  LegIk leg_ik_;
  ForwardKinematics fk_;
  Eigen::Matrix3d nominal_dcom_dpelvis_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d nominal_pelvis_minus_com_in_pelvis_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d pelvis_minus_com_in_pelvis_ = Eigen::Vector3d::Zero();
};

}  // namespace walk_kinematics
