#include "walk_commander/parameters_doc.hpp"

#include "walk_commander/commander_params.hpp"
#include "walk_control/param_doc.hpp"

namespace walk_commander {

std::string parameters_markdown() {
  return "# Parameters\n\n"
         "Generated from each process's `ParamTable` (the layers' `walk_control/*_controller.hpp`,\n"
         "`zmp_com_admittance.hpp`; the commander's `walk_commander/commander_params.hpp`) by\n"
         "`walk_param_doc > docs/parameters.md`; the `param_doc` test fails when this file is stale. The default\n"
         "is the Params struct's own; the files under `config/control/` may set other values within the range.\n\n" +
         walk_control::layer_parameter_tables_markdown() +
         walk_control::parameter_table_markdown<CommanderParams>("commander", "config/control/commander.yaml", false);
}

}  // namespace walk_commander
