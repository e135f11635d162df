#pragma once
// Measured CoM and ankle poses in world, from sensors only (never ground truth): forward kinematics of
// the encoder angles, the pelvis orientation from the IMU, and the pelvis position anchored so that the
// supporting foot (both feet's mean in double support) is where the plan put it. Leg-odometry in its
// simplest form: it drifts with foot slip, which the planned anchor resets every step.
//
// Deflection (optional: joint_stiffness non-zero): the legs' links and connections deflect under load out
// of the encoders' view (the stance hip's roll by 1.5-2 deg), which put the kinematic CoM 2-4 cm off
// sideways in single support (docs/decisions.md, "Step adjustment"). Given the joints' identified stiffness,
// each loaded leg's joint torques from its ankle F/T, tau = J^T w (the ground's wrench at the ankle), plus
// the weight of the links beyond each joint (the hanging swing leg's hip deflects under it too), add
// tau / k to the encoder angles before the kinematics. Inertial loads are neglected.
#include <vector>

#include <Eigen/Geometry>

#include "walk_control/foot.hpp"
#include "walk_kinematics/forward_kinematics.hpp"

namespace walk_controllers {

struct KinematicInput {
  walk_kinematics::JointVector q_rad = walk_kinematics::JointVector::Zero();
  Eigen::Quaterniond pelvis_orientation_in_world = Eigen::Quaterniond::Identity();  // IMU
  walk_control::Support support = walk_control::Support::kDouble;
  walk_control::PerFoot<Eigen::Vector3d> planned_ankle_in_world{};  // 0 right, 1 left
  /// The ground's wrench on each foot at its ankle origin, ankle axes (F/T), for the deflection.
  walk_control::PerFoot<Eigen::Vector3d> ankle_force_n{};
  walk_control::PerFoot<Eigen::Vector3d> ankle_moment_nm{};
};

struct KinematicEstimate {
  Eigen::Vector3d com_in_world = Eigen::Vector3d::Zero();
  walk_control::PerFoot<Eigen::Isometry3d> ankle_in_world{};
  Eigen::Isometry3d world_T_pelvis = Eigen::Isometry3d::Identity();
};

class KinematicStateEstimator {
 public:
  /// joint_stiffness_nm_per_rad: per joint, 0 = rigid (no deflection added).
  explicit KinematicStateEstimator(
      const walk_kinematics::RobotModel& model,
      const walk_kinematics::JointVector& joint_stiffness_nm_per_rad = walk_kinematics::JointVector::Zero());
  KinematicEstimate estimate(const KinematicInput& input);
  /// The legs' deflection alone, without the pose: (J^T w + the links' weight) / k per joint [rad].
  walk_kinematics::JointVector deflection(const KinematicInput& input);
  /// The deflection added to the encoder angles in the last estimate() [rad].
  const walk_kinematics::JointVector& deflection_rad() const { return deflection_rad_; }

 private:
  /// Above this F/T normal force a leg is loaded and its deflection is computed [N].
  static constexpr double kLoadedAbove_n = 30.0;

  /// The torque of the links' weight beyond each joint about its axis [N m], at the encoder angles.
  walk_kinematics::JointVector weight_torque_nm(const KinematicInput& input);

  const walk_kinematics::RobotModel& model_;
  walk_kinematics::ForwardKinematics fk_;
  std::vector<std::vector<int>> frames_beyond_joint_;  ///< per actuated joint: its child frame's subtree
  walk_kinematics::JointVector stiffness_;
  walk_kinematics::JointVector deflection_rad_ = walk_kinematics::JointVector::Zero();
};

}  // namespace walk_controllers
