// walkctl: the command line of a running walking stack, in the conventions of `ros2 topic` and
// `ros2 control`. `walkctl --help` lists the commands, `walkctl COMMAND --help` their arguments.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "walk_fields/field_selection.hpp"
#include "walk_runtime/command_line.hpp"
#include "walk_runtime/dds_io.hpp"
#include "walk_runtime/event_loop.hpp"
#include "walk_runtime/inbox.hpp"
#include "walk_runtime/node.hpp"
#include "walk_runtime/qos.hpp"
#include "walk_tools/message_text.hpp"
#include "walk_tools/rate_stats.hpp"
#include "walk_tools/tool_client.hpp"

using namespace walk;

namespace {

constexpr double kSettle_s = 1.0;  // discovery time before latched state is complete

int fail(const std::string& message) {
  std::fprintf(stderr, "walkctl: %s\n", message.c_str());
  return 2;
}

// The node's dropped_inputs parameter (walk_runtime/node.hpp); "-" for a node without it.
std::string dropped_text(const msg::NodeStatus& s) {
  for (const auto& p : s.parameters()) {
    if (p.name() == runtime::kDroppedInputsParameter) return std::to_string(static_cast<unsigned long long>(p.value()));
  }
  return "-";
}

int list(tools::ToolClient& client) {
  const auto nodes = client.nodes(kSettle_s);
  std::printf("%-16s %-12s %9s %10s %9s %7s %7s %8s\n", "NODE", "STATE", "RATE_HZ", "LAST_TICK", "REJECTED", "MISSED",
              "FAULTS", "DROPPED");
  for (const auto& [name, s] : nodes) {
    std::printf("%-16s %-12s %9.1f %10llu %9lu %7lu %7lu %8s\n", name.c_str(), tools::state_text(s.state()),
                s.rate_hz(), static_cast<unsigned long long>(s.last_tick()),
                static_cast<unsigned long>(s.rejected_inputs()), static_cast<unsigned long>(s.missed_deadlines()),
                static_cast<unsigned long>(s.faults()), dropped_text(s).c_str());
  }
  if (const auto launcher = client.launcher(0.0)) {
    std::printf("\n%-16s %-9s %8s %9s %10s\n", "PROCESS", "STATUS", "PID", "RESTARTS", "LAST_EXIT");
    for (const auto& p : launcher->processes()) {
      std::printf("%-16s %-9s %8d %9lu %10d\n", p.name().c_str(), p.running() ? "running" : "stopped", p.pid(),
                  static_cast<unsigned long>(p.restarts()), p.last_exit_code());
    }
  }
  return 0;
}

// Waits for a node that must exist; an unknown name is a clear error naming the running ones.
std::optional<std::string> missing_node(tools::ToolClient& client, const std::string& name) {
  if (client.wait_for_node(name, tools::ToolClient::kMaxWait_s)) return std::nullopt;
  std::string known;
  for (const auto& [n, s] : client.nodes(0.0)) known += (known.empty() ? "" : ", ") + n;
  return "no node named '" + name + "' (running: " + (known.empty() ? "none" : known) + ")";
}

// Sends a request to a node that must exist.
int node_request(tools::ToolClient& client, const std::string& name, msg::RequestKind kind,
                 const std::string& parameter = "", double value = 0.0) {
  if (const auto error = missing_node(client, name)) return fail(*error);
  const auto answer = client.request(name, kind, parameter, value);
  if (!answer.replied) return fail(name + " did not answer");
  std::printf("%s: %s\n", name.c_str(), answer.message.c_str());
  if (kind == msg::RequestKind::REQUEST_GET) std::printf("%s", tools::to_text(client.nodes(0.3).at(name)).c_str());
  return answer.ok ? 0 : 1;
}

// Prints a node's parameters from its status (`print`: parameter_table or parameter_yaml).
int parameters(tools::ToolClient& client, const std::string& name, std::string (*print)(const msg::NodeStatus&)) {
  if (const auto error = missing_node(client, name)) return fail(*error);
  std::fputs(print(client.nodes(0.3).at(name)).c_str(), stdout);
  return 0;
}

int launcher_request(tools::ToolClient& client, const std::string& name, msg::RequestKind kind) {
  const auto answer = client.request(topics::kLauncherName, kind, name);
  if (!answer.replied) return fail("no launcher answered (is walk_launch running?)");
  std::printf("launcher: %s\n", answer.message.c_str());
  return answer.ok ? 0 : 1;
}

// Latched state topics keep their history (the current status); per-tick topics start from now.
runtime::History from_now(const std::string& topic) {
  return topics::find(topic)->delivery == topics::Delivery::kState ? runtime::History::kWithHistory
                                                                   : runtime::History::kFromNow;
}

// One message as `path: value` lines (the field walker's paths; only those under `field` when given),
// then a separator. nullopt when `field` selects nothing in it.
template <class T>
std::optional<std::string> message_lines(const T& message, const std::string& field) {
  const fields::FlatRow all = fields::flatten_message(message);
  const fields::FlatRow shown = field.empty() ? all : fields::select_fields(all, field);
  if (shown.cells.empty()) return std::nullopt;
  std::string text;
  for (const auto& [path, value] : shown.cells) text += path + ": " + value + "\n";
  return text + "---\n";
}

template <class T>
std::string unknown_field(const T& message, const std::string& topic, const std::string& field) {
  std::string offered;
  for (const auto& path : fields::nearby_fields(fields::flatten_message(message), field)) {
    offered += (offered.empty() ? "" : ", ") + path;
  }
  return "no field '" + field + "' in " + topic + " (" + std::string(topics::find(topic)->type_name) +
         "); fields there: " + offered;
}

template <class T>
int echo(tools::ToolClient& client, runtime::EventLoop& loop, const std::string& topic, long count,
         const std::string& field) {
  runtime::Inbox<T, 64> inbox;
  runtime::Reader<T> reader(
      client.dds(), topic, topics::find(topic)->delivery, [&](const T& m) { inbox.push(m); }, {}, from_now(topic));
  long printed = 0;
  std::optional<std::string> error;
  while ((count <= 0 || printed < count) && !loop.stopping() && !error) {
    inbox.drain([&](const T& m) {
      if ((count > 0 && printed >= count) || error) return;
      const auto lines = message_lines(m, field);
      if (!lines) {
        error = unknown_field(m, topic, field);
        return;
      }
      std::cout << *lines;
      ++printed;
    });
    std::cout.flush();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return error ? fail(*error) : 0;
}

template <class T>
int hz(tools::ToolClient& client, const std::string& topic, double window_s) {
  std::mutex mutex;  // the reader's listener thread appends, this thread reads at the end
  std::vector<double> arrival_s;
  bool counting = false;
  const auto start = std::chrono::steady_clock::now();
  runtime::Reader<T> reader(
      client.dds(), topic, topics::find(topic)->delivery,
      [&](const T&) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (counting)
          arrival_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      },
      {}, from_now(topic));
  std::this_thread::sleep_for(std::chrono::duration<double>(kSettle_s));
  {
    const std::lock_guard<std::mutex> lock(mutex);
    counting = true;
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(window_s));
  tools::RateStats stats;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    counting = false;
    stats = tools::rate_stats(arrival_s);
  }
  std::printf("%s: average rate %.1f Hz over %.2f s (%zu messages)\n", topic.c_str(), stats.rate_hz, window_s,
              stats.messages);
  std::printf("  period min %.6f s, max %.6f s, std dev %.6f s\n", stats.min_period_s, stats.max_period_s,
              stats.std_dev_period_s);
  return 0;
}

