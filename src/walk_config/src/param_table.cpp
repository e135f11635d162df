#include "walk_config/param_table.hpp"

#include <sstream>

namespace walk::config::detail {

std::string out_of_range_message(std::string_view name, double value, double min, double max, std::string_view unit) {
  std::ostringstream out;
  out.precision(6);
  out << "parameter '" << name << "' = " << value << " " << unit << " is outside its safe range [" << min << ", " << max
      << "] " << unit;
  return out.str();
}

std::string unknown_name_message(std::string_view name, const std::vector<std::string_view>& known) {
  std::ostringstream out;
  out << "unknown parameter '" << name << "'; known:";
  for (const auto& k : known) out << " " << k;
  return out.str();
}

std::string not_live_message(std::string_view name) {
  return "parameter '" + std::string(name) + "' is not live-tunable; change it at configure time";
}

std::string not_a_flag_message(std::string_view name, double value) {
  std::ostringstream out;
  out << "parameter '" << name << "' = " << value << " is a flag: expected 1 (on) or 0 (off)";
  return out.str();
}

std::string not_whole_message(std::string_view name, double value) {
  std::ostringstream out;
  out.precision(6);
  out << "parameter '" << name << "' = " << value << ": expected a whole number";
  return out.str();
}

}  // namespace walk::config::detail
