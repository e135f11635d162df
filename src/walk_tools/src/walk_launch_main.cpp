// walk_launch FILE.yaml [--set key=value]... [--duration S] [--inactive NAME]...
// Starts the processes of a launch file, restarts them by policy, starts/stops single ones on request
// over DDS (walkctl start/stop NAME), and on Ctrl-C or the end of the run stops them all as ROS 2 launch
// does: SIGINT, then SIGTERM, then SIGKILL.
#include <cstdio>
#include <string>
#include <thread>

#include "walk_runtime/node.hpp"
#include "walk_runtime/shm_hygiene.hpp"
#include "walk_tools/launch_file.hpp"
#include "walk_tools/process_supervisor.hpp"

using namespace walk;

namespace {

struct LaunchArgs {
  std::string file;
  std::vector<config::Override> overrides;
  std::vector<std::string> inactive;  // processes to start with --inactive (configured, not enabled)
};

LaunchArgs parse_args(int argc, char** argv) {
  LaunchArgs args;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--set" && i + 1 < argc) {
      args.overrides.push_back(config::parse_override(argv[++i]));
    } else if (arg == "--duration" && i + 1 < argc) {
      args.overrides.push_back({"duration_s", argv[++i]});
    } else if (arg == "--inactive" && i + 1 < argc) {
      args.inactive.push_back(argv[++i]);
    } else if (args.file.empty() && arg.rfind("--", 0) != 0) {
      args.file = arg;
    } else {
      throw std::invalid_argument("unexpected argument '" + arg + "'");
    }
  }
  if (args.file.empty()) throw std::invalid_argument("no launch file given");
  return args;
}

msg::LauncherStatus to_message(const std::vector<tools::ProcessSupervisor::Status>& status) {
  msg::LauncherStatus out;
  for (const auto& s : status) {
    msg::ProcessInfo info;
    info.name(s.name);
    info.running(s.running);
    info.pid(s.pid);
    info.restarts(s.restarts);
    info.last_exit_code(s.last_exit_code);
    out.processes().push_back(info);
  }
  return out;
}

void report_stale(const std::vector<std::string>& removed, const char* when) {
  if (!removed.empty()) std::fprintf(stderr, "[launch] removed %zu stale shared-memory files %s\n", removed.size(), when);
}

}  // namespace

int main(int argc, char** argv) {
  tools::LaunchSpec spec;
  try {
    const LaunchArgs args = parse_args(argc, argv);
    spec = tools::load_launch_file(args.file, args.overrides);
    for (const auto& name : args.inactive) tools::start_inactive(spec, name);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk_launch: %s\nusage: walk_launch FILE.yaml [--set key=value]... [--duration S] [--inactive NAME]...\n", e.what());
    return 2;
  }
  report_stale(runtime::remove_stale_shm(), "before the run");
  int exit_code = 0;
  {
    runtime::NodeRuntime node(runtime::NodeOptions{topics::kLauncherName, "", {}, true});
    tools::ProcessSupervisor supervisor(spec.processes, spec.sigint_timeout_s, spec.sigterm_timeout_s);
    runtime::Writer<msg::LauncherStatus> status_writer(node.dds(), topics::kLauncherStatus, runtime::QosProfile::kState);
    node.on_request([&](const msg::Request& request, bool& ok, std::string& message) {
      const bool is_start = request.kind() == msg::RequestKind::REQUEST_START_PROCESS;
      if (!is_start && request.kind() != msg::RequestKind::REQUEST_STOP_PROCESS) return false;
      const std::string name = request.parameter().to_string();
      const std::string error = is_start ? supervisor.start(name) : supervisor.stop(name);
      ok = error.empty();
      message = ok ? (is_start ? "started " : "stopping ") + name : error;
      return true;
    });
    node.configured();
    supervisor.start_autostart();
    const auto started = std::chrono::steady_clock::now();
    auto last_published = started - std::chrono::seconds(1);
    exit_code = node.spin([&] {
      supervisor.poll();
      const auto now = std::chrono::steady_clock::now();
      if (now - last_published > std::chrono::milliseconds(200)) {
        status_writer.write(to_message(supervisor.status()));
        last_published = now;
      }
      const double elapsed_s = std::chrono::duration<double>(now - started).count();
      if ((spec.duration_s > 0.0 && elapsed_s >= spec.duration_s) || supervisor.required_exited()) {
        node.loop().request_stop();
      }
    }, 0.05);
    std::fprintf(stderr, "[launch] stopping all processes\n");
    supervisor.stop_all();
    while (!supervisor.all_stopped()) {
      supervisor.poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    status_writer.write(to_message(supervisor.status()));
    // A required process ending the run (e.g. the simulator at max_sim_time_s) passes on its exit code.
    if (supervisor.required_exited()) exit_code = supervisor.required_exit_code();
  }
  // Every participant of this process is gone; what it still maps is Fast DDS's cache of peers' segments.
  report_stale(runtime::remove_stale_shm("/dev/shm", runtime::ShmUsers::kOthers), "after the run");
  return exit_code;
}