void print_endpoints(const char* what, const std::vector<tools::Endpoint>& endpoints) {
  std::printf("%s: %zu\n", what, endpoints.size());
  for (const auto& e : endpoints) {
    std::printf("  %-20s guid prefix %s  host %s  pid %s  (%s, %s)\n",
                e.participant.empty() ? "?" : e.participant.c_str(), e.guid_prefix.c_str(),
                e.host.empty() ? "?" : e.host.c_str(), e.process.empty() ? "?" : e.process.c_str(),
                e.reliability.c_str(), e.durability.c_str());
  }
}

// The topic's type and QoS profile (the system's table), and its writers and readers from discovery.
int topic_info(tools::ToolClient& client, const std::string& topic) {
  const topics::TopicInfo& info = *topics::find(topic);
  const tools::TopicEndpoints endpoints = client.topic_endpoints(topic, kSettle_s);
  std::printf("Topic: %s\nType: %s\nQoS profile: %s\n", topic.c_str(), std::string(info.type_name).c_str(),
              tools::qos_text(info.delivery).c_str());
  print_endpoints("Writers", endpoints.writers);
  print_endpoints("Readers", endpoints.readers);
  return 0;
}

/// What the command line asked for (filled by CLI11, which checks every number and topic first).
struct Args {
  std::string name, parameter, topic, field;
  double value = 0.0;
  long count = 0;
  double window_s = 2.0;
  double step_length_m = 0.0;
};

