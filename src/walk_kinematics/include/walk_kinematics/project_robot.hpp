#pragma once
// For unit tests and benchmarks: the project URDF's description, as the processes load it. Needs the
// WALK_SOURCE_ROOT definition that walk_add_gtest gives every test.

#include "walk_kinematics/robot_description.hpp"

namespace walk_kinematics {

inline const RobotDescription& project_robot() {
  static const RobotDescription robot = load_robot_description(WALK_SOURCE_ROOT "/config/robot/surena_v.urdf");
  return robot;
}

}  // namespace walk_kinematics
