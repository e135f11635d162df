#include "walk_docs/parameters_doc.hpp"

#include "walk_commander/commander_params.hpp"
#include "walk_control/param_doc.hpp"
#include "walk_planner/gait_config.hpp"
#include "walk_planner/planner_keys.hpp"
#include "walk_record/node/recorder.hpp"
#include "walk_runtime/driver_process.hpp"
#include "walk_sim/sim_config.hpp"
#include "walk_viz/state_publisher_keys.hpp"

namespace walk_docs {
namespace {

/// One section of config/sim/sim.yaml: its table, then what else the section takes.
template <typename Params>
std::string simulator_section(const std::string& title, const char* section, const char* also) {
  return walk_control::parameter_table_markdown<Params>(("simulator: " + title).c_str(), "config/sim/sim.yaml", false) +
         "The rows are the keys of the simulator config's `" + section + ":` section" + also + "\n\n";
}

/// The keys both drivers (the simulator, the replay) share, walk_runtime/driver_process.hpp.
std::string driver_tables() {
  using walk_control::parameter_rows_markdown;
  const std::string head = "| name | unit | default | range | live | meaning |\n|---|---|---|---|---|---|\n";
  return walk_control::parameter_table_markdown<walk::runtime::DriverKeys>(
             "drivers (simulator, replay)", "config/sim/sim.yaml` and `config/replay/replay.yaml", false) +
         "Beside `timing` (`lockstep` or `realtime`). Their `lockstep:` section:\n\n" + head +
         parameter_rows_markdown(walk::runtime::lockstep_keys()) + "Their `realtime:` section:\n\n" + head +
         parameter_rows_markdown<walk::runtime::DriverRealtimeKeys>();
}

std::string simulator_tables() {
  return walk_control::parameter_table_markdown<walk_sim::SimProcessKeys>("simulator", "config/sim/sim.yaml", false) +
         "Top-level keys, beside the drivers' above, `urdf`, `scenario` (config/scenarios/*.yaml), "
         "`encoder_offset_rad`\n(12 values), `pd_gains:` and `snapshots:` (documented in config/sim/sim.yaml).\n\n" +
         simulator_section<walk_sim::JointDynamics>("joint dynamics", "joint_dynamics", ".") +
         simulator_section<walk_sim::Compliance>(
             "compliance", "compliance",
             ", which also takes the per-joint arrays\n`stiffness_nm_per_rad` and `damping_nms_per_rad` (12 values: "
             "r_hip_yaw r_hip_roll r_hip_pitch r_knee\nr_ankle_pitch r_ankle_roll, then l_*).") +
         simulator_section<walk_sim::ContactParams>("contact", "contact",
                                                    ", which also takes `solimp` (3 values in [0, 1]).") +
         simulator_section<walk_sim::SensorNoise>("sensor noise", "noise",
                                                  "; the draws are seeded by the config's `seed` key.") +
         simulator_section<walk_sim::GroundUnevenness>("uneven floor", "ground_unevenness",
                                                       ", which also takes `seed` (an integer, default 1).") +
         walk_control::parameter_table_markdown<walk_sim::Terrain>("simulator: ground error", "config/sim/sim.yaml",
                                                                   false) +
         "The rows are top-level keys of the simulator config (the obstacles are in the scenario file named by\n"
         "`scenario`).\n\n" +
         simulator_section<walk_sim::SensorFaultConfig>(
             "injected faults", "faults",
             ", which also takes the corner lists `bump_dead`, `bump_stuck`,\n`bump_noisy`, `bump_dropping` (names "
             "r_A .. l_D), the per-foot pairs `ft_spike_rate` and `ft_bias_n` [N],\n`imu_drift_rad_per_s` (3 "
             "values) and `seed`.") +
         simulator_section<walk_sim::StancePose>("initial pose", "initial_pose", ".");
}

}  // namespace

std::string parameters_markdown() {
  using walk_control::parameter_table_markdown;
  return "# Parameters\n\n"
         "Generated from each process's `ParamTable` (`walk_config/param_table.hpp`: the layers'\n"
         "`walk_control/*_controller.hpp`, `zmp_com_admittance.hpp`; the commander's\n"
         "`walk_commander/commander_params.hpp`; the planner's `walk_planner/gait_config.hpp` and\n"
         "`planner_keys.hpp`; the recorder's `walk_record/node/recorder.hpp`; the state publisher's\n"
         "`walk_viz/state_publisher_keys.hpp`; the drivers'\n"
         "`walk_runtime/driver_process.hpp`; the simulator's `walk_sim/src/sim_params.cpp`) by\n"
         "`walk_param_doc > docs/parameters.md`; the `param_doc` test fails when this file is stale.\n"
         "The default is the Params struct's own; the config files may set other values within the range.\n\n" +
         walk_control::layer_parameter_tables_markdown() +
         parameter_table_markdown<walk_commander::CommanderParams>("commander", "config/control/commander.yaml",
                                                                   false) +
         parameter_table_markdown<walk_commander::SumLimitKeys>("commander: sum_limits",
                                                                "config/control/commander.yaml", false) +
         "The rows are the keys of the commander config's `sum_limits:` section, which also takes `com_offset_m`\n"
         "(3 values, x y z [m], default 0.12 0.08 0.05).\n\n" +
         parameter_table_markdown<walk_planner::GaitConfig>("planner", "config/gait/walk_1kmh.yaml", false) +
         "The planner's rows are the keys of the gait file's `gait:` section, which also takes `first_swing`\n"
         "(`left` or `right`, default `left`).\n\n" +
         parameter_table_markdown<walk_planner::PlannerKeys>("planner process", "config/gait/walk_1kmh.yaml", false) +
         "Beside `urdf` (the robot description) and the `gait:` section.\n\n" +
         parameter_table_markdown<walk_record::node::RecorderKeys>(
             "recorder", "config/launch/walk_full.yaml`, the recorder's `set:", false) +
         "Beside the text keys `output`, `topics` (`allow`, `block`), `compression` (`zstd`, `lz4`, `none`) and\n"
         "`robot_description` (src/walk_record/src/node/recorder_main.cpp).\n\n" +
         parameter_table_markdown<walk_viz::StatePublisherKeys>("state publisher",
                                                                "config/launch/walk_full.yaml`, the "
                                                                "state publisher's `set:",
                                                                false) +
         "Beside `urdf`.\n\n" + driver_tables() + simulator_tables();
}

}  // namespace walk_docs
