#pragma once
// The robot facts the cores need (sole, bump corners, joint order, masses), read once from the URDF at
// configure and handed by each node shell to its core's params: no core writes these numbers itself.

#include "walk_kinematics/joint_layout.hpp"
#include "walk_kinematics/robot_model.hpp"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace walk_kinematics {

inline constexpr std::size_t kBumpCornerCount = 4;  ///< A front-left, B front-right, C rear-right, D rear-left

struct SolePoint {
  double x_m = 0.0;  ///< ankle frame, toward the toe
  double y_m = 0.0;  ///< ankle frame, to the left
};

struct LinkMass {
  std::string link;
  double mass_kg = 0.0;
};

/// Both feet share one sole layout (ankle frames are not mirrored); load_robot_description checks that.
struct RobotDescription {
  double sole_depth_m = 0.0;  ///< ankle origin down to the sole surface (frame <prefix>sole)
  /// Bump plungers A..D in the ankle frame, on the sole (frames <prefix>bump_A..D).
  std::array<SolePoint, kBumpCornerCount> bump_corner_in_ankle{};
  double heel_back_m = 0.0;  ///< ankle to the rear bump corners C, D along the sole (the heel's pivot)
  /// Sole outline around the ankle (the foot link's collision box), along the sole [m].
  double sole_front_m = 0.0;
  double sole_back_m = 0.0;
  double sole_width_m = 0.0;                           ///< centred on the ankle
  std::array<std::string, kJointCount> joint_names{};  ///< wire order (docs/conventions.md)
  std::vector<LinkMass> link_masses;                   ///< links with mass, parents first
  /// Sum of link_masses rounded once (compensated sum): the URDF's 43.75 kg, where a plain running sum
  /// gives 43.75000000000001. RobotModel::total_mass_kg keeps the plain sum its forward kinematics uses.
  double total_mass_kg = 0.0;
};

/// The description of a loaded model. Throws std::runtime_error naming the file when the feet differ.
RobotDescription describe_robot(const RobotModel& model);
/// RobotModel::load_urdf_file, then describe_robot.
RobotDescription load_robot_description(const std::string& urdf_path);

}  // namespace walk_kinematics
