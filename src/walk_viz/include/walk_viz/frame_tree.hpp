#pragma once
// The robot's frame tree for a viewer: one transform per URDF link, parent link to child link, plus
// world to pelvis, from a floating-base pose and 12 joint angles (what ROS's robot_state_publisher
// does). The names are the URDF's, behind an optional prefix ("estimated/"), so that two trees (the
// simulator's truth and the robot's belief) can live in one viewer; "world" is never prefixed.
// No I/O; update() does not allocate.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "walk_kinematics/forward_kinematics.hpp"

namespace walk_viz {

struct LinkTransform {
  std::string parent_frame;
  std::string child_frame;
  Eigen::Isometry3d parent_T_child = Eigen::Isometry3d::Identity();
};

class FrameTree {
 public:
  static constexpr const char* kWorldFrame = "world";

  FrameTree(const walk_kinematics::RobotModel& model, const std::string& prefix);

  void update(const Eigen::Isometry3d& world_T_pelvis, const walk_kinematics::JointVector& q_rad);
  /// world -> pelvis first, then every other link, parents first.
  const std::vector<LinkTransform>& transforms() const { return transforms_; }

 private:
  const walk_kinematics::RobotModel& model_;
  walk_kinematics::ForwardKinematics fk_;
  std::vector<LinkTransform> transforms_;
};

}  // namespace walk_viz
