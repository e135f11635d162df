#pragma once
// The command line every process of the stack accepts:
//   PROGRAM [--name NAME] [--config FILE.yaml] [--set key.path=value]... [--inactive]
#include <string>
#include <vector>

#include "walk_interfaces/topics.hpp"
#include "walk_config/overrides.hpp"

namespace walk::runtime {

struct NodeOptions {
  std::string name;
  std::string config_path;  // empty: defaults only
  std::vector<config::Override> overrides;
  bool start_active = true;  // --inactive: configure, then wait for `walkctl enable`
  walk::msg::NodeRole role = walk::msg::NodeRole::ROLE_OTHER;  // set by the process, not the command line
};

// Throws std::invalid_argument with a usage line on an unknown or incomplete option.
NodeOptions parse_node_args(int argc, const char* const* argv, const std::string& default_name);

}  // namespace walk::runtime
