#pragma once
// Named parameters of a node, declared once with unit, safe range and whether they may change while
// the node runs. Set over DDS (walkctl set NODE PARAM VALUE): a request is validated here and applied
// by the loop thread between two ticks, so a tick never sees a half-applied edit.
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace walk::runtime {

struct ParameterSpec {
  std::string name;
  std::string unit;
  double min = 0.0;
  double max = 0.0;
  bool live = true;  // may be set while active
  std::string description;
};

class ParameterTable {
 public:
  using Getter = std::function<double()>;
  // Applies a validated value; may still refuse it with a message (e.g. a cross-parameter rule).
  using Setter = std::function<std::string(double)>;

  // Declares a parameter bound to a variable: the variable is the single place its value lives.
  void declare(const ParameterSpec& spec, double* value);
  void declare(const ParameterSpec& spec, Getter get, Setter set);
  // Returns "" on success, else why not (unknown name, out of range, not live while running).
  std::string set(const std::string& name, double value, bool running);
  std::optional<double> get(const std::string& name) const;

  struct Entry {
    ParameterSpec spec;
    Getter get;
    Setter set;
  };
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  const Entry* find(const std::string& name) const;
  std::vector<Entry> entries_;
};

}  // namespace walk::runtime
