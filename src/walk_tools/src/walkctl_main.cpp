// walkctl: the command line of a running walking stack, in the conventions of `ros2 topic` and
// `ros2 control`. Run with no arguments for the list of commands.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "walk_runtime/dds_io.hpp"
#include "walk_runtime/event_loop.hpp"
#include "walk_runtime/inbox.hpp"
#include "walk_runtime/topic_profile.hpp"
#include "walk_tools/message_text.hpp"
#include "walk_tools/tool_client.hpp"

using namespace walk;

namespace {

constexpr double kSettle_s = 1.0;  // discovery time before latched state is complete

const char* kUsage =
    "usage: walkctl COMMAND\n"
    "  list                      nodes and processes: state, rate, last tick, counters\n"
    "  enable NAME | disable NAME\n"
    "  set NAME PARAM VALUE      set a live parameter (range-checked by the node)\n"
    "  get NAME                  a node's state and parameters\n"
    "  start NAME | stop NAME    start or stop a process through the launcher\n"
    "  echo TOPIC [--count N]    print messages of a topic\n"
    "  hz TOPIC [--window S]     measure a topic's rate\n"
    "  topics                    every topic of the system and its type\n"
    "  walk start | walk stop | walk step-length METRES\n";

int fail(const std::string& message) {
  std::fprintf(stderr, "walkctl: %s\n", message.c_str());
  return 2;
}

int list(tools::ToolClient& client) {
  const auto nodes = client.nodes(kSettle_s);
  std::printf("%-16s %-12s %9s %10s %9s %7s %7s\n", "NODE", "STATE", "RATE_HZ", "LAST_TICK", "REJECTED", "MISSED", "FAULTS");
  for (const auto& [name, s] : nodes) {
    std::printf("%-16s %-12s %9.1f %10llu %9lu %7lu %7lu\n", name.c_str(), tools::state_text(s.state()), s.rate_hz(),
                static_cast<unsigned long long>(s.last_tick()), static_cast<unsigned long>(s.rejected_inputs()),
                static_cast<unsigned long>(s.missed_deadlines()), static_cast<unsigned long>(s.faults()));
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

// Sends a request to a node that must exist; an unknown name is a clear error.
int node_request(tools::ToolClient& client, const std::string& name, msg::RequestKind kind,
                 const std::string& parameter = "", double value = 0.0) {
  if (!client.wait_for_node(name, tools::ToolClient::kMaxWait_s)) {
    const auto nodes = client.nodes(0.0);
    std::string known;
    for (const auto& [n, s] : nodes) known += (known.empty() ? "" : ", ") + n;
    return fail("no node named '" + name + "' (running: " + (known.empty() ? "none" : known) + ")");
  }
  const auto answer = client.request(name, kind, parameter, value);
  if (!answer.replied) return fail(name + " did not answer");
  std::printf("%s: %s\n", name.c_str(), answer.message.c_str());
  if (kind == msg::RequestKind::REQUEST_GET) std::printf("%s", tools::to_text(client.nodes(0.3).at(name)).c_str());
  return answer.ok ? 0 : 1;
}

int launcher_request(tools::ToolClient& client, const std::string& name, msg::RequestKind kind) {
  const auto answer = client.request(topics::kLauncherName, kind, name);
  if (!answer.replied) return fail("no launcher answered (is walk_launch running?)");
  std::printf("launcher: %s\n", answer.message.c_str());
  return answer.ok ? 0 : 1;
}

// Latched state topics keep their history (the current status); per-tick topics start from now.
runtime::History from_now(const std::string& topic) {
  return topics::find(topic)->latched ? runtime::History::kWithHistory : runtime::History::kFromNow;
}

template <class T>
int echo(tools::ToolClient& client, runtime::EventLoop& loop, const std::string& topic, long count) {
  runtime::Inbox<T, 64> inbox;
  runtime::Reader<T> reader(client.dds(), topic, runtime::profile_for(*topics::find(topic)),
                            [&](const T& m) { inbox.push(m); }, {}, from_now(topic));
  long printed = 0;
  while ((count <= 0 || printed < count) && !loop.stopping()) {
    inbox.drain([&](const T& m) {
      if (count > 0 && printed >= count) return;
      std::cout << tools::to_text(m) << "---\n";
      ++printed;
    });
    std::cout.flush();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return 0;
}

template <class T> int hz(tools::ToolClient& client, const std::string& topic, double window_s) {
  std::atomic<long> received{0};
  runtime::Reader<T> reader(client.dds(), topic, runtime::profile_for(*topics::find(topic)),
                            [&](const T&) { ++received; }, {}, from_now(topic));
  std::this_thread::sleep_for(std::chrono::duration<double>(kSettle_s));
  received = 0;
  const auto start = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(window_s));
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: average rate %.1f Hz over %.2f s (%ld messages)\n", topic.c_str(), received.load() / elapsed, elapsed,
              received.load());
  return 0;
}

// The whole text as a finite number, or nothing ("abc", "1x" and "" are not numbers).
std::optional<double> number(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

// The number after `name` (>= 0), `fallback` when `name` is absent; throws naming the option otherwise.
double option(const std::vector<std::string>& args, const std::string& name, double fallback) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] != name) continue;
    const auto value = i + 1 < args.size() ? number(args[i + 1]) : std::nullopt;
    if (!value || *value < 0.0) {
      throw std::invalid_argument(name + " expects a number >= 0, got '" + (i + 1 < args.size() ? args[i + 1] : "") + "'");
    }
    return *value;
  }
  return fallback;
}

