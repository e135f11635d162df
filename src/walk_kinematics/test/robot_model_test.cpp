#include "test_support.hpp"
#include "walk_kinematics/robot_description.hpp"

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace walk_kinematics {
namespace {

using test::deg_to_rad;
using test::surena_model;

constexpr double kTolRad = 1e-6;  // URDF limits are written with 6 decimals

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Writes the project URDF with one substring replaced and returns the new file's path.
std::string write_modified_urdf(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = read_file(test::kUrdfPath);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not in the URDF";
  if (at != std::string::npos) {
    text.replace(at, from.size(), to);
  }
  std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string load_error(const std::string& path) {
  try {
    RobotModel::load_urdf_file(path);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

TEST(RobotModel, JointsAreInConventionOrderOnTheExpectedLinks) {
  const RobotModel& model = surena_model();
  const char* children[] = {"hip_yaw_link", "hip_roll_link", "thigh", "shank", "ankle_pitch_link", "foot"};
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                  Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  for (int j = 0; j < kJointCount; ++j) {
    const Frame& child = model.frame(model.joint_child_frame(j));
    const std::string prefix = j < kLegJointCount ? "r_" : "l_";
    EXPECT_EQ(child.joint_index, j);
    EXPECT_EQ(child.name, prefix + children[j % kLegJointCount]);
    EXPECT_TRUE(child.axis_in_joint.isApprox(axes[j % kLegJointCount], 1e-12)) << child.name;
  }
  EXPECT_EQ(model.frame(model.foot_frame(Foot::kLeft)).name, "l_foot");
}

TEST(RobotModel, RightLimitsMatchTheBriefAndLeftMirrorsYawAndRoll) {
  const RobotModel& model = surena_model();
  const double right_deg[6][2] = {{-15.8, 9.6}, {-32.7, 11.7}, {-30.5, 32.1},
                                  {0.0, 83.5},  {-50.0, 40.0}, {-21.0, 19.0}};
  const bool mirrored[6] = {true, true, false, false, false, true};
  for (int k = 0; k < kLegJointCount; ++k) {
    const JointLimits& right = model.joint_limits(k);
    const JointLimits& left = model.joint_limits(kLegJointCount + k);
    EXPECT_NEAR(right.lower_rad, deg_to_rad(right_deg[k][0]), kTolRad) << kJointNames[k];
    EXPECT_NEAR(right.upper_rad, deg_to_rad(right_deg[k][1]), kTolRad) << kJointNames[k];
    EXPECT_NEAR(left.lower_rad, mirrored[k] ? -right.upper_rad : right.lower_rad, 1e-12) << kJointNames[6 + k];
    EXPECT_NEAR(left.upper_rad, mirrored[k] ? -right.lower_rad : right.upper_rad, 1e-12) << kJointNames[6 + k];
    EXPECT_DOUBLE_EQ(right.velocity_rad_s, 6.0);
    EXPECT_GT(right.effort_nm, 0.0);
  }
}

TEST(RobotModel, MassesMatchTheBrief) {
  const RobotModel& model = surena_model();
  EXPECT_NEAR(model.total_mass_kg(), 43.75, 1e-9);
  EXPECT_DOUBLE_EQ(model.frame(model.require_frame("pelvis")).mass_kg, 13.25);
  const std::pair<const char*, double> per_leg[] = {{"hip_yaw_link", 3.17}, {"hip_roll_link", 2.44},    {"thigh", 5.4},
                                                    {"shank", 2.24},        {"ankle_pitch_link", 0.19}, {"foot", 1.81}};
  for (const char* prefix : {"r_", "l_"}) {
    for (const auto& [link, mass] : per_leg) {
      EXPECT_DOUBLE_EQ(model.frame(model.require_frame(std::string(prefix) + link)).mass_kg, mass) << link;
    }
  }
}

TEST(RobotModel, FixedFramesSitWhereTheConventionsSay) {
  const RobotModel& model = surena_model();
  const std::pair<const char*, Eigen::Vector3d> in_foot[] = {
      {"sole", {0.0, 0.0, -0.055}},         {"ft", {0.0, 0.0, 0.0}},
      {"bump_A", {0.165, 0.075, -0.055}},   {"bump_B", {0.165, -0.075, -0.055}},
      {"bump_C", {-0.085, -0.075, -0.055}}, {"bump_D", {-0.085, 0.075, -0.055}}};
  for (const Foot leg : {Foot::kRight, Foot::kLeft}) {
    for (const auto& [name, position] : in_foot) {
      const Frame& frame = model.frame(model.require_frame(std::string(prefix_of(leg)) + name));
      EXPECT_EQ(frame.parent, model.foot_frame(leg)) << frame.name;
      EXPECT_EQ(frame.joint_index, -1) << frame.name;
      EXPECT_TRUE(frame.parent_T_joint.translation().isApprox(position, 1e-12)) << frame.name;
      EXPECT_TRUE(frame.parent_T_joint.linear().isIdentity(1e-12)) << frame.name;
    }
  }
  const Frame& imu = model.frame(model.require_frame("imu"));
  EXPECT_EQ(model.frame(imu.parent).name, "pelvis");
  EXPECT_TRUE(imu.parent_T_joint.isApprox(Eigen::Isometry3d::Identity(), 1e-12));
}

TEST(RobotModel, MissingFileErrorNamesTheFile) {
  const std::string message = load_error("/nonexistent/robot.urdf");
  EXPECT_NE(message.find("/nonexistent/robot.urdf"), std::string::npos) << message;
}

TEST(RobotModel, RenamedJointIsReportedWithTheFile) {
  const std::string path = write_modified_urdf("renamed_joint.urdf", "joint name=\"l_knee\"", "joint name=\"l_kneee\"");
  const std::string message = load_error(path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("l_kneee"), std::string::npos) << message;
}

TEST(RobotModel, MissingFixedFrameIsNamed) {
  std::string path = write_modified_urdf("no_bump.urdf", "<link name=\"l_bump_C\"/>", "<link name=\"l_bump_X\"/>");
  std::string text = read_file(path);
  const std::size_t at = text.find("<child link=\"l_bump_C\"/>");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("<child link=\"l_bump_C\"/>").size(), "<child link=\"l_bump_X\"/>");
  std::ofstream(path) << text;
  const std::string message = load_error(path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("missing fixed frames: l_bump_C"), std::string::npos) << message;
}

TEST(RobotModel, InertiaViolatingTriangleInequalityIsRejected) {
  const std::string path = write_modified_urdf("bad_inertia.urdf", "ixx=\"0.0624038\"", "ixx=\"1.0\"");
  const std::string message = load_error(path);
  EXPECT_NE(message.find("r_thigh"), std::string::npos) << message;
  EXPECT_NE(message.find("triangle inequality"), std::string::npos) << message;
}

TEST(RobotModel, EveryInertialIsPhysicallyValid) {
  for (const Frame& frame : surena_model().frames()) {
    if (frame.mass_kg == 0.0) {
      continue;
    }
    const Eigen::Vector3d moments =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(frame.inertia_at_com_in_frame).eigenvalues();
    EXPECT_GT(moments.minCoeff(), 0.0) << frame.name;
    EXPECT_LE(moments.maxCoeff(), moments.sum() - moments.maxCoeff()) << frame.name;
  }
}

TEST(RobotModel, UnknownFrameLookupThrowsWithItsName) {
  try {
    surena_model().require_frame("r_toe");
    FAIL() << "require_frame did not throw";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("r_toe"), std::string::npos) << error.what();
  }
}

// The cores' robot numbers come from here; before the description they were literals in each core
// (0.055 m sole depth, the corners of docs/conventions.md, 0.085 m heel, 43.75 kg), and a lockstep walk
// stays bit-identical only if the URDF gives exactly those doubles.
TEST(RobotDescription, GivesTheConventionsNumbersBitForBit) {
  const RobotDescription d = describe_robot(surena_model());
  EXPECT_EQ(d.sole_depth_m, 0.055);
  const SolePoint expected[kBumpCornerCount] = {{0.165, 0.075}, {0.165, -0.075}, {-0.085, -0.075}, {-0.085, 0.075}};
  for (std::size_t c = 0; c < kBumpCornerCount; ++c) {
    EXPECT_EQ(d.bump_corner_in_ankle[c].x_m, expected[c].x_m) << c;
    EXPECT_EQ(d.bump_corner_in_ankle[c].y_m, expected[c].y_m) << c;
  }
  EXPECT_EQ(d.heel_back_m, 0.085);
  EXPECT_NEAR(d.sole_front_m, 0.16, 1e-15);  // the brief's sole: 0.16 m front, 0.09 m behind, 0.17 m wide
  EXPECT_NEAR(d.sole_back_m, 0.09, 1e-15);
  EXPECT_EQ(d.sole_width_m, 0.17);
  EXPECT_EQ(d.total_mass_kg, 43.75);
  EXPECT_NEAR(surena_model().total_mass_kg(), d.total_mass_kg, 1e-12);
  EXPECT_EQ(d.link_masses.size(), 13u);
  EXPECT_EQ(d.joint_names[0], "r_hip_yaw");
  EXPECT_EQ(d.joint_names[11], "l_ankle_roll");
}

TEST(RobotDescription, FeetWithDifferentSolesAreRefused) {
  const std::string path =
      write_modified_urdf("left_sole.urdf", "<child link=\"l_sole\"/>\n    <origin xyz=\"0 0 -0.055\"",
                          "<child link=\"l_sole\"/>\n    <origin xyz=\"0 0 -0.06\"");
  EXPECT_THROW(load_robot_description(path), std::runtime_error);
}

}  // namespace
}  // namespace walk_kinematics
