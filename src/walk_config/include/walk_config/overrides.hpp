#pragma once
// Command-line overrides `--set a.b.c=value`, applied to a parsed YAML tree before validation, so
// that an override is checked exactly like the file it replaces.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace walk::config {

struct Override {
  std::string key_path;  // dotted, e.g. gains.kp
  std::string value;     // YAML scalar or flow text, e.g. 0.5 or [1, 2]
};

// Parses "a.b=value"; throws ConfigError on a malformed item.
Override parse_override(const std::string& item);
// Sets each override in `root`, creating mappings as needed. Throws ConfigError when a path crosses a
// scalar or a sequence.
void apply_overrides(YAML::Node& root, const std::vector<Override>& overrides, const std::string& file);
// Collects the --set items from argv (both "--set k=v" and "--set=k=v").
std::vector<Override> overrides_from_args(int argc, const char* const* argv);

}  // namespace walk::config
