#include "walk_docs/parameters_doc.hpp"

#include "walk_commander/commander_params.hpp"
#include "walk_control/param_doc.hpp"
#include "walk_planner/gait_config.hpp"
#include "walk_sim/sim_config.hpp"

namespace walk_docs {

std::string parameters_markdown() {
  using walk_control::parameter_table_markdown;
  return "# Parameters\n\n"
         "Generated from each process's `ParamTable` (`walk_config/param_table.hpp`: the layers'\n"
         "`walk_control/*_controller.hpp`, `zmp_com_admittance.hpp`; the commander's\n"
         "`walk_commander/commander_params.hpp`; the planner's `walk_planner/gait_config.hpp`; the simulator's\n"
         "`walk_sim/src/sim_params.cpp`) by `walk_param_doc > docs/parameters.md`; the `param_doc` test fails when\n"
         "this file is stale. The default is the Params struct's own; the config files may set other values within\n"
         "the range.\n\n" +
         walk_control::layer_parameter_tables_markdown() +
         parameter_table_markdown<walk_commander::CommanderParams>("commander", "config/control/commander.yaml",
                                                                   false) +
         parameter_table_markdown<walk_planner::GaitConfig>("planner", "config/gait/walk_1kmh.yaml", false) +
         "The planner's rows are the keys of the gait file's `gait:` section, which also takes `num_steps` (an\n"
         "integer, 1 to 1000, default 10) and `first_swing` (`left` or `right`, default `left`).\n\n" +
         parameter_table_markdown<walk_sim::SensorNoise>("simulator: sensor noise", "config/sim/sim.yaml", false) +
         "The rows are the keys of the simulator config's `noise:` section; the draws are seeded by its `seed` "
         "key.\n\n" +
         parameter_table_markdown<walk_sim::GroundUnevenness>("simulator: uneven floor", "config/sim/sim.yaml", false) +
         "The rows are the keys of its `ground_unevenness:` section, which also takes `seed` (an integer, default\n"
         "1). The simulator's other sections (PD gains, compliance, contact, faults, initial pose) are documented\n"
         "in config/sim/sim.yaml.\n";
}

}  // namespace walk_docs
