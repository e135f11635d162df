#pragma once
// The MuJoCo simulation as the tick driver's back-end (walk_runtime/tick_driver.hpp): starts the robot
// in its standing pose at the scenario's placement, steps the physics 1000 / control_rate_hz times a
// tick, reads the noisy sensors and the ground truth once a tick, and takes the configured PNG
// snapshots as their times pass.
#include <vector>

#include "initial_pose.hpp"
#include "sim_node_config.hpp"
#include "walk_runtime/driver_process.hpp"
#include "walk_runtime/tick_driver.hpp"
#include "walk_sim/simulation.hpp"

namespace walk_sim::node {

class MujocoBackend : public walk::runtime::DriverBackend {
 public:
  MujocoBackend(const SimNodeConfig& config, Simulation& sim, const JointArray& initial_pose,
                const Vec3& sole_in_foot_m, std::string log_name);

  void start() override;
  void set_joint_targets(const walk::runtime::JointTargets& q_rad) override;
  void hold_measured() override;
  StepResult step(std::string& why) override;
  void read(const walk::msg::TickStamp& stamp, walk::msg::SensorState& sensor, walk::msg::GroundTruth& truth) override;

  /// Live PD scale factors on the configured gains (walkctl set sim stiffness_scale 0.5).
  void set_gain_scales(double kp_scale, double kd_scale);

 private:
  void take_due_snapshots(double time_s);

  SimNodeConfig config_;
  Simulation& sim_;
  JointArray initial_pose_;
  Vec3 sole_in_foot_m_;
  std::string log_name_;
  std::vector<Snapshot> snapshots_;  // sorted by time
  std::size_t next_snapshot_ = 0;
  SensorSample sample_;
  GroundTruth truth_;
};

}  // namespace walk_sim::node
