#include "walk_viz/frame_tree.hpp"

namespace walk_viz {

FrameTree::FrameTree(const walk_kinematics::RobotModel& model, const std::string& prefix) : model_(model), fk_(model) {
  transforms_.reserve(static_cast<std::size_t>(model.frame_count()));
  for (const auto& frame : model.frames()) {
    const std::string parent = frame.parent < 0 ? kWorldFrame : prefix + model.frame(frame.parent).name;
    transforms_.push_back({parent, prefix + frame.name, Eigen::Isometry3d::Identity()});
  }
}

void FrameTree::update(const Eigen::Isometry3d& world_T_pelvis, const walk_kinematics::JointVector& q_rad) {
  fk_.update(world_T_pelvis, q_rad);
  for (int i = 0; i < model_.frame_count(); ++i) {
    const int parent = model_.frame(i).parent;
    transforms_[static_cast<std::size_t>(i)].parent_T_child =
        parent < 0 ? fk_.world_pose(i) : fk_.world_pose(parent).inverse() * fk_.world_pose(i);
  }
}

}  // namespace walk_viz
