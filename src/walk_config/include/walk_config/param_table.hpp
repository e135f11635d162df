#pragma once
// The declared parameter schema every process shares (the layers, the commander, the planner, the
// simulator): one row per field of a plain Params struct (a number, a whole number or an on/off flag), with
// its unit, safe range (hard limits), whether it may change while walking and what it means; the default is
// the struct's own initializer. The same rows read the config (read_params), validate at configure time and
// on live edits, are exposed over DDS as the node's parameters, and render docs/parameters.md (walk_param_doc).

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "walk_config/config_reader.hpp"

namespace walk::config {

/// Empty on success, else a message naming the parameter and what was wrong.
using ErrorMessage = std::optional<std::string>;

/// What a row holds: a real number, a whole number (counts, seeds) or an on/off flag (YAML true / false).
/// Over DDS and in `walkctl set` every kind is a number: a flag is 0 or 1, an integer a whole number.
enum class ParamType { kNumber, kInteger, kFlag };

template <typename Params>
struct ParamSpec {
  ParamSpec(const char* row_name, const char* row_unit, double Params::*field, double row_min, double row_max,
            bool live, const char* meaning)
      : ParamSpec(row_name, row_unit, row_min, row_max, live, meaning, ParamType::kNumber, field) {}
  ParamSpec(const char* row_name, const char* row_unit, int Params::*field, int row_min, int row_max, bool live,
            const char* meaning)
      : ParamSpec(row_name, row_unit, row_min, row_max, live, meaning, ParamType::kInteger, field) {}
  ParamSpec(const char* row_name, bool Params::*field, bool live, const char* meaning)
      : ParamSpec(row_name, "on/off", 0.0, 1.0, live, meaning, ParamType::kFlag, field) {}

  const char* name;
  const char* unit;
  double min;
  double max;
  bool live_tunable;  ///< false: configuration-time only (e.g. safety clamps)
  const char* description;
  ParamType type = ParamType::kNumber;

  /// The field's value as a number (a flag: 0 or 1).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
  // GCC 12 takes the visit's alternatives a row does not hold for reads of uninitialised fields (and, on a
  // struct smaller than a double, for reads past its end).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Warray-bounds"
#endif
  double get(const Params& params) const {
    return std::visit([&params](auto field) { return static_cast<double>(params.*field); }, field_);
  }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
  /// Stores a value already checked by check_value.
  void put(Params& params, double value) const {
    std::visit(
        [&params, value](auto field) {
          using Value = std::remove_reference_t<decltype(params.*field)>;
          if constexpr (std::is_same_v<Value, bool>) {
            params.*field = value != 0.0;
          } else {
            params.*field = static_cast<Value>(value);
          }
        },
        field_);
  }
  /// The default is the Params struct's own initializer, so it cannot drift from the table.
  double default_value() const {
    const Params defaults{};
    return get(defaults);
  }

 private:
  using Field = std::variant<double Params::*, int Params::*, bool Params::*>;
  ParamSpec(const char* row_name, const char* row_unit, double row_min, double row_max, bool live, const char* meaning,
            ParamType row_type, Field field)
      : name(row_name),
        unit(row_unit),
        min(row_min),
        max(row_max),
        live_tunable(live),
        description(meaning),
        type(row_type),
        field_(field) {}

  Field field_;
};

template <typename Params>
using ParamTable = std::vector<ParamSpec<Params>>;

namespace detail {
std::string out_of_range_message(std::string_view name, double value, double min, double max, std::string_view unit);
std::string unknown_name_message(std::string_view name, const std::vector<std::string_view>& known);
std::string not_live_message(std::string_view name);
std::string not_a_flag_message(std::string_view name, double value);
std::string not_whole_message(std::string_view name, double value);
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
  if (spec.type == ParamType::kFlag && value != 0.0 && value != 1.0)
    return detail::not_a_flag_message(spec.name, value);
  if (spec.type == ParamType::kInteger && std::isfinite(value) && value != std::floor(value)) {
    return detail::not_whole_message(spec.name, value);
  }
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
  spec->put(params, value);
  return std::nullopt;
}

template <typename Params>
std::optional<double> get_param_in(const Params& params, const ParamTable<Params>& table, std::string_view name) {
  const ParamSpec<Params>* spec = find_param(table, name);
  if (spec == nullptr) return std::nullopt;
  return spec->get(params);
}

/// Reads every row's key from `cfg` (range-checked by the reader; a key left out keeps the field's value)
/// into `params`: a number, a whole number in range, or a flag (true / false). Throws ConfigError naming the
/// file, the key and what was expected.
template <typename Params>
void read_params(const ConfigReader& cfg, const ParamTable<Params>& table, Params& params) {
  for (const auto& spec : table) {
    const double now = spec.get(params);
    switch (spec.type) {
      case ParamType::kNumber: spec.put(params, cfg.number_or(spec.name, now, spec.min, spec.max)); break;
      case ParamType::kInteger:
        spec.put(params, cfg.integer_or(spec.name, static_cast<int>(now), static_cast<int>(spec.min),
                                        static_cast<int>(spec.max)));
        break;
      case ParamType::kFlag: spec.put(params, cfg.flag_or(spec.name, now != 0.0) ? 1.0 : 0.0); break;
    }
  }
}

/// Checks every field against its row; the first violation is reported.
template <typename Params>
ErrorMessage validate_in(const Params& params, const ParamTable<Params>& table) {
  for (const auto& spec : table) {
    if (auto error = check_value(spec, spec.get(params))) return error;
  }
  return std::nullopt;
}

}  // namespace walk::config
