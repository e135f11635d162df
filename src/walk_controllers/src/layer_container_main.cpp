// walk_layer_container [--name NAME] -- walk_force_layer ARGS... [-- walk_bump_layer ARGS...]...
// Several feedback layers in one process (issue 12's component container), each still its own node: own
// name, config, DDS participant and typed topics (delivered through Fast DDS's shared memory transport, as
// between processes: walk_runtime/transport.hpp says why not its intra-process delivery), own lifecycle (walkctl
// enable/disable NAME; walkctl stop/start NAME, which the launcher forwards to the container's own node,
// named by --name, as a ROS 2 container unloads and loads a component). Each `--`-separated part is the command line
// the layer would take as its own process. walk_launch writes it from the launch file's `container:` key
// (walk_tools/launch_file.hpp). Exit: 2 if a layer refused its configuration, else 1 if one failed, else 0.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "walk_controllers/container_members.hpp"
#include "walk_controllers/layers.hpp"
#include "walk_runtime/command_line.hpp"
#include "walk_runtime/event_loop.hpp"
#include "walk_runtime/node.hpp"
#include "walk_runtime/transport.hpp"

namespace {

using Argv = std::vector<std::string>;

/// The parts between `--` separators; the first is the container's own (with argv[0]).
std::vector<Argv> split_parts(int argc, char** argv) {
  std::vector<Argv> parts{{argc > 0 ? argv[0] : "walk_layer_container"}};
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--")
      parts.emplace_back();
    else
      parts.back().emplace_back(argv[i]);
  }
  return parts;
}

/// A layer's node name: its `--name`, else the layer's default.
std::string node_name(const Argv& args, const std::string& fallback) {
  const auto flag = std::find(args.begin(), args.end(), "--name");
  return flag != args.end() && flag + 1 != args.end() ? *(flag + 1) : fallback;
}

std::vector<char*> c_argv(Argv& args) {
  std::vector<char*> out;
  for (auto& a : args) out.push_back(a.data());
  out.push_back(nullptr);
  return out;
}

/// nullopt: go on; else the exit code (--help, --version, a usage error: printed in the shared shape).
std::optional<int> parse_own(Argv own, std::size_t layers, std::string& name) {
  CLI::App app(
      "Several feedback layers in one process, each its own node (name, config, topics, lifecycle). After "
      "the options, each part after a `--` is the command line the layer would take as its own process: "
      "walk_layer_container -- walk_force_layer --name force_layer --config FILE -- walk_bump_layer ... "
      "(layers: walk_force_layer walk_bump_layer walk_ankle_orientation walk_zmp_admittance). walk_launch "
      "writes it from a launch file's `container:` key. The container's own node (--name) starts and stops one "
      "layer on the launcher's request (walkctl start/stop NODE). Exit 2 if a layer refused its configuration, "
      "else 1 if one failed, else 0.",
      "walk_layer_container");
  walk::runtime::set_up_command_line(app);
  app.add_option("--name", name, "the container's name (its nodes have their own)")->type_name("NAME");
  std::vector<char*> args = c_argv(own);
  if (const auto code = walk::runtime::parse_command_line(app, static_cast<int>(own.size()), args.data())) return code;
  if (layers == 0) return walk::runtime::command_line_error("walk_layer_container", "no layer given (after --)");
  return std::nullopt;
}

// The container's own node (`--name`) answers the launcher's start and stop of one of its nodes.
bool answer(walk_controllers::ContainerMembers& members, const walk::msg::Request& request, bool& ok,
            std::string& message) {
  const bool is_start = request.kind() == walk::msg::RequestKind::REQUEST_START_PROCESS;
  if (!is_start && request.kind() != walk::msg::RequestKind::REQUEST_STOP_PROCESS) return false;
  const std::string name = request.parameter().to_string();
  const std::string error = is_start ? members.start(name) : members.stop(name);
  ok = error.empty();
  message = !ok ? error : (is_start ? "started " : "stopping ") + name;
  return true;
}

/// Runs each layer on its own thread until a signal, or until all have ended by themselves; the worst
/// exit code.
int run_layers(const std::string& name, std::vector<Argv>& parts,
               const std::vector<const walk_controllers::LayerKind*>& kinds) {
  walk::runtime::block_stop_signals();  // before any thread: a stop signal reaches the process's signal thread
  walk::runtime::deliver_in_process_through_transport();
  std::vector<std::string> names;
  for (std::size_t i = 0; i < kinds.size(); ++i) names.push_back(node_name(parts[i + 1], kinds[i]->name));
  walk_controllers::ContainerMembers members(
      names, [&parts, &kinds](std::size_t i, walk::runtime::LoopStopper& stopper) {
        Argv& args = parts[i + 1];
        std::vector<char*> layer_argv = c_argv(args);
        return walk_controllers::run_layer(*kinds[i], static_cast<int>(args.size()), layer_argv.data(), &stopper);
      });
  walk::runtime::NodeRuntime node(walk::runtime::NodeOptions{name, "", {}, true});
  node.on_request([&members](const walk::msg::Request& request, bool& ok, std::string& message) {
    return answer(members, request, ok, message);
  });
  node.configured();
  members.start_all();
  node.spin([&] {
    if (members.finished()) node.loop().request_stop();
  });
  members.stop_all_and_wait();
  return members.exit_code();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<Argv> parts = split_parts(argc, argv);
    std::string name = "layers";
    if (const auto code = parse_own(parts.front(), parts.size() - 1, name)) return *code;
    std::vector<const walk_controllers::LayerKind*> kinds;
    for (std::size_t i = 1; i < parts.size(); ++i) {
      const auto* kind = parts[i].empty() ? nullptr : walk_controllers::find_layer(parts[i][0]);
      if (kind == nullptr) {
        return walk::runtime::command_line_error(
            "walk_layer_container", "not a layer: '" + (parts[i].empty() ? std::string() : parts[i][0]) + "'");
      }
      kinds.push_back(kind);
    }
    return run_layers(name, parts, kinds);
  } catch (const std::exception& e) {  // a thread that cannot start, or the layers' own failure escaping
    std::fprintf(stderr, "[walk_layer_container] %s\n", e.what());
    return 1;
  }
}
