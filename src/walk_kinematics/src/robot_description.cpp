#include "walk_kinematics/robot_description.hpp"

#include "robot_model_validation.hpp"

#include <cmath>
#include <stdexcept>

namespace walk_kinematics {

namespace {

/// A fixed frame's offset from its parent, which must be the foot link of `foot`.
Eigen::Vector3d offset_in_ankle(const RobotModel& model, Foot foot, const std::string& suffix) {
  const std::string name = std::string(prefix_of(foot)) + suffix;
  const Frame& frame = model.frame(model.require_frame(name));
  if (frame.parent != model.foot_frame(foot)) {
    throw std::runtime_error(detail::urdf_context(model.source_path()) + "frame '" + name + "' must hang from '" +
                             model.frame(model.foot_frame(foot)).name + "'");
  }
  return frame.parent_T_joint.translation();
}

/// Neumaier's compensated sum: carries the rounding error of each addition, so a few terms sum as if rounded
/// once (the unit test checks 43.75 kg exactly).
double compensated_sum(const std::vector<LinkMass>& masses) {
  double sum = 0.0, compensation = 0.0;
  for (const LinkMass& m : masses) {
    const double next = sum + m.mass_kg;
    compensation += std::abs(sum) >= std::abs(m.mass_kg) ? (sum - next) + m.mass_kg : (m.mass_kg - next) + sum;
    sum = next;
  }
  return sum + compensation;
}

/// The foot link's one collision box, centred sideways on the ankle.
void read_sole_outline(const RobotModel& model, Foot foot, RobotDescription& d) {
  const Frame& link = model.frame(model.foot_frame(foot));
  if (link.collision_boxes.size() != 1 || link.collision_boxes[0].first.y() != 0.0) {
    throw std::runtime_error(detail::urdf_context(model.source_path()) + "link '" + link.name +
                             "' must have one axis-aligned collision box (the sole) centred on the ankle sideways");
  }
  const auto& [centre, size] = link.collision_boxes[0];
  d.sole_front_m = centre.x() + 0.5 * size.x();
  d.sole_back_m = 0.5 * size.x() - centre.x();
  d.sole_width_m = size.y();
}

RobotDescription describe_foot(const RobotModel& model, Foot foot) {
  RobotDescription d;
  read_sole_outline(model, foot, d);
  d.sole_depth_m = -offset_in_ankle(model, foot, "sole").z();
  constexpr const char* kCornerSuffix[kBumpCornerCount] = {"bump_A", "bump_B", "bump_C", "bump_D"};
  for (std::size_t c = 0; c < kBumpCornerCount; ++c) {
    const Eigen::Vector3d corner = offset_in_ankle(model, foot, kCornerSuffix[c]);
    d.bump_corner_in_ankle[c] = SolePoint{corner.x(), corner.y()};
  }
  d.heel_back_m = -d.bump_corner_in_ankle[2].x_m;
  return d;
}

bool same_sole(const RobotDescription& a, const RobotDescription& b) {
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

RobotDescription describe_robot(const RobotModel& model) {
  RobotDescription d = describe_foot(model, Foot::kRight);
  if (!same_sole(d, describe_foot(model, Foot::kLeft))) {
    throw std::runtime_error(detail::urdf_context(model.source_path()) +
                             "the two feet must have the same sole and bump corners (ankle frames)");
  }
  // heel_back_m takes C as a rear corner.
  const std::array<SolePoint, kBumpCornerCount>& c = d.bump_corner_in_ankle;
  if (c[2].x_m != c[3].x_m || !(c[0].x_m > c[2].x_m) || !(c[0].y_m > c[1].y_m)) {
    throw std::runtime_error(detail::urdf_context(model.source_path()) +
                             "bump corners must be A front-left, B front-right, C rear-right, D rear-left");
  }
  for (std::size_t j = 0; j < kJointCount; ++j) d.joint_names[j] = std::string(kJointNames[j]);
  for (const Frame& frame : model.frames()) {
    if (frame.mass_kg > 0.0) d.link_masses.push_back(LinkMass{frame.name, frame.mass_kg});
  }
  d.total_mass_kg = compensated_sum(d.link_masses);
  return d;
}

RobotDescription load_robot_description(const std::string& urdf_path) {
  return describe_robot(RobotModel::load_urdf_file(urdf_path));
}

}  // namespace walk_kinematics
