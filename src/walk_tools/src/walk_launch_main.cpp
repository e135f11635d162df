// walk_launch FILE.yaml [--set key=value]... [--arg NAME=VALUE]... [--duration S] [--inactive NAME]... [--skip NAME]...
// [--check] Starts the processes of a launch file, restarts them by policy, starts/stops single ones on request over
// DDS (walkctl start/stop NAME), and on Ctrl-C or the end of the run stops them all as ROS 2 launch does: SIGINT, then
// SIGTERM, then SIGKILL. --check only checks every process's configuration.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>

#include "walk_runtime/command_line.hpp"
#include "walk_runtime/node.hpp"
#include "walk_runtime/security.hpp"
#include "walk_runtime/shm_hygiene.hpp"
#include "walk_runtime/wall_clock.hpp"
#include "walk_tools/config_check.hpp"
#include "walk_tools/container_forwarder.hpp"
#include "walk_tools/launch_file.hpp"
#include "walk_tools/output_lines.hpp"
#include "walk_tools/process_supervisor.hpp"

using namespace walk;

namespace {

struct LaunchArgs {
  std::string file;
  std::vector<config::Override> overrides;
  tools::LaunchArgs launch_args;      // --arg NAME=VALUE: the values of the files' args
  std::vector<std::string> inactive;  // processes to start with --inactive (configured, not enabled)
  std::vector<std::string> skipped;   // processes not to start at all
  bool check = false;                 // --check: check each process's configuration, start nothing
};

CLI::Validator launch_arg() {
  return runtime::parse_check([](const std::string& text) { tools::parse_launch_arg(text); });
}

// Parses the command line; nullopt: main returns `exit_code` (--help, --version, a usage error).
std::optional<LaunchArgs> parse_args(int argc, char** argv, int& exit_code) {
  LaunchArgs args;
  std::string duration_s;  // passed as the launch file's duration_s, text unchanged (its validator checks it)
  CLI::App app(
      "Starts the processes of a launch file (config/launch/*.yaml; the format, with include: and args:, "
      "in walk_tools/launch_file.hpp), restarts them by policy, starts and stops single ones on request "
      "(walkctl start/stop NAME), and on Ctrl-C or at the end of the run stops them all: SIGINT, then "
      "SIGTERM, then SIGKILL. Exit 2: the launch file or a process's configuration was refused.",
      "walk_launch");
  runtime::set_up_command_line(app);
  app.add_option("FILE.yaml", args.file, "the launch file")->required();
  runtime::add_overrides_option(app, args.overrides,
                                "override: PROCESS.key.path=value for one process, key=value for the launch "
                                "file (e.g. duration_s=30); repeatable");
  app.add_option("--duration", duration_s, "stop everything after this many seconds (default: the file's duration_s)")
      ->check(runtime::number_at_least(0.0))
      ->type_name("S")
      ->default_str("");
  app.add_option_function<std::vector<std::string>>(
         "--arg",
         [&args](const std::vector<std::string>& items) {
           for (const auto& item : items) {
             auto [name, value] = tools::parse_launch_arg(item);  // checked: cannot throw
             args.launch_args[name] = value;                      // the last one of a name wins
           }
         },
         "the value of an arg the launch file declares (args:), used for its $(var NAME); repeatable")
      ->check(launch_arg())
      ->type_name("NAME=VALUE")
      ->allow_extra_args(false);
  app.add_flag("--check", args.check,
               "start nothing, join no DDS domain: run each process with --check-config, which reads and checks "
               "its config and --set overrides; one line per process, exit 0 all valid, 2 any refused");
  app.add_option("--inactive", args.inactive, "start this process configured but not enabled; repeatable")
      ->type_name("NAME")
      ->default_str("");
  app.add_option("--skip", args.skipped, "do not start this process at all (it hears nothing); repeatable")
      ->type_name("NAME")
      ->default_str("");
  if (const auto code = runtime::parse_command_line(app, argc, argv)) {
    exit_code = *code;
    return std::nullopt;
  }
  if (!duration_s.empty()) args.overrides.push_back({"duration_s", duration_s});  // wins over --set duration_s
  return args;
}

// A container is listed as its nodes (each under the container's pid), so that roll calls and
// `walkctl list` see the nodes the launch file names; a node stopped on its own is listed as not running.
msg::LauncherStatus to_message(const std::vector<tools::ProcessSupervisor::Status>& status,
                               const tools::LaunchSpec& spec, const tools::ContainerForwarder& forwarder) {
  msg::LauncherStatus out;
  for (const auto& s : status) {
    msg::ProcessInfo info;
    info.running(s.running);
    info.pid(s.pid);
    info.restarts(s.restarts);
    info.last_exit_code(s.last_exit_code);
    const auto process = std::find_if(spec.processes.begin(), spec.processes.end(),
                                      [&s](const tools::ProcessSpec& p) { return p.name == s.name; });
    const bool container = process != spec.processes.end() && !process->members.empty();
    for (const auto& name : container ? process->members : std::vector<std::string>{s.name}) {
      info.name(name);
      info.running(s.running && !forwarder.stopped(name, s.pid));
      out.processes().push_back(info);
    }
  }
  return out;
}

// --check: one line per process; a refused one in the shared error shape, naming the launch file.
int check_processes(const tools::LaunchSpec& spec) {
  int refused = 0;
  for (const auto& process : spec.processes) {
    if (tools::is_layer_container(process)) {
      std::printf("ok: %s (a container: its nodes are checked each as its own process)\n", process.name.c_str());
      continue;
    }
    const auto check = tools::check_config(process);
    if (check.ok) {
      std::printf("ok: %s (%s%s)\n", process.name.c_str(), process.executable.c_str(),
                  process.config.empty() ? "" : (" --config " + process.config).c_str());
      std::fflush(stdout);  // in order with the errors on stderr
    } else {
      ++refused;
      std::fprintf(stderr, "walk_launch: error: %s: process %s: %s\n", spec.file.c_str(), process.name.c_str(),
                   check.reason.c_str());
    }
  }
  return refused == 0 ? 0 : 2;
}

// One output line of a process (or of the launcher: "launch") for walk/log, stamped with the wall clock.
foxglove::Log to_log(const std::string& process, const std::string& line) {
  foxglove::Log log;
  log.timestamp(runtime::foxglove_time(runtime::wall_time_ns()));
  log.level(static_cast<foxglove::LogLevel>(tools::log_level_of(line)));
  log.message(line);
  log.name(process);
  return log;
}

void report_stale(const std::vector<std::string>& removed, const char* when) {
  if (!removed.empty())
    std::fprintf(stderr, "[launch] removed %zu stale shared-memory files %s\n", removed.size(), when);
}

}  // namespace

