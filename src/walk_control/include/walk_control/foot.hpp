#pragma once
// The stack's foot / support vocabulary (walk_kinematics/foot.hpp: 0 = right, 1 = left) and the support
// facts the feedback layers need.

#include "walk_kinematics/foot.hpp"

namespace walk_control {

using walk_kinematics::Foot;
using walk_kinematics::index;
using walk_kinematics::kFootCount;
using walk_kinematics::other;
using walk_kinematics::PerFoot;
using walk_kinematics::Support;

/// The planner's support state, as the bump layer uses it (which foot stands, whether the swing foot
/// is on its way down).
struct SupportState {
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
