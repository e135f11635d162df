#pragma once
// Small helpers to write MJCF attribute values with full double precision.
#include <initializer_list>
#include <sstream>
#include <string>

namespace walk_sim::mjcf {

inline std::string num(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

inline std::string nums(std::initializer_list<double> values) {
  std::string text;
  for (double v : values) {
    if (!text.empty()) text += ' ';
    text += num(v);
  }
  return text;
}

}  // namespace walk_sim::mjcf
