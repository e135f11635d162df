#include "walk_controllers/bump_feet.hpp"

#include "walk_controllers/sensor_inputs.hpp"

namespace walk_controllers {
namespace {

// The model first: the geometry and the estimator are made from it.
std::unique_ptr<walk_kinematics::RobotModel> model_of(const walk::config::ConfigReader& cfg) {
  return std::make_unique<walk_kinematics::RobotModel>(robot_model_from(cfg));
}

}  // namespace

BumpFeet::BumpFeet(const walk::config::ConfigReader& cfg)
    : model_(model_of(cfg)),
      robot_(walk_kinematics::describe_robot(*model_)),
      geometry_(bump_geometry_from(cfg, robot_)),
      estimator_(*model_, joint_stiffness_from(cfg, "joint_stiffness_nm_per_rad")) {}

KinematicEstimate BumpFeet::soles(const walk::msg::SensorState& sensor) {
  return estimator_.estimate(kinematic_input(sensor));
}

}  // namespace walk_controllers
