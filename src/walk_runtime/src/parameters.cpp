#include "walk_runtime/parameters.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace walk::runtime {

void ParameterTable::declare(const ParameterSpec& spec, double* value) {
  declare(
      spec, [value] { return *value; },
      [value](double v) {
        *value = v;
        return std::string();
      });
}

void ParameterTable::declare(const ParameterSpec& spec, Getter get, Setter set) {
  if (find(spec.name) != nullptr) throw std::logic_error("parameter declared twice: " + spec.name);
  if (!(spec.min <= spec.max)) throw std::logic_error("parameter " + spec.name + ": min > max");
  const double now = get();
  if (!(now >= spec.min && now <= spec.max)) {
    std::ostringstream out;
    out << "parameter " << spec.name << " = " << now << " is outside its range [" << spec.min << ", " << spec.max
        << "]";
    throw std::invalid_argument(out.str());
  }
  entries_.push_back({spec, std::move(get), std::move(set)});
}

const ParameterTable::Entry* ParameterTable::find(const std::string& name) const {
  for (const auto& entry : entries_) {
    if (entry.spec.name == name) return &entry;
  }
  return nullptr;
}

std::string ParameterTable::set(const std::string& name, double value, bool running) {
  const Entry* entry = find(name);
  if (entry == nullptr) {
    std::string known;
    for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.spec.name;
    return "unknown parameter '" + name + "' (known: " + (known.empty() ? "none" : known) + ")";
  }
  if (!std::isfinite(value) || value < entry->spec.min || value > entry->spec.max) {
    std::ostringstream out;
    out << name << ": " << value << " is outside [" << entry->spec.min << ", " << entry->spec.max << "]"
        << (entry->spec.unit.empty() ? "" : " " + entry->spec.unit);
    return out.str();
  }
  if (running && !entry->spec.live) return name + ": not live-tunable; disable the node first";
  return entry->set(value);
}

std::optional<double> ParameterTable::get(const std::string& name) const {
  const Entry* entry = find(name);
  if (entry == nullptr) return std::nullopt;
  return entry->get();
}

}  // namespace walk::runtime
