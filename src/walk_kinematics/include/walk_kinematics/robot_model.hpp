#pragma once
// Kinematic and inertial description of the robot, loaded once from the URDF (config/robot/surena_v.urdf).

#include "walk_kinematics/joint_layout.hpp"
#include "walk_kinematics/leg_chain.hpp"

#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace walk_kinematics {

struct JointLimits {
  double lower_rad = 0.0;
  double upper_rad = 0.0;
  double velocity_rad_s = 0.0;
  double effort_nm = 0.0;
};

/// Every URDF link is a frame. Frames are stored parents-first, so a single forward pass computes all poses.
struct Frame {
  std::string name;
  int parent = -1;                                                   ///< -1 only for the root (pelvis)
  Eigen::Isometry3d parent_T_joint = Eigen::Isometry3d::Identity();  ///< URDF joint origin
  Eigen::Vector3d axis_in_joint = Eigen::Vector3d::UnitZ();          ///< unit axis, revolute only
  int joint_index = -1;                                              ///< 0..11 for the actuated joints, -1 for fixed
  double mass_kg = 0.0;
  Eigen::Vector3d com_in_frame = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_at_com_in_frame = Eigen::Matrix3d::Zero();  ///< [kg m^2]
  /// The link's collision boxes (the soles), axis-aligned in the frame: centre and full size [m].
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> collision_boxes;
};

/// Loads and validates the URDF: the 12 joints of docs/conventions.md with their names, order, revolute
/// type and a serial chain per leg from `pelvis` to `<prefix>foot`; the fixed frames sole, ft, bump A..D
/// per foot and imu; physically valid inertials. Throws std::runtime_error naming the file and what is
/// wrong (configuration time only).
class RobotModel {
 public:
  static RobotModel load_urdf_file(const std::string& urdf_path);

  int frame_count() const { return static_cast<int>(frames_.size()); }
  const Frame& frame(int index) const { return frames_.at(static_cast<std::size_t>(index)); }
  const std::vector<Frame>& frames() const { return frames_; }
  std::optional<int> find_frame(const std::string& name) const;
  /// Like find_frame, but throws std::runtime_error naming the frame and the file when it is absent.
  int require_frame(const std::string& name) const;

  const JointLimits& joint_limits(int joint_index) const { return limits_.at(static_cast<std::size_t>(joint_index)); }
  /// Frame index of the child link of each actuated joint (the link the joint moves).
  int joint_child_frame(int joint_index) const { return joint_child_frame_.at(static_cast<std::size_t>(joint_index)); }
  const LegChain& leg_chain(Foot leg) const { return leg_chains_[index(leg)]; }
  /// Frame index of the foot link (ankle frame) of a leg.
  int foot_frame(Foot leg) const { return foot_frame_[index(leg)]; }
  double total_mass_kg() const { return total_mass_kg_; }
  const std::string& source_path() const { return source_path_; }

 private:
  friend class RobotModelBuilder;
  std::string source_path_;
  std::vector<Frame> frames_;
  std::array<JointLimits, kJointCount> limits_{};
  std::array<int, kJointCount> joint_child_frame_{};
  std::array<LegChain, 2> leg_chains_{};
  std::array<int, 2> foot_frame_{};
  double total_mass_kg_ = 0.0;
};

}  // namespace walk_kinematics