// An exception that escapes ends the launcher with its message (std::terminate): the wanted failure.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  int usage_exit_code = 0;
  const auto args = parse_args(argc, argv, usage_exit_code);
  if (!args) return usage_exit_code;
  tools::LaunchSpec spec;
  try {
    spec = tools::load_launch_file(args->file, args->overrides, args->launch_args);
    for (const auto& name : args->skipped) tools::skip_process(spec, name);
    for (const auto& name : args->inactive) tools::start_inactive(spec, name);
  } catch (const std::exception& e) {
    return runtime::command_line_error("walk_launch", e.what());
  }
  if (args->check) return check_processes(spec);  // a container's nodes checked one by one, as processes
  try {
    tools::gather_containers(spec);
  } catch (const std::exception& e) {
    return runtime::command_line_error("walk_launch", e.what());
  }
  report_stale(runtime::remove_stale_shm(), "before the run");
  // Secure mode: the launcher speaks as `launcher` unless told otherwise (its processes get their own).
  runtime::speak_as("launcher", runtime::GivenIdentity::kKeep);
  int exit_code = 0;
  {
    runtime::NodeRuntime node(runtime::NodeOptions{topics::kLauncherName, "", {}, true});
    // Every line the processes print, and the launcher's own, also goes out on walk/log.
    runtime::Writer<foxglove::Log> log_writer(node.dds(), topics::kLog);
    tools::ProcessSupervisor supervisor(spec.processes, spec.sigint_timeout_s, spec.sigterm_timeout_s,
                                        [&log_writer](const std::string& process, const std::string& line) {
                                          log_writer.write(to_log(process, line));
                                        });
    runtime::Writer<msg::LauncherStatus> status_writer(node.dds(), topics::kLauncherStatus);
    tools::ContainerForwarder forwarder(node.dds(), spec);
    node.on_request([&](const msg::Request& request, bool& ok, std::string& message) {
      const bool is_start = request.kind() == msg::RequestKind::REQUEST_START_PROCESS;
      if (!is_start && request.kind() != msg::RequestKind::REQUEST_STOP_PROCESS) return false;
      const std::string name = request.parameter().to_string();
      if (!tools::container_of(spec, name).empty()) {
        const std::string error = forwarder.forward(supervisor.status(), name, is_start);
        ok = error.empty();
        message =
            !ok ? error : (is_start ? "starting " : "stopping ") + name + " in " + tools::container_of(spec, name);
        return true;
      }
      const std::string error = is_start ? supervisor.start(name) : supervisor.stop(name);
      ok = error.empty();
      const bool pending = is_start && ok && supervisor.start_pending(name);
      message = !ok       ? error
                : pending ? "starting " + name + " as soon as its stop completes"
                          : (is_start ? "started " : "stopping ") + name;
      return true;
    });
    node.configured();
    supervisor.start_autostart();
    const auto started = std::chrono::steady_clock::now();
    auto last_published = started - std::chrono::seconds(1);
    exit_code = node.spin(
        [&] {
          supervisor.poll();
          const auto now = std::chrono::steady_clock::now();
          if (now - last_published > std::chrono::milliseconds(200)) {
            status_writer.write(to_message(supervisor.status(), spec, forwarder));
            last_published = now;
          }
          const double elapsed_s = std::chrono::duration<double>(now - started).count();
          if ((spec.duration_s > 0.0 && elapsed_s >= spec.duration_s) || supervisor.required_exited()) {
            node.loop().request_stop();
          }
        },
        0.05);
    supervisor.report("[launch] stopping all processes");
    supervisor.stop_all();
    while (!supervisor.all_stopped()) {
      supervisor.poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    status_writer.write(to_message(supervisor.status(), spec, forwarder));
    // A required process ending the run (e.g. the simulator at max_sim_time_s) passes on its exit code.
    if (supervisor.required_exited()) exit_code = supervisor.required_exit_code();
  }
  // Every participant of this process is gone; what it still maps is Fast DDS's cache of peers' segments.
  report_stale(runtime::remove_stale_shm("/dev/shm", runtime::ShmUsers::kOthers), "after the run");
  return exit_code;
}
