#include "walk_tools/launch_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "walk_config/config_reader.hpp"

namespace walk::tools {
namespace {

namespace fs = std::filesystem;

// Bounds on what a launch file can make the loader do: YAML aliases can nest a mapping in itself or
// repeat a value exponentially, and include: can name one file many times over (found by fuzzing).
constexpr int kMaxDepth = 64;
constexpr std::size_t kMaxValues = 100000;  // values walked in one file
constexpr std::size_t kMaxFiles = 256;      // launch files read for one launch

RestartPolicy restart_policy(const config::ConfigReader& item) {
  const std::string text = item.choice_or("restart", "never", {"never", "on_failure", "always"});
  if (text == "always") return RestartPolicy::kAlways;
  if (text == "on_failure") return RestartPolicy::kOnFailure;
  return RestartPolicy::kNever;
}

// The overrides of one process, from its `set:` mapping (flattened to dotted keys).
void flatten(const YAML::Node& node, const std::string& prefix, std::vector<config::Override>& out, int depth,
             const std::string& path) {
  if (depth > kMaxDepth)
    throw config::ConfigError(path + ": " + prefix + ": nested deeper than " + std::to_string(kMaxDepth) +
                              " levels (a YAML alias inside itself?)");
  for (const auto& item : node) {
    const std::string key = prefix.empty() ? item.first.Scalar() : prefix + "." + item.first.Scalar();
    if (item.second.IsMap()) {
      flatten(item.second, key, out, depth + 1, path);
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
  spec.restart_limit = static_cast<unsigned>(item.integer_or("restart_limit", spec.restart_limit, 0, 1000000));
  spec.autostart = item.flag_or("autostart", true);
  spec.required = item.flag_or("required", false);
  spec.identity = item.text_or("identity", spec.name);
  spec.container = item.text_or("container", "");
  if (item.has("set")) {
    const auto set = item.section("set");  // marks the key read; its content is the process's to check
    (void)set;
  }
  return spec;
}

bool is_arg_name(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  for (const char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

std::string joined(const std::set<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out.empty() ? "none" : out;
}

// The path a file is known by in the include chain. The error_code form: a path the system refuses (a
// name too long) is the launch file's error, not an exception of another kind (found by fuzzing).
std::string canonical_name(const fs::path& path) {
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(path, error);
  if (error) throw config::ConfigError(path.string() + ": cannot resolve the path: " + error.message());
  return canonical.string();
}

YAML::Node load_mapping(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw config::ConfigError(path + ": cannot open the file");
  // A directory opens, then its first read throws std::ios_base::failure (found by fuzzing).
  std::error_code error;
  if (fs::is_directory(path, error)) throw config::ConfigError(path + ": is a directory, expected a YAML file");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw config::ConfigError(path + ": not valid YAML: " + e.what());
  } catch (const std::ios_base::failure& e) {
    throw config::ConfigError(path + ": cannot read the file: " + e.what());
  }
  if (!root.IsMap()) throw config::ConfigError(path + ": expected a mapping at the top level");
  return root;
}

// Reads a launch file and the files it includes into one LaunchSpec, with the args of the whole tree.
class LaunchLoader {
 public:
  explicit LaunchLoader(const LaunchArgs& command_line_args) : values_(command_line_args) {}

  void load(const std::string& path, const std::vector<config::Override>& launch_level, LaunchSpec& spec) {
    const bool top = chain_.empty();
    if (++files_read_ > kMaxFiles)
      throw config::ConfigError(path + ": more than " + std::to_string(kMaxFiles) +
                                " launch files read through include: (one file included many times over?)");
    chain_.push_back(canonical_name(path));
    YAML::Node root = load_mapping(path);
    config::apply_overrides(root, launch_level, path);
    declare_args(root, path);
    values_walked_ = 0;
    substitute_all(root, "", path, 0);
    const config::ConfigReader cfg(root, path);
    if (cfg.has("args")) (void)cfg.section("args");  // read above, before the substitution
    const double duration_s = cfg.number_or("duration_s", 0.0, 0.0, 1e6);
    const double sigint_timeout_s = cfg.number_or("sigint_timeout_s", 5.0, 0.0, 60.0);
    const double sigterm_timeout_s = cfg.number_or("sigterm_timeout_s", 5.0, 0.0, 60.0);
    if (top) {  // an included file's are checked, the top file's hold
      spec.duration_s = duration_s;
      spec.sigint_timeout_s = sigint_timeout_s;
      spec.sigterm_timeout_s = sigterm_timeout_s;
    }
    const auto includes = cfg.texts_or("include", {});
    for (std::size_t i = 0; i < includes.size(); ++i) include(cfg, i, includes[i], spec);
    if (cfg.has("processes") || includes.empty()) add_processes(cfg, root, spec);
    cfg.finish();
    chain_.pop_back();
  }

  // After the whole tree: every --arg must be declared by one of its files.
  void check_command_line_args(const LaunchArgs& command_line_args, const std::string& path) const {
    for (const auto& [name, value] : command_line_args) {
      if (declared_.count(name) == 0)
        throw config::ConfigError(path + ": --arg " + name + ": expected an arg the launch declares (" +
                                  joined(declared_) + "), got '" + name + "'");
    }
  }

 private:
  // The file's args: (a mapping NAME: default) join the values unless already set (--arg, an includer).
  void declare_args(const YAML::Node& root, const std::string& path) {
    if (!root["args"]) return;
    const YAML::Node args = root["args"];
    if (!args.IsMap()) throw config::ConfigError(path + ": args: expected a mapping NAME: default");
    for (const auto& item : args) {
      const std::string name = item.first.Scalar();
      if (!is_arg_name(name))
        throw config::ConfigError(path + ": args." + name + ": expected a name of letters, digits and '_'");
      if (!item.second.IsNull() && !item.second.IsScalar())
        throw config::ConfigError(path + ": args." + name + ": expected a default value (text, a number), got " +
                                  (item.second.IsMap() ? "a mapping" : "a list"));
      declared_.insert(name);
      if (values_.count(name) != 0) continue;
      if (item.second.IsNull())
        throw config::ConfigError(path + ": args." + name + ": no default, so expected --arg " + name +
                                  "=VALUE on the command line");
      values_[name] = item.second.Scalar();
    }
  }

  // $(var NAME) -> the arg's value, in every string value (the defaults under args: stay as written).
  void substitute_all(YAML::Node node, const std::string& key_path, const std::string& path, int depth) {
    if (depth > kMaxDepth)
      throw config::ConfigError(path + ": " + key_path + ": nested deeper than " + std::to_string(kMaxDepth) +
                                " levels (a YAML alias inside itself?)");
    if (++values_walked_ > kMaxValues)
      throw config::ConfigError(path + ": more than " + std::to_string(kMaxValues) +
                                " values (YAML aliases repeating aliases?)");
    if (node.IsScalar()) {
      if (node.Scalar().find("$(") != std::string::npos) node = substitute(node.Scalar(), key_path, path);
    } else if (node.IsMap()) {
      for (auto item : node) {
        const std::string key = item.first.Scalar();
        if (key_path.empty() && key == "args") continue;
        substitute_all(item.second, key_path.empty() ? key : key_path + "." + key, path, depth + 1);
      }
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i)
        substitute_all(node[i], key_path + "[" + std::to_string(i) + "]", path, depth + 1);
    }
  }

  std::string substitute(const std::string& text, const std::string& key_path, const std::string& path) const {
    std::string out;
    std::size_t at = 0;
    for (std::size_t start; (start = text.find("$(", at)) != std::string::npos;) {
      const std::size_t end = text.find(')', start);
      const std::string expression = text.substr(start, end == std::string::npos ? end : end + 1 - start);
      const std::string name = expression.rfind("$(var ", 0) == 0 && end != std::string::npos
                                   ? expression.substr(6, expression.size() - 7)
                                   : std::string();
      if (!is_arg_name(name))
        throw config::ConfigError(path + ": " + key_path + ": expected $(var NAME), got \"" + expression + "\"");
      const auto value = values_.find(name);
      if (value == values_.end())
        throw config::ConfigError(path + ": " + key_path + ": " + expression +
                                  ": expected an arg declared under args: (" + joined(declared_) + "), got '" + name +
                                  "'");
      out += text.substr(at, start - at) + value->second;
      at = end + 1;
    }
    return out + text.substr(at);
  }

  void include(const config::ConfigReader& cfg, std::size_t index, const std::string& file, LaunchSpec& spec) {
    const std::string key = "include[" + std::to_string(index) + "]";
    const fs::path target = fs::path(cfg.file()).parent_path() / file;
    std::string canonical;
    try {
      canonical = canonical_name(target);
    } catch (const config::ConfigError& e) {
      throw config::ConfigError(cfg.file() + ": " + key + ": " + e.what());
    }
    for (const auto& open : chain_) {
      if (open != canonical) continue;
      std::string cycle;
      for (const auto& link : chain_) cycle += link + " -> ";
      throw config::ConfigError(cfg.file() + ": " + key + ": include cycle: " + cycle + canonical);
    }
    try {
      load(target.lexically_normal().string(), {}, spec);
    } catch (const config::ConfigError& e) {
      throw config::ConfigError(cfg.file() + ": " + key + ": " + e.what());
    }
  }

  void add_processes(const config::ConfigReader& cfg, const YAML::Node& root, LaunchSpec& spec) {
    const auto items = cfg.sections("processes");
    for (std::size_t i = 0; i < items.size(); ++i) {
      ProcessSpec process = load_process(items[i]);
      items[i].finish();
      if (root["processes"][i]["set"])
        flatten(root["processes"][i]["set"], "", process.overrides, 0, items[i].path_of("set"));
      const auto taken = file_of_process_.find(process.name);
      if (taken != file_of_process_.end())
        throw config::ConfigError(items[i].file() + ": " + items[i].path_of("name") +
                                  ": expected a name not used by another process, got \"" + process.name +
                                  "\" (also in " + taken->second + ")");
      file_of_process_[process.name] = cfg.file();
      spec.processes.push_back(process);
    }
  }

  LaunchArgs values_;
  std::set<std::string> declared_;
  std::vector<std::string> chain_;  // the files being read, includer first: one seen again is a cycle
  std::map<std::string, std::string> file_of_process_;
  std::size_t files_read_ = 0;
  std::size_t values_walked_ = 0;
};

}  // namespace

std::pair<std::string, std::string> parse_launch_arg(const std::string& item) {
  const std::size_t equals = item.find('=');
  const std::string name = item.substr(0, equals);
  if (equals == std::string::npos || !is_arg_name(name))
    throw config::ConfigError("expected NAME=VALUE (NAME of letters, digits and '_'), got '" + item + "'");
  return {name, item.substr(equals + 1)};
}

LaunchSpec load_launch_file(const std::string& path, const std::vector<config::Override>& overrides,
                            const LaunchArgs& args) {
  // Split the overrides: launch-level keys stay here, "PROCESS.key" ones go to that process.
  std::vector<config::Override> launch_level;
  std::vector<config::Override> per_process;
  for (const auto& o : overrides) {
    (o.key_path.find('.') == std::string::npos ? launch_level : per_process).push_back(o);
  }
  LaunchSpec spec;
  spec.file = path;
  LaunchLoader loader(args);
  loader.load(path, launch_level, spec);
  loader.check_command_line_args(args, path);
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

void skip_process(LaunchSpec& spec, const std::string& name) {
  const auto it = std::find_if(spec.processes.begin(), spec.processes.end(),
                               [&](const ProcessSpec& process) { return process.name == name; });
  if (it == spec.processes.end())
    throw config::ConfigError(spec.file + ": --skip " + name + ": no process named '" + name + "'");
  spec.processes.erase(it);
}

std::vector<std::string> child_environment(const ProcessSpec& spec, char** inherited) {
  std::vector<std::string> out;
  bool secure = false;
  for (char** entry = inherited; entry != nullptr && *entry != nullptr; ++entry) {
    const std::string text(*entry);
    if (text.rfind("WALK_IDENTITY=", 0) == 0) continue;
    secure = secure || (text.rfind("WALK_SECURITY_DIR=", 0) == 0 && text.size() > std::strlen("WALK_SECURITY_DIR="));
    out.push_back(text);
  }
  if (secure) out.push_back("WALK_IDENTITY=" + spec.identity);
  return out;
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

bool is_layer_container(const ProcessSpec& spec) {
  return std::filesystem::path(spec.executable).filename() == "walk_layer_container";
}

void gather_containers(LaunchSpec& spec) {
  auto find = [&spec](const std::string& name) {
    return std::find_if(spec.processes.begin(), spec.processes.end(),
                        [&name](const ProcessSpec& p) { return p.name == name; });
  };
  for (const ProcessSpec& member : spec.processes) {
    if (member.container.empty()) continue;
    const auto host = find(member.container);
    if (host == spec.processes.end() || !host->container.empty()) {
      throw config::ConfigError(spec.file + ": processes." + member.name + ".container: expected the name of a " +
                                "process of this launch that runs in no container, got " + member.container);
    }
    host->args.emplace_back("--");
    for (const auto& word : command_line(member)) host->args.push_back(word);
    host->members.push_back(member.name);
  }
  // An idle container (every layer in its own process) is not started.
  const auto moved_or_idle = [](const ProcessSpec& p) {
    return !p.container.empty() || (is_layer_container(p) && p.members.empty());
  };
  spec.processes.erase(std::remove_if(spec.processes.begin(), spec.processes.end(), moved_or_idle),
                       spec.processes.end());
}

std::string container_of(const LaunchSpec& spec, const std::string& name) {
  for (const ProcessSpec& p : spec.processes) {
    if (std::find(p.members.begin(), p.members.end(), name) != p.members.end()) return p.name;
  }
  return "";
}

}  // namespace walk::tools
