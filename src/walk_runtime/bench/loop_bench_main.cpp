// walk_loop_bench: the floor of the control loop's DDS cost on this machine. A bare Fast DDS chain of
// the stack's shape, on the stack's topics, types and QoS (walk_interfaces/topics.hpp) but without the
// node runtime: one driver writes walk/sensor/state at the rate; four layer processes read it and each
// answers on walk/control/correction; a commander process reads the sensor tick and waits for the four
// corrections of that tick, then writes walk/commander/joint_command; the driver times the round trip.
// Each relay answers from its DDS listener thread (no event loop, no status heartbeat, no parameters):
// what is left is the transport. scripts/loop_bench runs it beside the real stack (docs/timing.md).
// Prints numbers; asserts nothing about time (the machines are shared).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "walk_runtime/command_line.hpp"
#include "walk_runtime/dds_io.hpp"
#include "walk_runtime/security.hpp"

using namespace walk;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kLayers = 4;
std::atomic<bool> g_stop{false};

void wait_for_stop() {
  signal(SIGTERM, [](int) { g_stop = true; });
  signal(SIGINT, [](int) { g_stop = true; });
  while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

// A layer: every sensor tick is answered with a correction for the same tick (the content is zero).
int run_layer(int index) {
  runtime::Participant dds("loop_bench_layer_" + std::to_string(index), runtime::domain_id_from_env());
  runtime::Writer<msg::Correction> writer(dds, topics::kCorrection);
  msg::Correction correction;
  correction.source("layer_" + std::to_string(index));
  std::mutex mutex;
  runtime::Reader<msg::SensorState> reader(dds, topics::kSensorState, [&](const msg::SensorState& sensor) {
    std::lock_guard<std::mutex> lock(mutex);
    correction.stamp(sensor.stamp());
    writer.write(correction);
  });
  wait_for_stop();
  return 0;
}

// The commander: sensor tick k plus the four corrections of tick k -> joint command tick k.
int run_commander() {
  runtime::Participant dds("loop_bench_commander", runtime::domain_id_from_env());
  runtime::Writer<msg::JointCommand> writer(dds, topics::kJointCommand);
  std::mutex mutex;
  std::map<std::uint64_t, int> arrived;  // tick -> sensor (1) + corrections (1 each)
  auto arrive = [&](std::uint64_t tick) {
    std::lock_guard<std::mutex> lock(mutex);
    if (++arrived[tick] == kLayers + 1) {
      msg::JointCommand command;
      command.stamp().tick(tick);
      writer.write(command);
    }
    while (arrived.size() > 64) arrived.erase(arrived.begin());
  };
  runtime::Reader<msg::SensorState> sensors(dds, topics::kSensorState,
                                            [&](const msg::SensorState& s) { arrive(s.stamp().tick()); });
  runtime::Reader<msg::Correction> corrections(dds, topics::kCorrection,
                                               [&](const msg::Correction& c) { arrive(c.stamp().tick()); });
  wait_for_stop();
  return 0;
}

// utime + stime of a process [s], from /proc.
double cpu_seconds(pid_t pid) {
  std::ifstream file("/proc/" + (pid == 0 ? std::string("self") : std::to_string(pid)) + "/stat");
  std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string field;
  double ticks = 0.0;
  for (int i = 3; i <= 15 && fields >> field; ++i)
    if (i >= 14) ticks += std::stod(field);
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  return pid;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return std::nan("");  // printed as nan: no answer came at all
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(p * static_cast<double>(values.size() - 1))];
}

struct DriverOptions {
  double rate_hz = 1000.0;
  double seconds = 5.0;
  double warmup_s = 2.0;
};

