#include "walk_kinematics/robot_description.hpp"

#include "robot_model_validation.hpp"

#include <cmath>
#include <stdexcept>

namespace walk_kinematics {

namespace {

/// A fixed frame's offset from its parent, which must be the foot link of `foot`.
Eigen::Vector3d offsetInAnkle(const RobotModel& model, Foot foot, const std::string& suffix) {
  const std::string name = std::string(prefixOf(foot)) + suffix;
  const Frame& frame = model.frame(model.requireFrame(name));
  if (frame.parent != model.footFrame(foot)) {
    throw std::runtime_error(detail::urdfContext(model.sourcePath()) + "frame '" + name + "' must hang from '" +
                             model.frame(model.footFrame(foot)).name + "'");
  }
  return frame.parent_T_joint.translation();
}

/// Neumaier's compensated sum: carries the rounding error of each addition, so a few terms sum as if rounded
/// once (the unit test checks 43.75 kg exactly).
double compensatedSum(const std::vector<LinkMass>& masses) {
  double sum = 0.0, compensation = 0.0;
  for (const LinkMass& m : masses) {
    const double next = sum + m.mass_kg;
    compensation += std::abs(sum) >= std::abs(m.mass_kg) ? (sum - next) + m.mass_kg : (m.mass_kg - next) + sum;
    sum = next;
  }
  return sum + compensation;
}

/// The foot link's one collision box, centred sideways on the ankle.
void readSoleOutline(const RobotModel& model, Foot foot, RobotDescription& d) {
  const Frame& link = model.frame(model.footFrame(foot));
  if (link.collision_boxes.size() != 1 || link.collision_boxes[0].first.y() != 0.0) {
    throw std::runtime_error(detail::urdfContext(model.sourcePath()) + "link '" + link.name +
                             "' must have one axis-aligned collision box (the sole) centred on the ankle sideways");
  }
  const auto& [centre, size] = link.collision_boxes[0];
  d.sole_front_m = centre.x() + 0.5 * size.x();
  d.sole_back_m = 0.5 * size.x() - centre.x();
  d.sole_width_m = size.y();
}

RobotDescription describeFoot(const RobotModel& model, Foot foot) {
  RobotDescription d;
  readSoleOutline(model, foot, d);
  d.sole_depth_m = -offsetInAnkle(model, foot, "sole").z();
  constexpr const char* kCornerSuffix[kBumpCornerCount] = {"bump_A", "bump_B", "bump_C", "bump_D"};
  for (std::size_t c = 0; c < kBumpCornerCount; ++c) {
    const Eigen::Vector3d corner = offsetInAnkle(model, foot, kCornerSuffix[c]);
    d.bump_corner_in_ankle[c] = SolePoint{corner.x(), corner.y()};
  }
  d.heel_back_m = -d.bump_corner_in_ankle[2].x_m;
  return d;
}

bool sameSole(const RobotDescription& a, const RobotDescription& b) {
  for (std::size_t c = 0; c < kBumpCornerCount; ++c) {
    if (a.bump_corner_in_ankle[c].x_m != b.bump_corner_in_ankle[c].x_m ||
        a.bump_corner_in_ankle[c].y_m != b.bump_corner_in_ankle[c].y_m) {
      return false;
    }
  }
  return a.sole_depth_m == b.sole_depth_m && a.sole_front_m == b.sole_front_m && a.sole_back_m == b.sole_back_m &&
         a.sole_width_m == b.sole_width_m;
}

}  // namespace

RobotDescription describeRobot(const RobotModel& model) {
  RobotDescription d = describeFoot(model, Foot::kRight);
  if (!sameSole(d, describeFoot(model, Foot::kLeft))) {
    throw std::runtime_error(detail::urdfContext(model.sourcePath()) +
                             "the two feet must have the same sole and bump corners (ankle frames)");
  }
  // heel_back_m takes C as a rear corner.
  const std::array<SolePoint, kBumpCornerCount>& c = d.bump_corner_in_ankle;
  if (c[2].x_m != c[3].x_m || !(c[0].x_m > c[2].x_m) || !(c[0].y_m > c[1].y_m)) {
    throw std::runtime_error(detail::urdfContext(model.sourcePath()) +
                             "bump corners must be A front-left, B front-right, C rear-right, D rear-left");
  }
  for (std::size_t j = 0; j < kJointCount; ++j) d.joint_names[j] = std::string(kJointNames[j]);
  for (const Frame& frame : model.frames()) {
    if (frame.mass_kg > 0.0) d.link_masses.push_back(LinkMass{frame.name, frame.mass_kg});
  }
  d.total_mass_kg = compensatedSum(d.link_masses);
  return d;
}

RobotDescription loadRobotDescription(const std::string& urdf_path) {
  return describeRobot(RobotModel::loadUrdfFile(urdf_path));
}

}  // namespace walk_kinematics
