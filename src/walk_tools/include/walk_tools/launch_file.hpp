#pragma once
// A launch file: which processes to start, with which config and overrides, for how long, and what to
// do when one exits. Example (config/launch/*.yaml):
//   duration_s: 20            # 0 = until Ctrl-C
//   args: {course: config/sim/course.yaml, seed: 1}   # defaults; `walk_launch FILE --arg seed=7`
//   include: [base.launch.yaml]   # relative to this file; its processes come first
//   processes:
//     - name: sim             # node name, also what `walkctl start/stop` calls it
//       executable: walk_sim  # found on PATH (install/bin after `source install/setup.bash`)
//       config: config/sim.yaml   # relative to the working directory
//       set: {timing: lockstep, scenario: $(var course)}
//       args: [--extra, flag] # more argv for the executable
//       restart: on_failure   # never | on_failure | always; never after exit 2 (configuration refused);
//                             # restart_delay_s (0.5) doubles after each run under 10 s, up to 8 s;
//       restart_limit: 10     # give up after this many such quick failures in a row (0 = no limit)
//       autostart: true       # false: listed, started only by `walkctl start NAME`
//       required: false       # true: the run ends when it exits for good
//       identity: sim         # secure mode (WALK_SECURITY_DIR): the identity it speaks as; default its name
//       container: layers     # run in that process (a walk_layer_container) instead of its own; "" = own
//
// Args (as ROS 2 launch's `arg` and `$(var NAME)`): `$(var NAME)` is replaced in every string value of
// the file (not in keys, not in the defaults under args:) by the arg's value: from `--arg NAME=VALUE`,
// else the default of the first file that declares it (the including file before the included one). A
// default of nothing (`args: {course: }`) must be given with --arg. An undeclared `$(var X)`, an --arg
// no file declares, and any other `$(...)` are errors.
// Include: each listed file's processes join this launch; an included file sees the includer's args
// and may declare more (with defaults, so it also runs alone); its duration_s and timeouts are checked
// but the top file's hold. Two processes of one name, or a file that includes itself through any
// chain, are errors naming the files.
// Container (issue 12, as a ROS 2 component container): the processes naming a `container:` run as nodes
// of that one process (walk_layer_container), each with its own name, config, overrides and --inactive;
// the launcher lists them in its status under the container's pid, so roll calls and `walkctl list` see
// them. Started, stopped and restarted with the container; a container no process names is not started.
#include <map>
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
  unsigned restart_limit = 10;  // quick failures in a row before the launcher gives up; 0 = no limit
  bool autostart = true;
  bool required = false;
  std::string identity;              // secure mode's identity (walk_runtime/security.hpp): WALK_IDENTITY of the process
  std::string container;             // the process it runs in as a node; empty: its own
  std::vector<std::string> members;  // a container's nodes (gather_containers)
};

struct LaunchSpec {
  std::string file;
  double duration_s = 0.0;
  double sigint_timeout_s = 5.0;   // as ROS 2 launch: SIGINT, then SIGTERM after 5 s,
  double sigterm_timeout_s = 5.0;  // then SIGKILL after 5 s more
  std::vector<ProcessSpec> processes;
};

// Values of args from the command line (`--arg NAME=VALUE`), by name.
using LaunchArgs = std::map<std::string, std::string>;

// Loads and validates a launch file and what it includes. `overrides`: "duration_s=5" sets a key of
// the top file; "sim.timing=x" becomes `--set timing=x` for the process named sim. `args` replace the
// files' defaults. Throws config::ConfigError.
LaunchSpec load_launch_file(const std::string& path, const std::vector<config::Override>& overrides = {},
                            const LaunchArgs& args = {});

// Parses "NAME=VALUE" (NAME: letters, digits, '_'; not starting with a digit). Throws
// config::ConfigError on anything else.
std::pair<std::string, std::string> parse_launch_arg(const std::string& item);

// Makes process `name` start configured but inactive (its --inactive flag), e.g. a layer to be enabled
// later with `walkctl enable`. Throws config::ConfigError naming the launch file for an unknown name.
void start_inactive(LaunchSpec& spec, const std::string& name);

// Leaves process `name` out of this launch: not started at all. An inactive process still hears every
// topic it reads; one a run does not need costs nothing when skipped (docs/timing.md: the inactive state
// publisher took 7.8 % of the CPU at 1 kHz). Throws config::ConfigError for an unknown name.
void skip_process(LaunchSpec& spec, const std::string& name);

// argv for a process: executable, --name, --config, each --set, then args.
std::vector<std::string> command_line(const ProcessSpec& spec);

/// Whether the process is a walk_layer_container (it takes no --config of its own: its nodes do).
bool is_layer_container(const ProcessSpec& spec);
/// Moves every process with a `container:` into that container: its command line joins the container's
/// args after a `--`, its name the container's members. Removes containers without members. Throws
/// config::ConfigError naming the launch file for a container that is not a process of the launch.
void gather_containers(LaunchSpec& spec);
/// The container `name` runs in, or "" when it is a process of its own (or unknown).
std::string container_of(const LaunchSpec& spec, const std::string& name);

// The environment for a process ("NAME=VALUE" each): `inherited`, and in secure mode (WALK_SECURITY_DIR
// set and not empty) WALK_IDENTITY = the process's identity in place of any inherited one.
std::vector<std::string> child_environment(const ProcessSpec& spec, char** inherited);

}  // namespace walk::tools