int run(const std::vector<std::string>& args, runtime::EventLoop& loop) {
  const std::string& command = args[0];
  const auto need = [&](std::size_t n) { return args.size() >= n + 1; };
  if (command == "topics") {
    for (const auto& t : topics::all()) std::printf("%-32s %s%s\n", std::string(t.topic).c_str(), std::string(t.type_name).c_str(), t.latched ? "  (latched)" : "");
    return 0;
  }
  double count = 0.0, window_s = 2.0;
  if (command == "echo" || command == "hz") {
    if (!need(1)) return fail(command + " needs a TOPIC\n" + kUsage);
    if (topics::find(args[1]) == nullptr) return fail("unknown topic '" + args[1] + "' (see walkctl topics)");
    try {  // checked before any DDS work, so a typo answers at once
      count = option(args, "--count", 0.0);
      window_s = option(args, "--window", 2.0);
    } catch (const std::invalid_argument& e) {
      return fail(std::string(e.what()) + "\n" + kUsage);
    }
  }
  std::optional<double> step_length_m;
  if (command == "walk" && need(2) && args[1] == "step-length") {
    step_length_m = number(args[2]);
    if (!step_length_m) return fail("walk step-length expects METRES as a number, got '" + args[2] + "'");
  }
  tools::ToolClient client;
  if (command == "list") return list(client);
  if ((command == "enable" || command == "disable" || command == "get") && need(1)) {
    const auto kind = command == "enable"  ? msg::RequestKind::REQUEST_ENABLE
                      : command == "disable" ? msg::RequestKind::REQUEST_DISABLE
                                             : msg::RequestKind::REQUEST_GET;
    return node_request(client, args[1], kind);
  }
  if (command == "set" && need(3)) {
    const auto value = number(args[3]);
    if (!value) return fail("VALUE must be a number, got '" + args[3] + "'");
    return node_request(client, args[1], msg::RequestKind::REQUEST_SET_PARAMETER, args[2], *value);
  }
  if ((command == "start" || command == "stop") && need(1)) {
    return launcher_request(client, args[1], command == "start" ? msg::RequestKind::REQUEST_START_PROCESS
                                                                : msg::RequestKind::REQUEST_STOP_PROCESS);
  }
  int result = -1;
  if (command == "echo") {
    tools::with_topic_type(args[1], [&](auto tag) { result = echo<typename decltype(tag)::type>(client, loop, args[1], static_cast<long>(count)); });
    return result;
  }
  if (command == "hz") {
    tools::with_topic_type(args[1], [&](auto tag) { result = hz<typename decltype(tag)::type>(client, args[1], window_s); });
    return result;
  }
  if (command == "walk" && need(1)) {
    const std::string& what = args[1];
    bool sent = false;
    if (what == "start") sent = client.walk_command(msg::WalkCommandKind::WALK_START, 0.0);
    else if (what == "stop") sent = client.walk_command(msg::WalkCommandKind::WALK_STOP, 0.0);
    else if (what == "step-length" && need(2)) sent = client.walk_command(msg::WalkCommandKind::WALK_SET_STEP_LENGTH, *step_length_m);
    else return fail(std::string("walk: expected start, stop or step-length METRES\n") + kUsage);
    if (!sent) return fail("no planner received the walk command");
    std::printf("walk %s: sent\n", what.c_str());
    return 0;
  }
  return fail("unknown or incomplete command '" + command + "'\n" + kUsage);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  try {
    runtime::EventLoop loop;  // Ctrl-C ends `echo` cleanly, so DDS removes its shared memory
    return run(std::vector<std::string>(argv + 1, argv + argc), loop);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
