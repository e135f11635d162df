#pragma once
// The whole of docs/parameters.md: every process's parameter tables (the feedback layers', the commander's,
// the planner's, the simulator's), rendered from their ParamTable rows (walk_config/param_table.hpp,
// walk_control/param_doc.hpp). Printed by walk_param_doc; the param_doc test fails when the file is stale.
#include <string>

namespace walk_docs {

std::string parameters_markdown();

}  // namespace walk_docs
