#include "dds_tick_sink.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#ifdef WALK_SIM_HAS_RENDER
#include "walk_sim/snapshot.hpp"
#endif

namespace walk_sim::node {

DdsTickSink::DdsTickSink(walk::runtime::NodeRuntime& node, const Simulation& sim, std::vector<Snapshot> snapshots)
    : node_(node),
      sim_(sim),
      snapshots_(std::move(snapshots)),
      sensor_writer_(node.dds(), walk::topics::kSensorState),
      truth_writer_(node.dds(), walk::topics::kGroundTruth) {
  std::sort(snapshots_.begin(), snapshots_.end(),
            [](const Snapshot& a, const Snapshot& b) { return a.time_s < b.time_s; });
}

void DdsTickSink::publish(const walk::msg::SensorState& sensor, const walk::msg::GroundTruth& truth) {
  sensor_writer_.write(sensor);
  truth_writer_.write(truth);
  node_.record_tick(sensor.stamp().tick());
  take_due_snapshots(sensor.stamp().time_s());
}

void DdsTickSink::republish(const walk::msg::SensorState& sensor) { sensor_writer_.write(sensor); }

void DdsTickSink::rejected(const char* reason) {
  node_.count_rejected_input();
  node_.set_message(reason);
  std::fprintf(stderr, "[%s] rejected a command: %s\n", node_.name().c_str(), reason);
}

// Counted every time, printed the first time and every 1000th: a flood must not flood the log too.
void DdsTickSink::dropped(const char* reason) {
  node_.count_dropped_input();
  if (dropped_++ % 1000 == 0) std::fprintf(stderr, "[%s] dropped a command: %s\n", node_.name().c_str(), reason);
}

void DdsTickSink::late() { node_.count_missed_deadline(); }

void DdsTickSink::holding_measured() {
  node_.count_missed_deadline();
  node_.set_message("no command: holding the measured joint positions");
  std::fprintf(stderr, "[%s] no new command: holding the measured joint positions\n", node_.name().c_str());
}

void DdsTickSink::diverged(std::uint64_t tick) { node_.fail("physics diverged at tick " + std::to_string(tick)); }

void DdsTickSink::flush() {
  sensor_writer_.wait_for_acks(1.0);
  truth_writer_.wait_for_acks(1.0);
}

void DdsTickSink::take_due_snapshots(double time_s) {
  while (next_snapshot_ < snapshots_.size() && snapshots_[next_snapshot_].time_s <= time_s + 1e-9) {
    const Snapshot& shot = snapshots_[next_snapshot_++];
#ifdef WALK_SIM_HAS_RENDER
    try {
      GroundTruth truth;
      sim_.read_ground_truth(truth);
      CameraParams camera;  // follows the robot: looks at the point under the pelvis, 0.35 m up
      camera.lookat_m = {truth.base_in_world.position_m[0], truth.base_in_world.position_m[1], 0.35};
      camera.distance_m = 1.6;
      save_png(sim_, shot.file, 800, 600, camera);
      std::fprintf(stderr, "[%s] snapshot t=%.3f s -> %s\n", node_.name().c_str(), time_s, shot.file.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "[%s] warning: snapshot %s failed: %s\n", node_.name().c_str(), shot.file.c_str(), e.what());
    }
#else
    (void)sim_;
    std::fprintf(stderr, "[%s] warning: snapshot %s skipped: walk_sim_render (OSMesa) is not built\n",
                 node_.name().c_str(), shot.file.c_str());
#endif
  }
}

}  // namespace walk_sim::node
