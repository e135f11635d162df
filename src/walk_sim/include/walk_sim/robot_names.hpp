#pragma once
// Names shared with config/robot/surena_v.urdf and docs/conventions.md (joint order, feet, corners).
#include <array>
#include <cstddef>

#include "walk_kinematics/foot.hpp"
#include "walk_kinematics/joint_layout.hpp"
#include "walk_kinematics/robot_description.hpp"

namespace walk_sim {

inline constexpr std::size_t kJointCount = walk_kinematics::kJointCount;
inline constexpr std::size_t kFootCount = walk_kinematics::kFootCount;          // 0 = right, 1 = left
inline constexpr std::size_t kCornerCount = walk_kinematics::kBumpCornerCount;  // A front-left .. D rear-left

/// Joint names in wire order, right leg 0-5, left leg 6-11: walk_kinematics::kJointNames (the one list)
/// as C strings for MuJoCo's lookups (its entries are literals, so data() ends in a null).
inline constexpr std::array<const char*, kJointCount> kJointNames = [] {
  std::array<const char*, kJointCount> names{};
  for (std::size_t j = 0; j < kJointCount; ++j) names[j] = walk_kinematics::kJointNames[j].data();
  return names;
}();

inline constexpr const char* kBaseLink = "pelvis";
inline constexpr const char* kImuFrame = "imu";
inline constexpr std::array<const char*, kFootCount> kFootLinks = {"r_foot", "l_foot"};
inline constexpr std::array<const char*, kFootCount> kSoleFrames = {"r_sole", "l_sole"};
inline constexpr std::array<const char*, kFootCount> kFtFrames = {"r_ft", "l_ft"};
inline constexpr std::array<std::array<const char*, kCornerCount>, kFootCount> kBumpFrames = {
    {{"r_bump_A", "r_bump_B", "r_bump_C", "r_bump_D"}, {"l_bump_A", "l_bump_B", "l_bump_C", "l_bump_D"}}};

}  // namespace walk_sim
