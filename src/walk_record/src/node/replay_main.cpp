// walk_replay: a sensor driver that replays a recording (the driver boundary's second back-end,
// docs/architecture.md). Publishes the recorded walk/sensor/state (and walk/sim/ground_truth) tick by
// tick and takes walk/commander/joint_command as the simulator does, so the controllers run again on
// recorded data in closed timing: in lockstep a replayed walk gives the commands of the recorded one.
//   walk_replay [--name replay] [--config config/replay/replay.yaml] [--set recording=run.mcap]...
// The control rate comes from the recording's stamps. A configuration error (or an unreadable
// recording) exits 2 and is the node's error state.
#include <limits>

#include "walk_record/node/replay_backend.hpp"
#include "walk_runtime/driver_process.hpp"
#include "walk_runtime/node_main.hpp"

using namespace walk;

namespace {

// The recorded stream moves no joint: every finite target passes (NaN and inf are still refused).
runtime::JointRanges any_finite_target() {
  runtime::JointRanges ranges;
  ranges.lower_rad.fill(-std::numeric_limits<double>::max());
  ranges.upper_rad.fill(std::numeric_limits<double>::max());
  return ranges;
}

}  // namespace

int main(int argc, char** argv) {
  return runtime::run_node(argc, argv, "replay", msg::NodeRole::ROLE_DRIVER, [](runtime::NodeRuntime& node) {
    const auto cfg = node.load_config();
    const std::string recording = cfg.text("recording");
    walk_record::node::RecordedTicks ticks;
    try {
      ticks = walk_record::node::read_recorded_ticks(recording);
    } catch (const std::runtime_error& e) {
      throw config::ConfigError(cfg.file() + ": recording: " + e.what());
    }
    const runtime::DriverProcessConfig config = runtime::read_driver_keys(cfg, ticks.control_rate_hz);
    cfg.finish();
    std::fprintf(stderr, "[%s] %s: %zu ticks at %d Hz%s\n", node.name().c_str(), recording.c_str(), ticks.sensor.size(),
                 ticks.control_rate_hz, ticks.truth.empty() ? " (no ground truth)" : "");
    walk_record::node::ReplayBackend backend(std::move(ticks));
    runtime::DriverProcess driver(node, config, backend, any_finite_target());
    node.configured();
    return driver.run();
  });
}
