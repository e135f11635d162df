#pragma once
// The DDS shell every sensor driver shares (walk_sim's MuJoCo, walk_replay's recording, a hardware
// driver): it publishes the back-end's readings on walk/sensor/state and walk/sim/ground_truth, feeds
// walk/commander/joint_command to the TickDriver (tick_driver.hpp), holds a lockstep run to the roll call
// and the recorder's progress (lockstep_gate.hpp), and reports to the node (counters, messages, the
// error state). The process around it declares its back-end's own parameters and calls run().
#include <string>

#include "walk_config/config_reader.hpp"
#include "walk_config/param_table.hpp"
#include "walk_runtime/dds_io.hpp"
#include "walk_runtime/lockstep_gate.hpp"
#include "walk_runtime/node_input.hpp"
#include "walk_runtime/tick_driver.hpp"

namespace walk::runtime {

struct DriverProcessConfig {
  TickDriverConfig ticks;
  /// Hold tick 0 (re-publishing it) until this many walk/sensor/state readers matched (0: do not wait).
  int start_after_readers = 0;
  LockstepGate::Settings lockstep;
};

/// The rows of the keys every driver's config shares (rendered in docs/parameters.md): the top level's,
/// then the `lockstep:` and `realtime:` sections' (lockstep_keys below). Defaults: the driver's own structs'.
struct DriverKeys {
  double republish_period_s = TickDriverConfig{}.republish_period_s;
  int start_after_readers = DriverProcessConfig{}.start_after_readers;
  static const config::ParamTable<DriverKeys>& describe();
};
/// The `lockstep:` section's rows, read straight into the gate's settings.
const config::ParamTable<LockstepGate::Settings>& lockstep_keys();
struct DriverRealtimeKeys {
  int hold_after_missed_ticks = TickDriverConfig{}.hold_after_missed_ticks;
  static const config::ParamTable<DriverRealtimeKeys>& describe();
};

/// The keys every driver's config shares (config/sim/sim.yaml, config/replay/replay.yaml): `timing`,
/// `republish_period_s`, `start_after_readers`, `lockstep:` {roll_call_timeout_s,
/// roll_call_launcher_wait_s, recorder_window_ticks} and `realtime:` {hold_after_missed_ticks}. The
/// control rate and the end of the run are the back-end's (the simulator's config, the recording's
/// stamps). Throws config::ConfigError naming the file and the key.
DriverProcessConfig read_driver_keys(const config::ConfigReader& root, int control_rate_hz);

class DriverProcess {
 public:
  DriverProcess(NodeRuntime& node, const DriverProcessConfig& config, DriverBackend& backend,
                const JointRanges& ranges);

  /// Spins until stopped or the driver finished, lets the recorder catch up, prints the real-time factor.
  int run();

 private:
  class Sink : public TickSink {
   public:
    explicit Sink(NodeRuntime& node);
    void publish(const msg::SensorState& sensor, const msg::GroundTruth& truth) override;
    void republish(const msg::SensorState& sensor) override;
    void rejected(const char* reason) override;
    void dropped(const char* reason) override;
    void late() override;
    void holding_measured() override;
    void failed(std::uint64_t tick, const std::string& why) override;
    int sensor_readers() const { return sensor_writer_.matched(); }
    /// Before the process exits: lets the readers acknowledge the last ticks.
    void flush();

   private:
    NodeRuntime& node_;
    unsigned long dropped_ = 0;
    Writer<msg::SensorState> sensor_writer_;
    Writer<msg::GroundTruth> truth_writer_;
  };

  bool lockstep() const { return config_.ticks.timing == Timing::kLockstep; }
  int recorders() const { return progress_.reader().present_writers(); }
  void take_gate_inputs();
  bool start_if_ready();
  void on_wake();
  double until_next_tick_s() const;
  void wait_for_recording();

  NodeRuntime& node_;
  const DriverProcessConfig config_;
  Sink sink_;
  TickDriver driver_;
  NodeInput<msg::JointCommand> commands_;
  LockstepGate gate_;
  NodeInput<msg::NodeStatus, 64> statuses_;
  NodeInput<msg::LauncherStatus, 8> tables_;
  NodeInput<msg::RecordProgress, 64> progress_;
  bool started_ = false;
  bool readers_ready_ = false;
};

}  // namespace walk::runtime
