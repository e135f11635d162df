#pragma once
// The four bump plungers of each sole and how the real robot's encoder counts relate to metres
// (design-brief §3). Where the corners sit is the robot description's (walk_kinematics, from the URDF):
// BumpGeometryConfig::corner_in_ankle. Same layout for both feet (ankle frames are not mirrored).

#include <array>
#include <cstddef>

#include "walk_kinematics/robot_description.hpp"

namespace walk_control::bump_layout {

/// A front-left, B front-right, C rear-right, D rear-left.
enum class Corner : std::size_t { kA = 0, kB = 1, kC = 2, kD = 3 };
inline constexpr std::size_t kCornerCount = walk_kinematics::kBumpCornerCount;

template <typename T>
using PerCorner = std::array<T, kCornerCount>;

using CornerXY = walk_kinematics::SolePoint;

/// Plunger travel: reading 0 = free (corner >= 2 cm above ground), 0.02 = fully in (sole on ground).
inline constexpr double kTravel_m = 0.02;

/// The real robot's encoder: about 28 counts per cm.
inline constexpr double kCountsPerMetre = 2800.0;

}  // namespace walk_control::bump_layout
