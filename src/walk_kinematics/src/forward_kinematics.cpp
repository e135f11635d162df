#include "walk_kinematics/forward_kinematics.hpp"

namespace walk_kinematics {

ForwardKinematics::ForwardKinematics(const RobotModel& model)
    : model_(&model), world_T_frame_(static_cast<std::size_t>(model.frame_count()), Eigen::Isometry3d::Identity()) {
  for (int f = 0; f < model.frame_count(); ++f) {
    if (model.frame(f).mass_kg > 0.0) {
      massive_frames_.push_back(f);
    }
  }
}

void ForwardKinematics::update(const Eigen::Isometry3d& world_T_pelvis, const JointVector& q) {
  const std::vector<Frame>& frames = model_->frames();
  world_T_frame_[0] = world_T_pelvis;
  for (std::size_t f = 1; f < frames.size(); ++f) {
    const Frame& frame = frames[f];
    Eigen::Isometry3d& world_T_link = world_T_frame_[f];
    world_T_link = world_T_frame_[static_cast<std::size_t>(frame.parent)] * frame.parent_T_joint;
    if (frame.joint_index >= 0) {
      world_T_link.linear() = world_T_link.linear() * rotation_about(frame.axis_in_joint, q(frame.joint_index));
    }
  }
  Eigen::Vector3d weighted_sum = Eigen::Vector3d::Zero();
  for (const int f : massive_frames_) {
    const Frame& frame = frames[static_cast<std::size_t>(f)];
    weighted_sum += frame.mass_kg * (world_T_frame_[static_cast<std::size_t>(f)] * frame.com_in_frame);
  }
  com_in_world_ = weighted_sum / model_->total_mass_kg();
}

}  // namespace walk_kinematics
