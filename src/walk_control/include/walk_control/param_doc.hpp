#pragma once
// Parameter tables as the Markdown of docs/parameters.md, rendered from ParamTable rows (name, unit,
// default, range, live flag, description), so the doc cannot drift from the code. The whole file is put
// together where every table is known (walk_docs/parameters_doc.hpp).
#include <string>

#include "walk_config/param_table.hpp"

namespace walk_control {

namespace detail {
std::string doc_number(double value);
std::string doc_flag(double value);      // "on" / "off"
std::string doc_cell(const char* text);  // a '|' in the text would end the cell
std::string doc_table_head(const char* process, const char* config_file, bool settable_over_dds);
}  // namespace detail

/// The rows alone, for a second law of the same process (its table continues the process's).
template <class Params>
std::string parameter_rows_markdown(const walk::config::ParamTable<Params>& table) {
  std::string out;
  for (const auto& spec : table) {
    const bool flag = spec.type == walk::config::ParamType::kFlag;
    const std::string value = flag ? detail::doc_flag(spec.default_value()) : detail::doc_number(spec.default_value());
    const std::string range =
        flag ? std::string("on, off") : "[" + detail::doc_number(spec.min) + ", " + detail::doc_number(spec.max) + "]";
    out += std::string("| `") + spec.name + "` | " + spec.unit + " | " + value + " | " + range + " | " +
           (spec.live_tunable ? "yes" : "no") + " | " + detail::doc_cell(spec.description) + " |\n";
  }
  return out + "\n";
}
template <class Params>
std::string parameter_rows_markdown() {
  return parameter_rows_markdown(Params::describe());
}

/// One process's table: its rows, where its config lives and whether `walkctl set` reaches it.
template <typename Params>
std::string parameter_table_markdown(const char* process, const char* config_file, bool settable_over_dds = true) {
  return detail::doc_table_head(process, config_file, settable_over_dds) + parameter_rows_markdown<Params>();
}

/// The four feedback layers' tables.
std::string layer_parameter_tables_markdown();

}  // namespace walk_control
