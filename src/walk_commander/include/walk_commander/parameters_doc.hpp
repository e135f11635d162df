#pragma once
// The whole of docs/parameters.md: the feedback layers' tables and the commander's, from their ParamTable
// rows (walk_control/param_doc.hpp). Printed by walk_param_doc; the param_doc test fails when the file
// is stale.
#include <string>

namespace walk_commander {

std::string parameters_markdown();

}  // namespace walk_commander
