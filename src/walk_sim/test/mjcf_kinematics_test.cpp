// The MJCF built from the URDF reproduces the URDF's kinematics: MuJoCo's frames (mj_kinematics)
// equal the URDF chain composed by hand from urdfdom's joint origins and axes.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <map>
#include <random>

#include "walk_kinematics/forward_kinematics.hpp"

#include "test_support.hpp"
#include "walk_sim/simulation.hpp"

namespace walk_sim {
namespace {

/// Independent forward kinematics: T(link) = T(parent) * origin(joint) * rotation(axis, q).
class UrdfComposer {
 public:
  explicit UrdfComposer(urdf::ModelInterfaceSharedPtr model) : model_(std::move(model)) {}

  Eigen::Isometry3d link_in_world(const std::string& link, const Eigen::Isometry3d& base,
                                  const std::map<std::string, double>& q) const {
    Eigen::Isometry3d chain = Eigen::Isometry3d::Identity();
    for (auto l = model_->getLink(link); l->parent_joint; l = l->getParent()) {
      const urdf::Joint& j = *l->parent_joint;
      const auto& o = j.parent_to_joint_origin_transform;
      Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
      step.translate(Eigen::Vector3d(o.position.x, o.position.y, o.position.z));
      step.rotate(Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z));
      if (j.type != urdf::Joint::FIXED) {
        step.rotate(Eigen::AngleAxisd(q.at(j.name), Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z)));
      }
      chain = step * chain;
    }
    return base * chain;
  }

 private:
  urdf::ModelInterfaceSharedPtr model_;
};

Eigen::Vector3d site_position(const mjData* d, int site) {
  return Eigen::Vector3d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
}

Eigen::Matrix3d site_rotation(const mjData* d, int site) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r(i, k) = d->site_xmat[9 * site + 3 * i + k];
  return r;
}

// A random in-limit joint configuration and floating-base pose, set in MuJoCo and returned.
void set_random_state(const urdf::ModelInterface& urdf_model, const mjModel* m, mjData* d, std::mt19937& rng,
                      std::map<std::string, double>& q, Eigen::Isometry3d& base) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const char* name : kJointNames) {
    const auto limits = urdf_model.getJoint(name)->limits;
    const double mid = 0.5 * (limits->lower + limits->upper);
    const double half = 0.5 * (limits->upper - limits->lower);
    q[name] = mid + half * unit(rng);
    d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, name)]] = q[name];
  }
  const Eigen::Vector3d base_position(unit(rng), unit(rng), 1.0 + 0.2 * unit(rng));
  const Eigen::Quaterniond base_rotation =
      Eigen::Quaterniond(1.0, 0.3 * unit(rng), 0.3 * unit(rng), 0.3 * unit(rng)).normalized();
  for (int i = 0; i < 3; ++i) d->qpos[i] = base_position[i];
  d->qpos[3] = base_rotation.w();
  d->qpos[4] = base_rotation.x();
  d->qpos[5] = base_rotation.y();
  d->qpos[6] = base_rotation.z();
  mj_kinematics(m, d);
  mj_comPos(m, d);
  base = Eigen::Isometry3d::Identity();
  base.translate(base_position);
  base.rotate(base_rotation);
}

/// The simulator's model with a scratch mjData, and the URDF it was built from.
class MjcfKinematics : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(urdf_model); }
  void TearDown() override { mj_deleteData(d); }

  Simulation sim{test::urdf_path(), SimConfig{}};
  const mjModel* m = sim.model();
  mjData* d = mj_makeData(m);
  urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDFFile(test::urdf_path());
};

