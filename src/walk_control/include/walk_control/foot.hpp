#pragma once
// Foot indexing and the gait-phase facts the feedback layers need (docs/conventions.md: 0 = right, 1 = left).

#include <array>
#include <cstddef>

namespace walk_control {

enum class Foot : std::size_t { kRight = 0, kLeft = 1 };

inline constexpr std::size_t kFootCount = 2;

/// Per-foot values, indexed by Foot (right first, as the joints).
template <typename T>
using PerFoot = std::array<T, kFootCount>;

constexpr std::size_t index(Foot foot) { return static_cast<std::size_t>(foot); }
constexpr Foot other(Foot foot) { return foot == Foot::kRight ? Foot::kLeft : Foot::kRight; }

/// Which foot carries the robot. In single support the other foot is the swing foot.
enum class Support { kDouble, kRightFoot, kLeftFoot };

/// Phase information from the planner, as the bump layer uses it.
struct GaitPhase {
  Support support = Support::kDouble;
  /// True while the swing foot moves down toward its touchdown (second half of the swing).
  bool swing_descending = false;

  bool is_single_support() const { return support != Support::kDouble; }
  /// The swing foot in single support; meaningless in double support (check is_single_support first).
  Foot swing_foot() const { return support == Support::kRightFoot ? Foot::kLeft : Foot::kRight; }
};

/// What a controller's update did this tick. Never thrown: returned beside the output.
enum class UpdateStatus {
  kOk,               ///< inputs used, layer enabled
  kDisabled,         ///< layer disabled: integrated with e = 0, output decaying to zero
  kRejectedInput,    ///< a non-finite input was replaced by e = 0 for this tick
  kRejectedTimeStep  ///< dt not finite or not > 0: output held
};

}  // namespace walk_control