std::string known_topics() {
  std::string names;
  for (const auto& t : topics::all()) names += (names.empty() ? "" : ", ") + std::string(t.topic);
  return names;
}

CLI::Validator known_topic() {
  return CLI::Validator(
      [](const std::string& topic) {
        return topics::find(topic) ? std::string() : "unknown topic '" + topic + "' (known: " + known_topics() + ")";
      },
      "TOPIC");
}

int print_topics() {
  for (const auto& t : topics::all()) {
    std::printf("%-34s %-26s %s\n", std::string(t.topic).c_str(), std::string(t.type_name).c_str(),
                topics::delivery_name(t.delivery));
  }
  return 0;
}

int walk_command(tools::ToolClient& client, msg::WalkCommandKind kind, double value, const char* what) {
  if (!client.walk_command(kind, value)) return fail("no planner received the walk command");
  std::printf("walk %s: sent\n", what);
  return 0;
}

}  // namespace

// An exception that escapes ends walkctl with its message (std::terminate): the wanted failure.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  Args args;
  CLI::App app(
      "The command line of a running walking stack, in the conventions of `ros2 topic` and "
      "`ros2 control` (WALK_DOMAIN_ID as every process).",
      "walkctl");
  runtime::set_up_command_line(app);
  app.require_subcommand(1);
  const auto with_name = [&](CLI::App* command) {
    command->add_option("NAME", args.name, "node or process name (walkctl list)")->required();
    return command;
  };
  auto* list_cmd = app.add_subcommand("list", "nodes and processes: state, rate, last tick, counters");
  auto* topics_cmd =
      app.add_subcommand("topics", "every topic of the system: its type and QoS profile (same as topic list)");
  auto* topic_cmd = app.add_subcommand("topic", "topics: list, info");
  topic_cmd->require_subcommand(1);
  auto* topic_list_cmd = topic_cmd->add_subcommand("list", "every topic of the system: its type and QoS profile");
  auto* topic_info_cmd = topic_cmd->add_subcommand(
      "info", "a topic's type, QoS profile, and the writers and readers on it (from DDS discovery)");
  topic_info_cmd->add_option("TOPIC", args.topic, "topic name (walkctl topics)")->required()->check(known_topic());
  auto* enable_cmd = with_name(app.add_subcommand("enable", "enable a node (a layer's correction blends in)"));
  auto* disable_cmd = with_name(app.add_subcommand("disable", "disable a node (a layer's correction decays to 0)"));
  auto* get_cmd = with_name(app.add_subcommand("get", "a node's state and parameters"));
  auto* set_cmd = with_name(app.add_subcommand("set", "set a live parameter (range-checked by the node)"));
  set_cmd->add_option("PARAM", args.parameter, "parameter name (walkctl get NAME)")->required();
  set_cmd->add_option("VALUE", args.value, "new value, a finite number")->required()->check(runtime::finite_number());
  auto* params_cmd =
      with_name(app.add_subcommand("params", "a node's parameters: value, unit, range, live, description"));
  auto* param_cmd = app.add_subcommand("param", "parameter files");
  param_cmd->require_subcommand(1);
  auto* dump_cmd = with_name(param_cmd->add_subcommand("dump", "a node's parameters as YAML (a layer's --config)"));
  auto* start_cmd = with_name(app.add_subcommand("start", "start a process through the launcher"));
  auto* stop_cmd = with_name(app.add_subcommand("stop", "stop a process through the launcher"));
  auto* echo_cmd = app.add_subcommand("echo", "print a topic's messages, every field (or --field) as path: value");
  echo_cmd->add_option("TOPIC", args.topic, "topic name (walkctl topics)")->required()->check(known_topic());
  auto* count = echo_cmd->add_option("--count", args.count, "stop after N messages (0: until Ctrl-C)")
                    ->check(runtime::number_at_least(0.0));
  echo_cmd->add_flag("--once", "print one message and stop (--count 1)")->excludes(count);
  echo_cmd
      ->add_option("--field", args.field,
                   "print only this field and those below it, named as walk_export's columns: stamp.tick, "
                   "imu.orientation, joint_position[3] (or joint_position.3); checked against the first message")
      ->type_name("PATH");
  auto* hz_cmd = app.add_subcommand("hz", "measure a topic's rate");
  hz_cmd->add_option("TOPIC", args.topic, "topic name (walkctl topics)")->required()->check(known_topic());
  hz_cmd->add_option("--window", args.window_s, "measuring window [s]")->check(runtime::number_above(0.0));
  auto* walk_cmd = app.add_subcommand("walk", "walk commands to the planner");
  walk_cmd->require_subcommand(1);
  auto* walk_start = walk_cmd->add_subcommand("start", "start walking the plan");
  auto* walk_stop = walk_cmd->add_subcommand("stop", "stop at the next double support");
  auto* walk_step = walk_cmd->add_subcommand("step-length", "change the step length of the next steps");
  walk_step->add_option("METRES", args.step_length_m, "step length [m]")
      ->required()
      ->check(runtime::number_at_least(0.0));
  if (const auto code = runtime::parse_command_line(app, argc, argv)) return *code;
  if (*topics_cmd || *topic_list_cmd) return print_topics();
  if (echo_cmd->count("--once") > 0) args.count = 1;
  try {
    runtime::EventLoop loop;  // Ctrl-C ends `echo` cleanly, so DDS removes its shared memory
    tools::ToolClient client;
    if (*list_cmd) return list(client);
    if (*topic_info_cmd) return topic_info(client, args.topic);
    if (*enable_cmd) return node_request(client, args.name, msg::RequestKind::REQUEST_ENABLE);
    if (*disable_cmd) return node_request(client, args.name, msg::RequestKind::REQUEST_DISABLE);
    if (*get_cmd) return node_request(client, args.name, msg::RequestKind::REQUEST_GET);
    if (*set_cmd)
      return node_request(client, args.name, msg::RequestKind::REQUEST_SET_PARAMETER, args.parameter, args.value);
    if (*params_cmd) return parameters(client, args.name, tools::parameter_table);
    if (*dump_cmd) return parameters(client, args.name, tools::parameter_yaml);
    if (*start_cmd) return launcher_request(client, args.name, msg::RequestKind::REQUEST_START_PROCESS);
    if (*stop_cmd) return launcher_request(client, args.name, msg::RequestKind::REQUEST_STOP_PROCESS);
    int result = 2;
    if (*echo_cmd) {
      const bool known = tools::with_topic_type(args.topic, [&](auto tag) {
        result = echo<typename decltype(tag)::type>(client, loop, args.topic, args.count, args.field);
      });
      if (!known) return fail("walkctl cannot decode the type of " + args.topic + " (tools::with_topic_type)");
    } else if (*hz_cmd) {
      const bool known = tools::with_topic_type(
          args.topic, [&](auto tag) { result = hz<typename decltype(tag)::type>(client, args.topic, args.window_s); });
      if (!known) return fail("walkctl cannot decode the type of " + args.topic + " (tools::with_topic_type)");
    } else if (*walk_start) {
      result = walk_command(client, msg::WalkCommandKind::WALK_START, 0.0, "start");
    } else if (*walk_stop) {
      result = walk_command(client, msg::WalkCommandKind::WALK_STOP, 0.0, "stop");
    } else if (*walk_step) {
      result = walk_command(client, msg::WalkCommandKind::WALK_SET_STEP_LENGTH, args.step_length_m, "step-length");
    }
    return result;
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
