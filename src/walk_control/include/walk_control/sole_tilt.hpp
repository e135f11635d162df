#pragma once
// Tilt of a sole (or of the ground under it) relative to gravity, in the joint order the ankle corrections
// use: a rotation world_R = Rz(yaw) * Ry(pitch) * Rx(roll), of which pitch and roll are kept (the heading
// is the plan's). Frames: world z up; sole x forward, y left (docs/conventions.md).
#include <Eigen/Geometry>

namespace walk_control {

struct SoleTilt {
  double pitch_rad = 0.0;  ///< about the heading frame's y: + = toe down
  double roll_rad = 0.0;   ///< about the sole's x: + = left edge up (Rx turns +y toward +z)
};

/// Pitch and roll of `world_R_sole` (its yaw removed), as above.
SoleTilt tilt_of(const Eigen::Matrix3d& world_R_sole);

/// The ground under a sole of tilt `sole`, given the rotation of the sole, in joint order, that would make
/// it parallel to the ground (BumpEstimate::pitch_rad / roll_rad): tilt of Ry(sole.pitch) Rx(sole.roll)
/// Ry(align.pitch) Rx(align.roll). For small angles the sum of the two.
SoleTilt ground_under(SoleTilt sole, SoleTilt align);

}  // namespace walk_control
