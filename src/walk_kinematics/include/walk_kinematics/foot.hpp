#pragma once
// The one foot / support vocabulary of the stack (planner, kinematics, control layers, simulator). The
// order is the wire's and the joints': 0 = right, 1 = left (docs/conventions.md), so no boundary converts.

#include <array>
#include <cstddef>

namespace walk_kinematics {

enum class Foot : std::size_t { kRight = 0, kLeft = 1 };

inline constexpr std::size_t kFootCount = 2;
inline constexpr std::array<Foot, kFootCount> kFeet = {Foot::kRight, Foot::kLeft};

/// Per-foot values, indexed by Foot (right first, as the joints).
template <typename T>
using PerFoot = std::array<T, kFootCount>;

constexpr std::size_t index(Foot foot) { return static_cast<std::size_t>(foot); }
constexpr Foot other(Foot foot) { return foot == Foot::kRight ? Foot::kLeft : Foot::kRight; }

/// Which foot carries the robot. In single support the other foot is the swing foot.
enum class Support { kDouble, kRightFoot, kLeftFoot };

/// Single support on `stance`.
constexpr Support standing_on(Foot stance) { return stance == Foot::kRight ? Support::kRightFoot : Support::kLeftFoot; }

}  // namespace walk_kinematics
