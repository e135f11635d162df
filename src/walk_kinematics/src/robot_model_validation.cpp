#include "robot_model_validation.hpp"

#include <Eigen/Eigenvalues>

#include <array>
#include <stdexcept>

namespace walk_kinematics::detail {

namespace {
constexpr std::array<const char*, kLegJointCount> kLegLinkSuffixes = {"hip_yaw_link", "hip_roll_link",    "thigh",
                                                                      "shank",        "ankle_pitch_link", "foot"};

std::string leg_prefix(int joint_index) {
  return std::string(prefix_of(joint_index < kLegJointCount ? Foot::kRight : Foot::kLeft));
}
}  // namespace

std::string urdf_context(const std::string& path) { return "URDF '" + path + "': "; }

std::string expected_child_link(int joint_index) {
  return leg_prefix(joint_index) + kLegLinkSuffixes[static_cast<std::size_t>(joint_index % kLegJointCount)];
}

std::string expected_parent_link(int joint_index) {
  const int local = joint_index % kLegJointCount;
  if (local == 0) {
    return "pelvis";
  }
  return leg_prefix(joint_index) + kLegLinkSuffixes[static_cast<std::size_t>(local - 1)];
}

void validate_inertial(const Frame& frame, const std::string& path) {
  const std::string where = urdf_context(path) + "link '" + frame.name + "' ";
  if (!(frame.mass_kg >= 0.0)) {
    throw std::runtime_error(where + "has a negative mass");
  }
  if (frame.mass_kg == 0.0) {
    return;  // massless frame (sole, bump corners, ...)
  }
  const Eigen::Matrix3d& inertia = frame.inertia_at_com_in_frame;
  if (!inertia.isApprox(inertia.transpose(), 1e-12)) {
    throw std::runtime_error(where + "has a non-symmetric inertia");
  }
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  if (moments.minCoeff() <= 0.0) {
    throw std::runtime_error(where + "has an inertia that is not positive definite");
  }
  const double slack = 1e-12 * moments.sum();
  for (int i = 0; i < 3; ++i) {
    if (moments(i) > moments((i + 1) % 3) + moments((i + 2) % 3) + slack) {
      throw std::runtime_error(where + "has principal moments violating the triangle inequality");
    }
  }
}

void require_frames_present(const std::vector<Frame>& frames, const std::vector<std::string>& required,
                            const std::string& what, const std::string& path) {
  std::string missing;
  for (const std::string& name : required) {
    bool found = false;
    for (const Frame& frame : frames) {
      found = found || frame.name == name;
    }
    if (!found) {
      missing += (missing.empty() ? "" : ", ") + name;
    }
  }
  if (!missing.empty()) {
    throw std::runtime_error(urdf_context(path) + "missing " + what + ": " + missing);
  }
}

void validate_leg_joint(const std::vector<Frame>& frames, int child_frame, int joint_index, const std::string& path) {
  const Frame& child = frames[static_cast<std::size_t>(child_frame)];
  const std::string parent_name =
      child.parent < 0 ? std::string("<none>") : frames[static_cast<std::size_t>(child.parent)].name;
  const std::string want_parent = expected_parent_link(joint_index);
  const std::string want_child = expected_child_link(joint_index);
  if (child.name != want_child || parent_name != want_parent) {
    throw std::runtime_error(urdf_context(path) + "joint '" +
                             std::string(kJointNames[static_cast<std::size_t>(joint_index)]) + "' connects '" +
                             parent_name + "' -> '" + child.name + "', expected '" + want_parent + "' -> '" +
                             want_child + "'");
  }
}

void validate_limits(const JointLimits& limits, int joint_index, const std::string& path) {
  const std::string where =
      urdf_context(path) + "joint '" + std::string(kJointNames[static_cast<std::size_t>(joint_index)]) + "' ";
  if (!(limits.lower_rad < limits.upper_rad)) {
    throw std::runtime_error(where + "has an empty position range (lower >= upper)");
  }
  if (!(limits.velocity_rad_s > 0.0)) {
    throw std::runtime_error(where + "has no positive velocity limit");
  }
}

}  // namespace walk_kinematics::detail
