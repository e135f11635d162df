#pragma once
// Configuration of the simulator process (config/sim/sim.yaml) and of a scenario
// (config/scenarios/*.yaml): plain structs filled and validated by sim_config_yaml.cpp.
#include <string>
#include <vector>

#include "walk_config/config_reader.hpp"
#include "walk_runtime/tick_driver.hpp"
#include "walk_sim/sim_config.hpp"
#include "walk_sim/terrain.hpp"

namespace walk_sim::node {

/// Physics runs at this fixed rate; a control tick is 1000 / control_rate_hz physics steps.
inline constexpr int kPhysicsRateHz = 1000;

using Timing = walk::runtime::Timing;

/// Symmetric slightly bent stance, soles flat: hip pitch + knee + ankle pitch = 0 per leg, the feet
/// `feet_y_separation_m` apart (ankle centres), found by the leg IK (initial_pose.cpp).
struct StancePose {
  double hip_pitch_rad = -0.275;
  double knee_rad = 0.55;
  double ankle_pitch_rad = -0.275;
  double feet_y_separation_m = 0.195;  ///< 0.195: legs vertical under the hips at +-0.0975
};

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
  int control_rate_hz = 200;
  Timing timing = Timing::kLockstep;
  std::string urdf_path = "config/robot/surena_v.urdf";
  std::string scenario_path;  ///< empty: flat ground, robot at the origin
  SimConfig sim;              ///< gains, joints, contact, noise, seed, offsets, terrain (scenario)
  Placement placement;
  StancePose stance;
  double max_sim_time_s = 0.0;  ///< 0 = run until stopped
  double republish_period_s = 2.0;
  int hold_after_missed_ticks = 20;
  /// Hold tick 0 (re-publishing it) until this many walk/sensor/state readers matched, e.g. so a
  /// recorder sees the run from its start. 0 = do not wait.
  int start_after_readers = 0;
  /// Lockstep roll call (walk_runtime/roll_call.hpp): tick 0 waits until the whole launch is up, at
  /// most this long; without a launcher table after `roll_call_launcher_wait_s` it starts anyway.
  double roll_call_timeout_s = 60.0;
  double roll_call_launcher_wait_s = 3.0;
  /// Lockstep: never step more than this many ticks ahead of the recorder's progress (its readers
  /// keep kControlLoopHistoryDepth = 32 samples per writer; the rest is margin).
  int recorder_window_ticks = 8;
  std::vector<Snapshot> snapshots;

  int steps_per_tick() const { return kPhysicsRateHz / control_rate_hz; }
  double tick_period_s() const { return 1.0 / control_rate_hz; }
};

/// Reads every key of the sim config (finish() on every mapping: unknown keys are errors) and the
/// scenario file it names. Throws walk::config::ConfigError naming file, key and expectation.
SimNodeConfig load_sim_node_config(const walk::config::ConfigReader& root);

/// Reads a scenario file: ground friction, boxes, wedges, randomisation, robot placement.
Scenario load_scenario(const std::string& path);

}  // namespace walk_sim::node
