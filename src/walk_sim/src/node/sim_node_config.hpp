#pragma once
// Configuration of the simulator process (config/sim/sim.yaml) and of a scenario
// (config/scenarios/*.yaml): plain structs filled and validated by sim_config_yaml.cpp.
#include <string>
#include <vector>

#include "walk_config/config_reader.hpp"
#include "walk_config/robot_description_key.hpp"
#include "walk_runtime/driver_process.hpp"
#include "walk_sim/sim_config.hpp"
#include "walk_sim/terrain.hpp"

namespace walk_sim::node {

/// Physics runs at this fixed rate; a control tick is 1000 / control_rate_hz physics steps.
inline constexpr int kPhysicsRateHz = 1000;

using Timing = walk::runtime::Timing;

/// Where the robot starts in a scenario: base above (x, y); `drop_height_m` > 0 starts the soles that
/// far above the terrain point under them (the robot falls onto it, e.g. a foot onto a wedge).
struct Placement {
  double x_m = 0.0;
  double y_m = 0.0;
  double drop_height_m = 0.0;
};

struct Scenario {
  std::string file;
  Terrain terrain;  ///< ground_height_error_m comes from the sim config, not the scenario
  Placement placement;
};

struct Snapshot {
  double time_s = 0.0;
  std::string file;
};

struct SimNodeConfig {
  std::string file;  ///< where this came from, for messages
  /// The tick protocol's keys, shared with every driver (walk_runtime/driver_process.hpp): timing,
  /// re-publishing, the lockstep roll call and recorder window, the real-time hold; plus the control
  /// rate and `max_sim_time_s` (0 = run until stopped), which are the simulator's own.
  walk::runtime::DriverProcessConfig driver;
  std::string urdf_path = walk::config::kDefaultRobotDescriptionPath;
  std::string scenario_path;  ///< empty: flat ground, robot at the origin
  SimConfig sim;              ///< gains, joints, contact, noise, seed, offsets, terrain (scenario)
  Placement placement;
  StancePose stance;
  std::vector<Snapshot> snapshots;

  int control_rate_hz() const { return driver.ticks.control_rate_hz; }
  int steps_per_tick() const { return kPhysicsRateHz / control_rate_hz(); }
};

/// Reads every key of the sim config (finish() on every mapping: unknown keys are errors) and the
/// scenario file it names. Throws walk::config::ConfigError naming file, key and expectation.
SimNodeConfig load_sim_node_config(const walk::config::ConfigReader& root);

/// Reads a scenario file: ground friction, boxes, wedges, randomisation, robot placement.
Scenario load_scenario(const std::string& path);

}  // namespace walk_sim::node
