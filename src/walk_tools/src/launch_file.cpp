#include "walk_tools/launch_file.hpp"

#include <yaml-cpp/yaml.h>

#include "walk_config/config_reader.hpp"

namespace walk::tools {
namespace {

RestartPolicy restart_policy(const config::ConfigReader& item) {
  const std::string text = item.choice_or("restart", "never", {"never", "on_failure", "always"});
  if (text == "always") return RestartPolicy::kAlways;
  if (text == "on_failure") return RestartPolicy::kOnFailure;
  return RestartPolicy::kNever;
}

// The overrides of one process, from its `set:` mapping (flattened to dotted keys).
void flatten(const YAML::Node& node, const std::string& prefix, std::vector<config::Override>& out) {
  for (const auto& item : node) {
    const std::string key = prefix.empty() ? item.first.Scalar() : prefix + "." + item.first.Scalar();
    if (item.second.IsMap()) {
      flatten(item.second, key, out);
    } else {
      YAML::Emitter emitter;
      emitter << YAML::Flow << item.second;
      out.push_back({key, emitter.c_str()});
    }
  }
}

ProcessSpec load_process(const config::ConfigReader& item) {
  ProcessSpec spec;
  spec.name = item.text("name");
  if (spec.name.empty() || spec.name.size() > 31) item.fail("name", "1 to 31 characters", YAML::Node(spec.name));
  spec.executable = item.text("executable");
  spec.config = item.text_or("config", "");
  spec.args = item.texts_or("args", {});
  spec.restart = restart_policy(item);
  spec.restart_delay_s = item.number_or("restart_delay_s", 0.5, 0.0, 60.0);
  spec.autostart = item.flag_or("autostart", true);
  spec.required = item.flag_or("required", false);
  if (item.has("set")) {
    const auto set = item.section("set");  // marks the key read; its content is the process's to check
    (void)set;
  }
  return spec;
}

}  // namespace

LaunchSpec load_launch_file(const std::string& path, const std::vector<config::Override>& overrides) {
  // Split the overrides: launch-level keys stay here, "PROCESS.key" ones go to that process.
  std::vector<config::Override> launch_level;
  std::vector<config::Override> per_process;
  for (const auto& o : overrides) {
    (o.key_path.find('.') == std::string::npos ? launch_level : per_process).push_back(o);
  }
  const auto cfg = config::ConfigReader::load(path, launch_level);
  LaunchSpec spec;
  spec.file = path;
  spec.duration_s = cfg.number_or("duration_s", 0.0, 0.0, 1e6);
  spec.sigint_timeout_s = cfg.number_or("sigint_timeout_s", 5.0, 0.0, 60.0);
  spec.sigterm_timeout_s = cfg.number_or("sigterm_timeout_s", 5.0, 0.0, 60.0);
  const YAML::Node root = YAML::LoadFile(path);
  const auto items = cfg.sections("processes");
  for (std::size_t i = 0; i < items.size(); ++i) {
    ProcessSpec process = load_process(items[i]);
    items[i].finish();
    if (root["processes"][i]["set"]) flatten(root["processes"][i]["set"], "", process.overrides);
    for (const auto& spec_of : spec.processes) {
      if (spec_of.name == process.name)
        items[i].fail("name", "a name not used by another process", YAML::Node(process.name));
    }
    spec.processes.push_back(process);
  }
  for (const auto& o : per_process) {
    const std::string target = o.key_path.substr(0, o.key_path.find('.'));
    bool found = false;
    for (auto& process : spec.processes) {
      if (process.name == target) {
        process.overrides.push_back({o.key_path.substr(target.size() + 1), o.value});
        found = true;
      }
    }
    if (!found) throw config::ConfigError(path + ": --set " + o.key_path + ": no process named '" + target + "'");
  }
  cfg.finish();
  return spec;
}

void start_inactive(LaunchSpec& spec, const std::string& name) {
  for (auto& process : spec.processes) {
    if (process.name == name) {
      process.args.push_back("--inactive");
      return;
    }
  }
  throw config::ConfigError(spec.file + ": --inactive " + name + ": no process named '" + name + "'");
}

std::vector<std::string> command_line(const ProcessSpec& spec) {
  std::vector<std::string> argv{spec.executable, "--name", spec.name};
  if (!spec.config.empty()) {
    argv.push_back("--config");
    argv.push_back(spec.config);
  }
  for (const auto& o : spec.overrides) {
    argv.push_back("--set");
    argv.push_back(o.key_path + "=" + o.value);
  }
  argv.insert(argv.end(), spec.args.begin(), spec.args.end());
  return argv;
}

}  // namespace walk::tools
