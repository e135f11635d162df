#pragma once

#include <Eigen/Core>

#include "walk_planner/force_split.hpp"

namespace walk_planner {

enum class PatternPhase {
  kLowering,       ///< CoM lowering from the initial height, before walking (both feet)
  kStanding,       ///< still on both feet (before start, or after the walk)
  kDoubleSupport,  ///< weight transfer: initial, between steps, or the final stop
  kSingleSupport,  ///< one foot swings (Support says which one stands)
};

/// Ankle pose in world: ankle = sole origin + ankle_height_m along z. Angles [rad], z-y-x order.
struct AnklePose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  double pitch = 0.0;
  double roll = 0.0;
};

/// Everything the controllers need from the pattern at one instant (world frame, SI).
struct GaitSample {
  double time_s = 0.0;
  PatternPhase phase = PatternPhase::kLowering;
  Support support = Support::kDouble;
  /// Single support: the swinging step. Double support / standing before a step: that step.
  /// After the last step: the number of steps.
  int step_index = 0;
  double phase_progress = 0.0;  ///< 0 at the phase's start .. 1 at its end
  Eigen::Vector3d com_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector2d dcm_xy = Eigen::Vector2d::Zero();
  Eigen::Vector2d dcm_velocity_xy = Eigen::Vector2d::Zero();
  Eigen::Vector2d zmp_xy = Eigen::Vector2d::Zero();  ///< on the ground z = 0
  AnklePose left_ankle;
  AnklePose right_ankle;
  VerticalForces desired_forces;  ///< Kajita split of the weight (m g)
  bool walking_finished = false;  ///< the walk ended and DCM, CoM are at rest
};

}  // namespace walk_planner
