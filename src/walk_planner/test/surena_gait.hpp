#pragma once
// The planner tests' gait: GaitConfig's defaults with the robot's numbers from the project URDF, as the
// planner process builds it (no second copy of the mass or the sole in the tests).
#include "walk_kinematics/project_robot.hpp"
#include "walk_planner/gait_config.hpp"

namespace walk_planner::test {

inline const walk_kinematics::RobotDescription& surena() { return walk_kinematics::project_robot(); }

inline GaitConfig surena_gait() { return with_robot(GaitConfig{}, surena()); }

}  // namespace walk_planner::test
