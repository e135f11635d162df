#pragma once
// What the two bump-sensor layers (the bump layer, the ankle orientation layer) know of the feet, made
// once: the robot model of their config, the sole's depth below the ankle, the bump corners' geometry,
// the screened corner readings (eq. 4 over the trusted corners) and each sole's pose from the kinematics,
// with the loaded legs' deflection when the config gives their stiffness (`joint_stiffness_nm_per_rad`,
// absent = rigid).
#include <memory>
#include <string>

#include "walk_config/config_reader.hpp"
#include "walk_control/bump_geometry.hpp"
#include "walk_controllers/kinematic_state_estimator.hpp"
#include "walk_controllers/sensor_checks.hpp"
#include "walk_kinematics/robot_description.hpp"

namespace walk_controllers {

class BumpFeet {
 public:
  explicit BumpFeet(const walk::config::ConfigReader& cfg);

  double sole_depth_m() const { return robot_.sole_depth_m; }
  const walk_control::BumpGeometry& geometry() const { return geometry_; }
  /// Each foot's corners, the untrusted ones left out (eq. 4).
  walk_control::PerFoot<walk_control::BumpEstimate> estimate(const walk::msg::SensorState& sensor, double dt_s) {
    return bumps_.estimate(sensor, geometry_, dt_s);
  }
  /// Both soles' poses in world from the encoders (and deflection) and the IMU, unanchored.
  KinematicEstimate soles(const walk::msg::SensorState& sensor);
  void reset() { bumps_.reset(); }
  /// The corners' faults, "" when every corner is trusted (BumpScreening::faults).
  std::string faults() const { return bumps_.faults(); }

 private:
  std::unique_ptr<walk_kinematics::RobotModel> model_;  // the estimator keeps a reference: never moves
  walk_kinematics::RobotDescription robot_;             // the model's numbers, read once
  walk_control::BumpGeometry geometry_;
  KinematicStateEstimator estimator_;
  BumpScreening bumps_;
};

}  // namespace walk_controllers