TEST_F(MjcfKinematics, SiteFramesMatchTheUrdfChainComposedByHand) {
  UrdfComposer composer(urdf_model);

  std::vector<std::string> frames = {kImuFrame};
  for (std::size_t f = 0; f < kFootCount; ++f) {
    frames.push_back(kSoleFrames[f]);
    frames.push_back(kFtFrames[f]);
    frames.push_back(kFootLinks[f]);
    for (const char* corner : kBumpFrames[f]) frames.push_back(corner);
  }
  std::mt19937 rng(42);
  double worst_position = 0.0, worst_rotation = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    std::map<std::string, double> q;
    Eigen::Isometry3d base;
    set_random_state(*urdf_model, m, d, rng, q, base);
    for (const std::string& frame : frames) {
      const int site = mj_name2id(m, mjOBJ_SITE, frame.c_str());
      ASSERT_GE(site, 0) << frame;
      const Eigen::Isometry3d expected = composer.link_in_world(frame, base, q);
      worst_position = std::max(worst_position, (site_position(d, site) - expected.translation()).norm());
      worst_rotation = std::max(worst_rotation, (site_rotation(d, site) - expected.rotation()).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst_position, 1e-9) << "metres";
  EXPECT_LT(worst_rotation, 1e-9) << "rotation matrix entries";
}

// The controllers' kinematics library (walk_kinematics, urdfdom + Eigen) against MuJoCo's own:
// frames and whole-body CoM for random configurations.
TEST_F(MjcfKinematics, ControllerKinematicsLibraryAgreesWithMujoco) {
  const auto model = walk_kinematics::RobotModel::load_urdf_file(test::urdf_path());
  walk_kinematics::ForwardKinematics fk(model);
  std::mt19937 rng(7);
  double worst_position = 0.0, worst_rotation = 0.0, worst_com = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    std::map<std::string, double> q;
    Eigen::Isometry3d base;
    set_random_state(*urdf_model, m, d, rng, q, base);
    walk_kinematics::JointVector joints;
    for (int j = 0; j < walk_kinematics::kJointCount; ++j) {
      joints(j) = q.at(std::string(walk_kinematics::kJointNames[static_cast<std::size_t>(j)]));
    }
    fk.update(base, joints);
    for (std::size_t f = 0; f < kFootCount; ++f) {
      for (const char* frame : {kSoleFrames[f], kFtFrames[f], kBumpFrames[f][0], kBumpFrames[f][2]}) {
        const int site = mj_name2id(m, mjOBJ_SITE, frame);
        const auto pose = fk.world_pose(model.require_frame(frame));
        worst_position = std::max(worst_position, (site_position(d, site) - pose.translation()).norm());
        worst_rotation = std::max(worst_rotation, (site_rotation(d, site) - pose.rotation()).cwiseAbs().maxCoeff());
      }
    }
    const int pelvis = mj_name2id(m, mjOBJ_BODY, "pelvis");
    const Eigen::Vector3d mujoco_com(d->subtree_com[3 * pelvis], d->subtree_com[3 * pelvis + 1],
                                     d->subtree_com[3 * pelvis + 2]);
    worst_com = std::max(worst_com, (mujoco_com - fk.com_in_world()).norm());
  }
  EXPECT_LT(worst_position, 1e-9) << "metres";
  EXPECT_LT(worst_rotation, 1e-9) << "rotation matrix entries";
  EXPECT_LT(worst_com, 1e-9) << "metres";
}

TEST_F(MjcfKinematics, MassesAndJointLimitsComeFromTheUrdf) {
  for (const char* name : kJointNames) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name);
    ASSERT_GE(j, 0) << name;
    EXPECT_EQ(m->jnt_limited[j], 1) << name;
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * j], urdf_model->getJoint(name)->limits->lower) << name;
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * j + 1], urdf_model->getJoint(name)->limits->upper) << name;
    const auto child = urdf_model->getLink(urdf_model->getJoint(name)->child_link_name);
    EXPECT_DOUBLE_EQ(m->body_mass[m->jnt_bodyid[j]], child->inertial->mass) << name;
  }
}

// Which degrees of freedom are actuated and which are compliant: every URDF joint is a hinge driven
// by its actuator and read by its encoder; hip roll, hip pitch, knee and ankle pitch also have an
// unactuated spring hinge on the same axis in the same body (the structural compliance).
TEST_F(MjcfKinematics, EachCompliantJointHasASpringInSeriesOnItsAxis) {
  const Compliance compliance;
  int flex_count = 0;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const int actuated = mj_name2id(m, mjOBJ_JOINT, kJointNames[i]);
    const int flex = mj_name2id(m, mjOBJ_JOINT, flex_joint_name(kJointNames[i]).c_str());
    ASSERT_GE(actuated, 0);
    EXPECT_EQ(m->actuator_trnid[2 * mj_name2id(m, mjOBJ_ACTUATOR, (std::string(kJointNames[i]) + "_pd").c_str())],
              actuated)
        << kJointNames[i] << ": the actuator drives the motor-side joint";
    if (compliance.stiffness_nm_per_rad[i] <= 0.0) {
      EXPECT_LT(flex, 0) << kJointNames[i] << " is rigid";
      continue;
    }
    ++flex_count;
    ASSERT_GE(flex, 0) << kJointNames[i];
    EXPECT_EQ(m->jnt_bodyid[flex], m->jnt_bodyid[actuated]) << "same link";
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(m->jnt_axis[3 * flex + k], m->jnt_axis[3 * actuated + k]);
    EXPECT_DOUBLE_EQ(m->jnt_stiffness[flex], compliance.stiffness_nm_per_rad[i]);
    EXPECT_EQ(m->jnt_limited[flex], 0);
  }
  EXPECT_EQ(flex_count, 8) << "hip roll, hip pitch, knee, ankle pitch of both legs";
  EXPECT_EQ(m->nq, 7 + 12 + 8) << "free base, 12 actuated joints, 8 springs";
}

// A deflection of the knee's spring moves the foot exactly as the same knee angle would: the link sees
// drive angle + deflection, which the URDF chain composed with that sum reproduces.
TEST_F(MjcfKinematics, ASpringDeflectionTurnsTheLinkLikeTheJoint) {
  UrdfComposer composer(urdf_model);
  std::mt19937 rng(5);
  std::map<std::string, double> q;
  Eigen::Isometry3d base;
  set_random_state(*urdf_model, m, d, rng, q, base);
  const double deflection = 0.02;
  d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, flex_joint_name("l_knee").c_str())]] = deflection;
  mj_kinematics(m, d);
  q["l_knee"] += deflection;
  const int sole = mj_name2id(m, mjOBJ_SITE, kSoleFrames[1]);
  const Eigen::Isometry3d expected = composer.link_in_world(kSoleFrames[1], base, q);
  EXPECT_LT((site_position(d, sole) - expected.translation()).norm(), 1e-9);
}

}  // namespace
}  // namespace walk_sim
