#pragma once
// The process side of TickSink: DDS writers, NodeRuntime telemetry, and the configured snapshots.
#include <cstddef>
#include <vector>

#include "sim_driver.hpp"
#include "walk_runtime/node.hpp"

namespace walk_sim::node {

class DdsTickSink : public TickSink {
 public:
  DdsTickSink(walk::runtime::NodeRuntime& node, const Simulation& sim, std::vector<Snapshot> snapshots);

  void publish(const walk::msg::SensorState& sensor, const walk::msg::GroundTruth& truth) override;
  void republish(const walk::msg::SensorState& sensor) override;
  void rejected(const char* reason) override;
  void dropped(const char* reason) override;
  void late() override;
  void holding_measured() override;
  void diverged(std::uint64_t tick) override;

  int sensor_readers() const { return sensor_writer_.matched(); }
  /// Before the process exits: lets the readers acknowledge the last ticks.
  void flush();

 private:
  void take_due_snapshots(double time_s);

  walk::runtime::NodeRuntime& node_;
  const Simulation& sim_;
  std::vector<Snapshot> snapshots_;  // sorted by time
  std::size_t next_snapshot_ = 0;
  unsigned long dropped_ = 0;
  walk::runtime::Writer<walk::msg::SensorState> sensor_writer_;
  walk::runtime::Writer<walk::msg::GroundTruth> truth_writer_;
};

}  // namespace walk_sim::node
