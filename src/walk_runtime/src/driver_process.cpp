#include "walk_runtime/driver_process.hpp"

#include <cstdio>
#include <thread>

namespace walk::runtime {

const config::ParamTable<DriverKeys>& DriverKeys::describe() {
  static const config::ParamTable<DriverKeys> table{
      {"republish_period_s", "s", &DriverKeys::republish_period_s, 0.005, 10.0, false,
       "lockstep: the current tick is sent again this often while its command is awaited"},
      {"start_after_readers", "1", &DriverKeys::start_after_readers, 0, 64, false,
       "tick 0 is held (sent again) until this many sensor readers matched (0: do not wait)"},
  };
  return table;
}

const config::ParamTable<LockstepGate::Settings>& lockstep_keys() {
  using K = LockstepGate::Settings;
  static const config::ParamTable<K> table{
      {"roll_call_timeout_s", "s", &K::roll_call_timeout_s, 0.0, 600.0, false,
       "tick 0 waits at most this long for every launched node's roll call"},
      {"roll_call_launcher_wait_s", "s", &K::launcher_wait_s, 0.0, 600.0, false,
       "this long for the launcher's list of the nodes it started"},
      {"recorder_window_ticks", "1", &K::window_ticks, 1, 24, false,
       "the simulator runs at most this many ticks ahead of what the recorder has"},
  };
  return table;
}

const config::ParamTable<DriverRealtimeKeys>& DriverRealtimeKeys::describe() {
  static const config::ParamTable<DriverRealtimeKeys> table{
      {"hold_after_missed_ticks", "1", &DriverRealtimeKeys::hold_after_missed_ticks, 1, 100000, false,
       "real time: no new command for this many ticks holds the measured position"},
  };
  return table;
}

namespace {

// The rows of `section` into `keys` (absent: left as they are), every key of it read.
template <typename Keys>
void read_section(const config::ConfigReader& root, const char* section, const config::ParamTable<Keys>& table,
                  Keys& keys) {
  if (!root.has(section)) return;
  const config::ConfigReader cfg = root.section(section);
  config::read_params(cfg, table, keys);
  cfg.finish();
}

}  // namespace

DriverProcessConfig read_driver_keys(const config::ConfigReader& root, int control_rate_hz) {
  DriverProcessConfig c;
  c.ticks.control_rate_hz = control_rate_hz;
  c.ticks.timing = root.choice_or("timing", "lockstep", {"lockstep", "realtime"}) == "lockstep" ? Timing::kLockstep
                                                                                                : Timing::kRealtime;
  DriverKeys top;
  config::read_params(root, DriverKeys::describe(), top);
  c.ticks.republish_period_s = top.republish_period_s;
  c.start_after_readers = top.start_after_readers;
  read_section(root, "lockstep", lockstep_keys(), c.lockstep);
  DriverRealtimeKeys realtime;
  read_section(root, "realtime", DriverRealtimeKeys::describe(), realtime);
  c.ticks.hold_after_missed_ticks = realtime.hold_after_missed_ticks;
  return c;
}

DriverProcess::Sink::Sink(NodeRuntime& node)
    : node_(node), sensor_writer_(node.dds(), topics::kSensorState), truth_writer_(node.dds(), topics::kGroundTruth) {}

void DriverProcess::Sink::publish(const msg::SensorState& sensor, const msg::GroundTruth& truth) {
  sensor_writer_.write(sensor);
  truth_writer_.write(truth);
  node_.record_tick(sensor.stamp().tick());
}

void DriverProcess::Sink::republish(const msg::SensorState& sensor) { sensor_writer_.write(sensor); }

void DriverProcess::Sink::rejected(const char* reason) {
  node_.count_rejected_input();
  node_.set_message(reason);
  std::fprintf(stderr, "[%s] rejected a command: %s\n", node_.name().c_str(), reason);
}

// Counted every time, printed the first time and every 1000th: a flood must not flood the log too.
void DriverProcess::Sink::dropped(const char* reason) {
  node_.count_dropped_input();
  if (dropped_++ % 1000 == 0) std::fprintf(stderr, "[%s] dropped a command: %s\n", node_.name().c_str(), reason);
}

void DriverProcess::Sink::late() { node_.count_missed_deadline(); }

void DriverProcess::Sink::holding_measured() {
  node_.count_missed_deadline();
  node_.set_message("no command: holding the measured joint positions");
  std::fprintf(stderr, "[%s] no new command: holding the measured joint positions\n", node_.name().c_str());
}

void DriverProcess::Sink::failed(std::uint64_t tick, const std::string& why) {
  node_.fail(why + " at tick " + std::to_string(tick));
}

void DriverProcess::Sink::flush() {
  sensor_writer_.wait_for_acks(1.0);
  truth_writer_.wait_for_acks(1.0);
}

DriverProcess::DriverProcess(NodeRuntime& node, const DriverProcessConfig& config, DriverBackend& backend,
                             const JointRanges& ranges)
    : node_(node),
      config_(config),
      sink_(node),
      driver_(config.ticks, backend, ranges, sink_),
      // One commander: a second writer of joint commands is dropped and counted (docs/topics.md, Receivers).
      commands_(node, topics::kJointCommand, one_writer<msg::JointCommand>()),
      // Lockstep: the roll call before tick 0 and the recorder's back-pressure (lockstep_gate.hpp).
      gate_(node.name(), config.lockstep, DriverClock::now()),
      statuses_(node, topics::kNodeStatus),
      tables_(node, topics::kLauncherStatus),
      progress_(node, topics::kRecordProgress),
      readers_ready_(config.start_after_readers == 0) {
  node.add_dropped_inputs([this] { return commands_.dropped(); });
}

int DriverProcess::run() {
  // Real time: the loop sleeps until the next tick is due, woken earlier only by an input; lockstep
  // steps on the command's arrival, and the idle wake-ups only serve the roll call and re-sends.
  const int code = lockstep() ? node_.spin([this] { on_wake(); }, 0.01)
                              : node_.spin([this] { on_wake(); }, config_.ticks.tick_period_s(),
                                           [this] { return until_next_tick_s(); });
  wait_for_recording();
  sink_.flush();
  const double wall_s = driver_.wall_time_since_first_command_s(DriverClock::now());
  const double driven_s = static_cast<double>(driver_.ticks_since_first_command()) * config_.ticks.tick_period_s();
  std::fprintf(stderr, "[%s] %.3f s driven in %.3f s wall since the first command: real-time factor %.2f\n",
               node_.name().c_str(), driven_s, wall_s, wall_s > 0.0 ? driven_s / wall_s : 0.0);
  return node_.state() == NodeState::STATE_ERROR ? 1 : code;
}

void DriverProcess::take_gate_inputs() {
  statuses_.drain([this](const msg::NodeStatus& s) { gate_.roll().on_status(s); });
  tables_.drain([this](const msg::LauncherStatus& t) { gate_.roll().on_launcher(t); });
  progress_.drain([this](const msg::RecordProgress& p) { gate_.on_progress(p.stamp().tick()); });
}

// Tick 0 goes out once the lockstep roll call is complete (or timed out, said why), at once otherwise.
bool DriverProcess::start_if_ready() {
  std::string why;
  if (lockstep() && !gate_.may_start(DriverClock::now(), recorders(), why)) return false;
  if (!why.empty()) std::fprintf(stderr, "[%s] lockstep start: %s\n", node_.name().c_str(), why.c_str());
  if (progress_.reader().dds_alive_count() != recorders())  // the race writer_presence.hpp works around
    std::fprintf(stderr, "[%s] walk/record/progress: %d present writers, %d alive by DDS's count\n",
                 node_.name().c_str(), recorders(), progress_.reader().dds_alive_count());
  driver_.start(DriverClock::now());
  return true;
}

void DriverProcess::on_wake() {
  take_gate_inputs();
  if (!started_ && !(started_ = start_if_ready())) return;
  commands_.drain([this](const msg::JointCommand& c) { driver_.on_command(c); });
  readers_ready_ = readers_ready_ || sink_.sensor_readers() >= config_.start_after_readers;
  const bool may_step = !lockstep() || gate_.may_step(driver_.tick(), recorders());
  driver_.update(DriverClock::now(), node_.active() && readers_ready_, may_step);
  if (driver_.finished()) node_.loop().request_stop();
}

// Real time, ticking: the time left to the next tick; otherwise (not started, paused) a tick period.
double DriverProcess::until_next_tick_s() const {
  if (!started_ || !node_.active() || !readers_ready_) return config_.ticks.tick_period_s();
  return std::chrono::duration<double>(driver_.next_tick_time() - DriverClock::now()).count();
}

// Lockstep: the recording holds the last tick before the driver leaves (at most 5 s).
void DriverProcess::wait_for_recording() {
  const auto until = DriverClock::now() + std::chrono::seconds(5);
  while (lockstep() && started_ && !gate_.recorded(driver_.tick(), recorders()) && DriverClock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    take_gate_inputs();
  }
}

}  // namespace walk::runtime
