#include "walk_runtime/node_args.hpp"

#include <stdexcept>

namespace walk::runtime {

NodeOptions parse_node_args(int argc, const char* const* argv, const std::string& default_name) {
  NodeOptions options;
  options.name = default_name;
  const std::string usage = std::string("usage: ") + (argc > 0 ? argv[0] : "node") +
                            " [--name NAME] [--config FILE.yaml] [--set key=value]... [--inactive]";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if ((arg == "--name" || arg == "--config" || arg == "--set") && !has_value) {
      throw std::invalid_argument(arg + " needs a value; " + usage);
    }
    if (arg == "--name") {
      options.name = argv[++i];
    } else if (arg == "--config") {
      options.config_path = argv[++i];
    } else if (arg == "--set") {
      options.overrides.push_back(config::parse_override(argv[++i]));
    } else if (arg.rfind("--set=", 0) == 0) {
      options.overrides.push_back(config::parse_override(arg.substr(6)));
    } else if (arg == "--inactive") {
      options.start_active = false;
    } else {
      throw std::invalid_argument("unknown option '" + arg + "'; " + usage);
    }
  }
  if (options.name.empty() || options.name.size() > 31) {
    throw std::invalid_argument("--name: expected 1 to 31 characters");
  }
  return options;
}

}  // namespace walk::runtime