// The driver: spawns the relays, writes the sensor ticks at the rate, times each command's return.
int run_driver(const std::string& self, const DriverOptions& options) {
  std::vector<pid_t> relays;
  relays.reserve(kLayers + 1);
  for (int i = 0; i < kLayers; ++i) relays.push_back(spawn({self, "--role", "layer", "--index", std::to_string(i)}));
  relays.push_back(spawn({self, "--role", "commander"}));
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / options.rate_hz));
  const auto warmup_ticks = static_cast<std::uint64_t>(options.warmup_s * options.rate_hz);
  const auto ticks = warmup_ticks + static_cast<std::uint64_t>(options.seconds * options.rate_hz);
  std::vector<Clock::time_point> sent(ticks + 1), received(ticks + 1);
  std::vector<std::atomic<bool>> answered(ticks + 1);
  {
    runtime::Participant dds("loop_bench_driver", runtime::domain_id_from_env());
    runtime::Writer<msg::SensorState> writer(dds, topics::kSensorState);
    runtime::Reader<msg::JointCommand> reader(dds, topics::kJointCommand, [&](const msg::JointCommand& command) {
      const auto tick = command.stamp().tick();
      if (tick < ticks && !answered[tick]) received[tick] = Clock::now(), answered[tick] = true;
    });
    std::this_thread::sleep_for(std::chrono::seconds(1));  // discovery
    msg::SensorState sensor;
    std::vector<double> cpu_start;
    Clock::time_point cpu_start_time;
    const auto start = Clock::now();
    for (std::uint64_t tick = 0; tick < ticks; ++tick) {
      if (tick == warmup_ticks) {
        cpu_start_time = Clock::now();
        cpu_start = {cpu_seconds(0)};
        for (pid_t pid : relays) cpu_start.push_back(cpu_seconds(pid));
      }
      std::this_thread::sleep_until(start + period * tick);
      sensor.stamp().tick(tick);
      sent[tick] = Clock::now();
      writer.write(sensor);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    // The CPU window is the one actually measured: from the first measured tick to now (with the 100 ms
    // for the last answers), not the nominal --seconds.
    const double wall_s = std::chrono::duration<double>(Clock::now() - cpu_start_time).count();
    std::printf("bare chain, %g Hz, %g s (after %g s of warm-up), 1 driver + %d layers + 1 commander\n",
                options.rate_hz, options.seconds, options.warmup_s, kLayers);
    std::vector<double> latency_us;
    std::uint64_t without = 0;
    for (std::uint64_t tick = warmup_ticks; tick < ticks; ++tick) {
      // On time: back before the next tick is due (what a driver waiting for tick k's command can use).
      const bool on_time = answered[tick] && received[tick] < start + period * (tick + 1);
      if (!on_time) ++without;
      if (answered[tick])
        latency_us.push_back(std::chrono::duration<double, std::micro>(received[tick] - sent[tick]).count());
    }
    const auto measured = ticks - warmup_ticks;
    std::printf("  ticks %llu, without a command in time %llu (%.2f %%)\n", static_cast<unsigned long long>(measured),
                static_cast<unsigned long long>(without),
                100.0 * static_cast<double>(without) / static_cast<double>(measured));
    std::printf("  latency sensor -> command [us]: p50 %.0f, p99 %.0f, max %.0f\n", percentile(latency_us, 0.5),
                percentile(latency_us, 0.99), percentile(latency_us, 1.0));
    std::printf("  CPU [%% of a core]: driver %.1f", 100.0 * (cpu_seconds(0) - cpu_start[0]) / wall_s);
    for (std::size_t i = 0; i < relays.size(); ++i)
      std::printf(", %s %.1f", i < kLayers ? ("layer_" + std::to_string(i)).c_str() : "commander",
                  100.0 * (cpu_seconds(relays[i]) - cpu_start[i + 1]) / wall_s);
    std::printf("\n");
  }
  for (pid_t pid : relays) kill(pid, SIGTERM);
  for (pid_t pid : relays) waitpid(pid, nullptr, 0);
  return 0;
}

// Secure mode (WALK_SECURITY_DIR): each relay speaks as the stack's process in its place, so that the
// chain carries the same permissions and encryption as the stack (config/security/permissions.yaml).
void take_identity(const std::string& role, int index) {
  static constexpr std::array<const char*, kLayers> kLayerIdentities{"force_layer", "bump_layer", "ankle_orientation",
                                                                     "zmp_admittance"};
  const char* identity = role == "layer"       ? kLayerIdentities.at(static_cast<std::size_t>(index))
                         : role == "commander" ? "commander"
                                               : "sim";
  runtime::speak_as(identity, runtime::GivenIdentity::kReplace);
}

}  // namespace

// Failures are reported and returned as exit codes; an exception that still escapes (allocation, the
// standard library) ends the program through std::terminate, with its message.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  CLI::App app{"The floor of the control loop's DDS cost: a bare Fast DDS chain of the stack's shape, timed.",
               "walk_loop_bench"};
  runtime::set_up_command_line(app);
  DriverOptions options;
  std::string role = "driver";
  int index = 0;
  app.add_option("--rate", options.rate_hz, "ticks per second")
      ->check(runtime::number_above(0.0))
      ->capture_default_str();
  app.add_option("--seconds", options.seconds, "measured time [s]")
      ->check(runtime::number_above(0.0))
      ->capture_default_str();
  app.add_option("--warmup", options.warmup_s, "unmeasured ticks first [s]")
      ->check(runtime::number_at_least(0.0))
      ->capture_default_str();
  app.add_option("--role", role, "internal: the relay this process is")
      ->check(CLI::IsMember({"driver", "layer", "commander"}))
      ->group("");
  app.add_option("--index", index, "internal: the layer's index")->group("");
  if (const auto code = runtime::parse_command_line(app, argc, argv)) return *code;
  take_identity(role, index);
  if (role == "layer") return run_layer(index);
  if (role == "commander") return run_commander();
  return run_driver(argv[0], options);
}
