#pragma once
// The declared parameter schema every process shares (the layers, the commander, the planner): one row per
// number of a plain Params struct, with its unit, safe range (hard limits), whether it may change while
// walking and what it means; the default is the struct's own initializer. The same rows read the config
// (read_params), validate at configure time and on live edits, are exposed over DDS as the node's
// parameters, and render docs/parameters.md (walk_param_doc).

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "walk_config/config_reader.hpp"

namespace walk::config {

/// Empty on success, else a message naming the parameter and what was wrong.
using ErrorMessage = std::optional<std::string>;

template <typename Params>
struct ParamSpec {
  const char* name;
  const char* unit;
  double Params::*field;
  double min;
  double max;
  bool live_tunable;  ///< false: configuration-time only (e.g. safety clamps)
  const char* description;

  /// The default is the Params struct's own initializer, so it cannot drift from the table.
  double default_value() const { return Params{}.*field; }
};

template <typename Params>
using ParamTable = std::vector<ParamSpec<Params>>;

namespace detail {
std::string out_of_range_message(std::string_view name, double value, double min, double max, std::string_view unit);
std::string unknown_name_message(std::string_view name, const std::vector<std::string_view>& known);
std::string not_live_message(std::string_view name);
}  // namespace detail

template <typename Params>
const ParamSpec<Params>* find_param(const ParamTable<Params>& table, std::string_view name) {
  for (const auto& spec : table) {
    if (name == spec.name) return &spec;
  }
  return nullptr;
}

template <typename Params>
ErrorMessage check_value(const ParamSpec<Params>& spec, double value) {
  if (std::isfinite(value) && value >= spec.min && value <= spec.max) return std::nullopt;
  return detail::out_of_range_message(spec.name, value, spec.min, spec.max, spec.unit);
}

enum class Edit { kConfigure, kLive };

/// Sets `name` to `value` after checking name, range and (for live edits) the live flag; leaves params
/// unchanged on error.
template <typename Params>
ErrorMessage set_param_in(Params& params, const ParamTable<Params>& table, std::string_view name, double value,
                          Edit edit) {
  const ParamSpec<Params>* spec = find_param(table, name);
  if (spec == nullptr) {
    std::vector<std::string_view> known;
    for (const auto& row : table) known.emplace_back(row.name);
    return detail::unknown_name_message(name, known);
  }
  if (edit == Edit::kLive && !spec->live_tunable) return detail::not_live_message(name);
  if (auto error = check_value(*spec, value)) return error;
  params.*(spec->field) = value;
  return std::nullopt;
}

template <typename Params>
std::optional<double> get_param_in(const Params& params, const ParamTable<Params>& table, std::string_view name) {
  const ParamSpec<Params>* spec = find_param(table, name);
  if (spec == nullptr) return std::nullopt;
  return params.*(spec->field);
}

/// Reads every row's key from `cfg` (range-checked by the reader; a key left out keeps the field's value)
/// into `params`. Throws ConfigError naming the file, the key and the range.
template <typename Params>
void read_params(const ConfigReader& cfg, const ParamTable<Params>& table, Params& params) {
  for (const auto& spec : table) {
    params.*(spec.field) = cfg.number_or(spec.name, params.*(spec.field), spec.min, spec.max);
  }
}

/// Checks every field against its row; the first violation is reported.
template <typename Params>
ErrorMessage validate_in(const Params& params, const ParamTable<Params>& table) {
  for (const auto& spec : table) {
    if (auto error = check_value(spec, params.*(spec.field))) return error;
  }
  return std::nullopt;
}

}  // namespace walk::config
