#include "walk_runtime/node_main.hpp"

#include <cstdio>
#include <exception>

#include "walk_runtime/node_args.hpp"

namespace walk::runtime {

int run_node(int argc, char** argv, const std::string& default_name, walk::msg::NodeRole role,
             const std::function<int(NodeRuntime&)>& body) {
  NodeOptions options = parse_node_args(argc, argv, default_name);  // exits on --help or a usage error
  options.role = role;
  NodeRuntime node(options);
  try {
    return body(node);
  } catch (const std::exception& e) {
    // Exit 2 only for a configuration the process refused (the launcher does not restart those);
    // a failure after configuring is 1, which a restart policy may retry.
    const bool configured = node.state() != walk::msg::NodeState::STATE_UNCONFIGURED;
    std::fprintf(stderr, "[%s] %s\n", options.name.c_str(), e.what());
    node.fail(e.what());
    return configured ? 1 : 2;
  }
}

}  // namespace walk::runtime
