#pragma once
// A recorded run as the tick driver's back-end (walk_runtime/tick_driver.hpp): the recording's
// walk/sensor/state (and walk/sim/ground_truth, when recorded) served tick by tick, so the planner, the
// layers and the commander run again on recorded data in closed timing (lockstep: each tick waits for
// its command, as in the run). The n-th recorded tick is replayed as tick n (the recording must hold
// every tick from its first on, once: a re-published tick is kept once; without recorded ground truth the
// ground-truth topic carries empty samples stamped with the tick). The targets move nothing: the
// commands themselves are on walk/commander/joint_command for a recorder.
#include <string>
#include <vector>

#include "walk_runtime/tick_driver.hpp"

namespace walk_record::node {

struct RecordedTicks {
  std::vector<walk::msg::SensorState> sensor;
  std::vector<walk::msg::GroundTruth> truth;  // empty when the recording has none
  int control_rate_hz = 0;                    // from the stamps: tick / time
};

/// Reads `path` (an indexed MCAP, as walk_record writes it). Throws std::runtime_error naming the file
/// and what is wrong (no sensor ticks, a missing tick, stamps that give no control rate).
RecordedTicks read_recorded_ticks(const std::string& path);

class ReplayBackend : public walk::runtime::DriverBackend {
 public:
  explicit ReplayBackend(RecordedTicks ticks) : ticks_(std::move(ticks)) {}

  void start() override { next_ = 0; }
  void set_joint_targets(const walk::runtime::JointTargets&) override {}  // a recording moves no joint
  void hold_measured() override {}
  StepResult step(std::string& why) override;
  void read(const walk::msg::TickStamp& stamp, walk::msg::SensorState& sensor, walk::msg::GroundTruth& truth) override;

  std::size_t ticks() const { return ticks_.sensor.size(); }

 private:
  RecordedTicks ticks_;
  std::size_t next_ = 0;
};

}  // namespace walk_record::node
