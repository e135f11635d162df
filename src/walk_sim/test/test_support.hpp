#pragma once
// Shared fixtures of the walk_sim tests.
#include <array>
#include <string>

#include "walk_sim/robot_names.hpp"

namespace walk_sim::test {

inline std::string urdf_path() { return WALK_SOURCE_ROOT "/config/robot/surena_v.urdf"; }

/// Knees bent: hip pitch -knee/2, knee, ankle pitch -knee/2 (soles stay parallel to the pelvis).
inline std::array<double, kJointCount> bent_knee_pose(double knee_rad) {
  std::array<double, kJointCount> q{};
  for (int leg = 0; leg < 2; ++leg) {
    q[leg * 6 + 2] = -knee_rad / 2;
    q[leg * 6 + 3] = knee_rad;
    q[leg * 6 + 4] = -knee_rad / 2;
  }
  return q;
}

}  // namespace walk_sim::test
