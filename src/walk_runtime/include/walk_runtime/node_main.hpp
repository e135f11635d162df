#pragma once
// The shape every process's main() shares, made once: parse the common command line (a usage error
// exits 2), create the node, run `body`; an exception from configuration or the loop is printed with
// the node's name, reported as the node's error state over DDS, and exits 2.
#include <functional>
#include <string>

#include "walk_runtime/node.hpp"

namespace walk::runtime {

// `body` configures the node from node.load_config(), calls node.configured() and returns
// node.spin(...)'s exit code.
int run_node(int argc, char** argv, const std::string& default_name, walk::msg::NodeRole role,
             const std::function<int(NodeRuntime&)>& body);

}  // namespace walk::runtime
