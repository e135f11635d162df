#include "walk_config/overrides.hpp"

#include <sstream>

#include "walk_config/config_reader.hpp"

namespace walk::config {

Override parse_override(const std::string& item) {
  const auto eq = item.find('=');
  if (eq == std::string::npos || eq == 0 || item.front() == '.' || item[eq - 1] == '.') {
    throw ConfigError("--set " + item + ": expected key.path=value");
  }
  return {item.substr(0, eq), item.substr(eq + 1)};
}

void apply_overrides(YAML::Node& root, const std::vector<Override>& overrides, const std::string& file) {
  for (const auto& item : overrides) {
    std::vector<std::string> parts;
    std::stringstream keys(item.key_path);
    for (std::string part; std::getline(keys, part, '.');) parts.push_back(part);
    // yaml-cpp nodes are handles: walk by reassigning a copy, never by assigning to a child.
    YAML::Node node = root;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (node[parts[i]].IsDefined() && !node[parts[i]].IsMap()) {
        throw ConfigError(file + ": --set " + item.key_path + ": " + parts[i] + " is not a mapping");
      }
      if (!node[parts[i]].IsDefined()) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[parts[i]]);
    }
    try {
      node[parts.back()] = YAML::Load(item.value);
    } catch (const YAML::Exception& e) {
      throw ConfigError(file + ": --set " + item.key_path + ": value is not valid YAML: " + e.what());
    }
  }
}

std::vector<Override> overrides_from_args(int argc, const char* const* argv) {
  std::vector<Override> out;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--set" && i + 1 < argc) {
      out.push_back(parse_override(argv[++i]));
    } else if (arg.rfind("--set=", 0) == 0) {
      out.push_back(parse_override(arg.substr(6)));
    }
  }
  return out;
}

}  // namespace walk::config
