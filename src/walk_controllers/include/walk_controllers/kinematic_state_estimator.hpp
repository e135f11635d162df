#pragma once
// Measured CoM and ankle poses in world, from sensors only (never ground truth): forward kinematics of
// the encoder angles, the pelvis orientation from the IMU, and the pelvis position anchored so that the
// supporting foot (both feet's mean in double support) is where the plan put it. Leg-odometry in its
// simplest form: it drifts with foot slip, which the planned anchor resets every step.
#include <Eigen/Geometry>

#include "walk_control/foot.hpp"
#include "walk_kinematics/forward_kinematics.hpp"

namespace walk_controllers {

struct KinematicInput {
  walk_kinematics::JointVector q_rad = walk_kinematics::JointVector::Zero();
  Eigen::Quaterniond pelvis_orientation_in_world = Eigen::Quaterniond::Identity();  // IMU
  walk_control::Support support = walk_control::Support::kDouble;
  walk_control::PerFoot<Eigen::Vector3d> planned_ankle_in_world{};  // 0 right, 1 left
};

struct KinematicEstimate {
  Eigen::Vector3d com_in_world = Eigen::Vector3d::Zero();
  walk_control::PerFoot<Eigen::Isometry3d> ankle_in_world{};
  Eigen::Isometry3d world_T_pelvis = Eigen::Isometry3d::Identity();
};

class KinematicStateEstimator {
 public:
  explicit KinematicStateEstimator(const walk_kinematics::RobotModel& model);
  KinematicEstimate estimate(const KinematicInput& input);

 private:
  const walk_kinematics::RobotModel& model_;
  walk_kinematics::ForwardKinematics fk_;
};

}  // namespace walk_controllers
