#pragma once
// The layers' parameter tables as the Markdown of docs/parameters.md, rendered from their ParamTable
// rows (name, unit, default, range, live flag, description), so the doc cannot drift from the code.
#include <string>

namespace walk_control {

/// The whole of docs/parameters.md.
std::string parameter_tables_markdown();

}  // namespace walk_control
