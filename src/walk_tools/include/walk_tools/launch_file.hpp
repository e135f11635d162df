#pragma once
// A launch file: which processes to start, with which config and overrides, for how long, and what to
// do when one exits. Example (config/launch/*.yaml):
//   duration_s: 20            # 0 = until Ctrl-C
//   processes:
//     - name: sim             # node name, also what `walkctl start/stop` calls it
//       executable: walk_sim  # found on PATH (install/bin after `source install/setup.bash`)
//       config: config/sim.yaml
//       set: {timing: lockstep}
//       restart: on_failure   # never | on_failure | always; never after exit 2 (configuration refused);
//                             # restart_delay_s (0.5) doubles after each run under 10 s, up to 8 s
//       autostart: true       # false: listed, started only by `walkctl start NAME`
//       required: false       # true: the run ends when it exits for good
#include <string>
#include <vector>

#include "walk_config/overrides.hpp"

namespace walk::tools {

enum class RestartPolicy { kNever, kOnFailure, kAlways };

struct ProcessSpec {
  std::string name;
  std::string executable;
  std::string config;  // empty: the process's defaults
  std::vector<std::string> args;
  std::vector<config::Override> overrides;
  RestartPolicy restart = RestartPolicy::kNever;
  double restart_delay_s = 0.5;
  bool autostart = true;
  bool required = false;
};

struct LaunchSpec {
  std::string file;
  double duration_s = 0.0;
  double sigint_timeout_s = 5.0;   // as ROS 2 launch: SIGINT, then SIGTERM after 5 s,
  double sigterm_timeout_s = 5.0;  // then SIGKILL after 5 s more
  std::vector<ProcessSpec> processes;
};

// Loads and validates a launch file. `overrides`: "duration_s=5" sets a launch key; "sim.timing=x"
// becomes `--set timing=x` for the process named sim. Throws config::ConfigError.
LaunchSpec load_launch_file(const std::string& path, const std::vector<config::Override>& overrides = {});

// Makes process `name` start configured but inactive (its --inactive flag), e.g. a layer to be enabled
// later with `walkctl enable`. Throws config::ConfigError naming the launch file for an unknown name.
void start_inactive(LaunchSpec& spec, const std::string& name);

// argv for a process: executable, --name, --config, each --set, then args.
std::vector<std::string> command_line(const ProcessSpec& spec);

}  // namespace walk::tools
