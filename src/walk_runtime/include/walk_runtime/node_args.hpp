#pragma once
// The command line every process of the stack accepts:
//   PROGRAM [--name NAME] [--config FILE.yaml] [--set key.path=value]... [--inactive] [--check-config]
//           [--help] [--version]
#include <string>
#include <vector>

#include "walk_config/overrides.hpp"
#include "walk_interfaces/topics.hpp"

namespace walk::runtime {

struct NodeOptions {
  std::string name;
  std::string config_path;  // empty: defaults only
  std::vector<config::Override> overrides;
  bool start_active = true;                                    // --inactive: configure, then wait for `walkctl enable`
  bool check_config = false;                                   // --check-config: check, exit 0/2, no DDS (node.hpp)
  walk::msg::NodeRole role = walk::msg::NodeRole::ROLE_OTHER;  // set by the process, not the command line
};

// On CLI11 (command_line.hpp). --help and --version print and exit 0; an unknown or incomplete option
// prints the shared error shape and exits 2 (nothing has started when a process parses its arguments).
NodeOptions parse_node_args(int argc, const char* const* argv, const std::string& default_name);

}  // namespace walk::runtime
