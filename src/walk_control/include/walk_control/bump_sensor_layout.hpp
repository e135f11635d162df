#pragma once
// Where the four bump plungers sit on each sole (docs/conventions.md, binding) and how the real robot's
// encoder counts relate to metres (design-brief §3). Same layout for both feet (ankle frames are not mirrored).

#include <array>
#include <cstddef>

namespace walk_control::bump_layout {

enum class Corner : std::size_t { kA = 0, kB = 1, kC = 2, kD = 3 };
inline constexpr std::size_t kCornerCount = 4;

template <typename T>
using PerCorner = std::array<T, kCornerCount>;

struct CornerXY {
  double x_m;
  double y_m;
};

/// Corner positions in the ankle frame (at the sole, z = -0.055 m): A front-left, B front-right,
/// C rear-right, D rear-left.
inline constexpr PerCorner<CornerXY> kCornerInAnkle{{
    {+0.165, +0.075},
    {+0.165, -0.075},
    {-0.085, -0.075},
    {-0.085, +0.075},
}};

/// Front-to-rear and left-to-right spacing of the corners.
inline constexpr double kLengthX_m = 0.165 - (-0.085);  // 0.25 m
inline constexpr double kWidthY_m = 0.075 - (-0.075);   // 0.15 m

/// Plunger travel: reading 0 = free (corner >= 2 cm above ground), 0.02 = fully in (sole on ground).
inline constexpr double kTravel_m = 0.02;

/// The real robot's encoder: about 28 counts per cm.
inline constexpr double kCountsPerMetre = 2800.0;

}  // namespace walk_control::bump_layout
