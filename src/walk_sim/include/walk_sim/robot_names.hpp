#pragma once
// Names shared with config/robot/surena_v.urdf and docs/conventions.md (joint order, feet, corners).
#include <array>
#include <cstddef>

namespace walk_sim {

inline constexpr std::size_t kJointCount = 12;
inline constexpr std::size_t kFootCount = 2;    // 0 = right, 1 = left
inline constexpr std::size_t kCornerCount = 4;  // A front-left, B front-right, C rear-right, D rear-left

/// Joint names in wire order: right leg 0-5, left leg 6-11.
inline constexpr std::array<const char*, kJointCount> kJointNames = {
    "r_hip_yaw", "r_hip_roll", "r_hip_pitch", "r_knee", "r_ankle_pitch", "r_ankle_roll",
    "l_hip_yaw", "l_hip_roll", "l_hip_pitch", "l_knee", "l_ankle_pitch", "l_ankle_roll"};

inline constexpr const char* kBaseLink = "pelvis";
inline constexpr const char* kImuFrame = "imu";
inline constexpr std::array<const char*, kFootCount> kFootLinks = {"r_foot", "l_foot"};
inline constexpr std::array<const char*, kFootCount> kSoleFrames = {"r_sole", "l_sole"};
inline constexpr std::array<const char*, kFootCount> kFtFrames = {"r_ft", "l_ft"};
inline constexpr std::array<std::array<const char*, kCornerCount>, kFootCount> kBumpFrames = {
    {{"r_bump_A", "r_bump_B", "r_bump_C", "r_bump_D"}, {"l_bump_A", "l_bump_B", "l_bump_C", "l_bump_D"}}};

}  // namespace walk_sim
