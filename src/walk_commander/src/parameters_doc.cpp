#include "walk_commander/parameters_doc.hpp"

#include "walk_commander/commander_params.hpp"
#include "walk_control/param_doc.hpp"
#include "walk_planner/gait_config.hpp"

namespace walk_commander {

std::string parameters_markdown() {
  return "# Parameters\n\n"
         "Generated from each process's `ParamTable` (`walk_config/param_table.hpp`: the layers'\n"
         "`walk_control/*_controller.hpp`, `zmp_com_admittance.hpp`; the commander's\n"
         "`walk_commander/commander_params.hpp`; the planner's `walk_planner/gait_config.hpp`) by\n"
         "`walk_param_doc > docs/parameters.md`; the `param_doc` test fails when this file is stale. The default\n"
         "is the Params struct's own; the files under `config/control/` may set other values within the range.\n\n" +
         walk_control::layer_parameter_tables_markdown() +
         walk_control::parameter_table_markdown<CommanderParams>("commander", "config/control/commander.yaml", false) +
         walk_control::parameter_table_markdown<walk_planner::GaitConfig>("planner", "config/gait/walk_1kmh.yaml",
                                                                          false) +
         "The planner's rows are the keys of the gait file's `gait:` section, which also takes `num_steps` (an\n"
         "integer, 1 to 1000, default 10) and `first_swing` (`left` or `right`, default `left`).\n";
}

}  // namespace walk_commander
