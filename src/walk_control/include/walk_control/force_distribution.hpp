#pragma once

#include <Eigen/Core>

#include "walk_control/foot.hpp"

namespace walk_control {

/// Desired vertical force per foot from the planned ZMP (Kajita 2010, as used by paper eq. 1): the share
/// of a foot is the planned ZMP's position along the segment between the two ankles (horizontal), clamped
/// to [0, 1] (the authors' code did not clamp). ZMP on the left ankle -> all on the left.
/// If the ankles coincide horizontally the total is split equally.
PerFoot<double> desired_vertical_forces(const Eigen::Vector2d& planned_zmp_xy_in_world,
                                        const PerFoot<Eigen::Vector2d>& ankle_xy_in_world, double total_fz_n);

}  // namespace walk_control
