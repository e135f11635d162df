#include "walk_viz/frame_tree.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace {

const walk_kinematics::RobotModel& model() {
  static const auto m = walk_kinematics::RobotModel::load_urdf_file(WALK_SOURCE_ROOT "/config/robot/surena_v.urdf");
  return m;
}

// Chains the published transforms from "world" down to `frame`, the way a viewer's transform tree does.
Eigen::Isometry3d world_pose(const std::vector<walk_viz::LinkTransform>& transforms, const std::string& frame) {
  std::map<std::string, const walk_viz::LinkTransform*> by_child;
  for (const auto& t : transforms) by_child[t.child_frame] = &t;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (std::string f = frame; f != walk_viz::FrameTree::kWorldFrame;) {
    const auto* t = by_child.at(f);
    pose = t->parent_T_child * pose;
    f = t->parent_frame;
  }
  return pose;
}

TEST(FrameTree, ChainedTransformsGiveTheForwardKinematicsOfEveryLink) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-0.3, 0.3);
  walk_kinematics::JointVector q;
  for (int j = 0; j < walk_kinematics::kJointCount; ++j) q(j) = angle(rng);
  Eigen::Isometry3d world_T_pelvis = Eigen::Isometry3d::Identity();
  world_T_pelvis.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  world_T_pelvis.translation() = Eigen::Vector3d(0.4, -0.1, 0.8);

  walk_viz::FrameTree tree(model(), "");
  tree.update(world_T_pelvis, q);
  walk_kinematics::ForwardKinematics fk(model());
  fk.update(world_T_pelvis, q);
  ASSERT_EQ(tree.transforms().size(), static_cast<std::size_t>(model().frame_count()));
  for (int i = 0; i < model().frame_count(); ++i) {
    const auto& name = model().frame(i).name;
    EXPECT_TRUE(world_pose(tree.transforms(), name).isApprox(fk.world_pose(i), 1e-12)) << name;
  }
}

TEST(FrameTree, PrefixNamesEveryFrameButTheWorld) {
  walk_viz::FrameTree tree(model(), "estimated/");
  tree.update(Eigen::Isometry3d::Identity(), walk_kinematics::JointVector::Zero());
  const auto& first = tree.transforms().front();
  EXPECT_EQ(first.parent_frame, "world");
  EXPECT_EQ(first.child_frame, "estimated/pelvis");
  for (const auto& t : tree.transforms()) {
    EXPECT_EQ(t.child_frame.rfind("estimated/", 0), 0u) << t.child_frame;
    if (&t != &first) EXPECT_EQ(t.parent_frame.rfind("estimated/", 0), 0u) << t.parent_frame;
  }
}

}  // namespace
