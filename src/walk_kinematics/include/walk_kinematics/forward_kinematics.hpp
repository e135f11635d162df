#pragma once
// Whole-body forward kinematics and centre of mass from a floating-base pose and 12 joint angles.

#include "walk_kinematics/robot_model.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace walk_kinematics {

/// Computes world poses of every frame of a RobotModel in one parents-first pass, and the whole-body CoM
/// c = sum_i m_i (world_T_i * com_i) / sum_i m_i. Buffers are sized at construction: update() does not
/// allocate. The model must outlive this object.
class ForwardKinematics {
 public:
  explicit ForwardKinematics(const RobotModel& model);

  void update(const Eigen::Isometry3d& world_T_pelvis, const JointVector& q);

  /// Pose of a frame in world after the last update().
  const Eigen::Isometry3d& world_pose(int frame_index) const {
    return world_T_frame_[static_cast<std::size_t>(frame_index)];
  }
  /// Whole-body centre of mass in world after the last update().
  const Eigen::Vector3d& com_in_world() const { return com_in_world_; }

 private:
  const RobotModel* model_;
  std::vector<Eigen::Isometry3d> world_T_frame_;
  std::vector<int> massive_frames_;
  Eigen::Vector3d com_in_world_ = Eigen::Vector3d::Zero();
};

}  // namespace walk_kinematics
