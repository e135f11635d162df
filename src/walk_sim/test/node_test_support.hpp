#pragma once
// Fixtures of the simulator-process tests: the repository's config files with absolute paths.
#include <string>

#include "sim_node_config.hpp"

namespace walk_sim::node::test {

inline std::string repo_path(const std::string& relative) { return std::string(WALK_SOURCE_ROOT) + "/" + relative; }

/// config/sim/sim.yaml with the URDF and scenario made absolute (the tests do not run at the root).
inline SimNodeConfig repo_sim_config(const std::string& scenario = "config/scenarios/flat.yaml",
                                     std::vector<walk::config::Override> overrides = {}) {
  overrides.push_back({"urdf", repo_path("config/robot/surena_v.urdf")});
  overrides.push_back({"scenario", repo_path(scenario)});
  return load_sim_node_config(walk::config::ConfigReader::load(repo_path("config/sim/sim.yaml"), overrides));
}

}  // namespace walk_sim::node::test
