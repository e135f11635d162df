#pragma once
// The simulator's tick logic, between the physics (Simulation) and the DDS shell (sim_main.cpp):
// the lockstep and realtime state machines of the tick protocol (src/walk_sim/README.md), command
// validation, hold policies, pause while inactive. No DDS here: outputs go to a TickSink, time is an
// argument, so the protocol is unit-tested without processes (test/sim_driver_test.cpp).
#include <chrono>
#include <cstdint>

#include "initial_pose.hpp"
#include "sim_node_config.hpp"
#include "walk_interfaces/topics.hpp"
#include "walk_sim/simulation.hpp"

namespace walk_sim::node {

using Clock = std::chrono::steady_clock;

/// Where the driver's outputs and events go (the DDS writers and NodeRuntime counters in the process).
class TickSink {
 public:
  virtual ~TickSink() = default;
  /// A new tick: sensor and ground truth for stamp.tick.
  virtual void publish(const walk::msg::SensorState& sensor, const walk::msg::GroundTruth& truth) = 0;
  /// The same sensor tick again (lockstep, while waiting for its command).
  virtual void republish(const walk::msg::SensorState& sensor) = 0;
  /// A command was refused for its values (NaN/inf, outside the URDF range); its tick holds the targets.
  virtual void rejected(const char* reason) = 0;
  /// A command was dropped for its tick: one not published yet, or a second, different one for a tick
  /// that already has its command (only the first command of a tick is applied).
  virtual void dropped(const char* reason) = 0;
  /// Realtime: a command arrived too late to be applied, or the loop fell behind the wall clock.
  virtual void late() = 0;
  /// Realtime: no new command for hold_after_missed_ticks ticks; now holding the measured position.
  virtual void holding_measured() = 0;
  /// The physics diverged; the driver stops stepping.
  virtual void diverged(std::uint64_t tick) = 0;
};

class SimDriver {
 public:
  SimDriver(const SimNodeConfig& config, Simulation& sim, const JointArray& initial_pose, const JointRanges& ranges,
            const Vec3& sole_in_foot_m, TickSink& sink);

  /// Resets the robot to the initial pose at the scenario placement and publishes tick 0.
  void start(Clock::time_point now);
  /// A command from walk/commander/joint_command (loop thread), from the one writer the reader is bound
  /// to (a second writer's samples are dropped before, walk_runtime/writer_binding.hpp). Only stored and
  /// classified here.
  void on_command(const walk::msg::JointCommand& command);
  /// Advances as far as the protocol allows at `now`. Inactive: paused (lockstep keeps re-publishing
  /// the current tick, time does not advance). `may_step` false (lockstep: the recorder is behind):
  /// the command waits, nothing is re-published.
  void update(Clock::time_point now, bool active, bool may_step = true);

  /// Live PD scale factors on the configured gains (walkctl set sim stiffness_scale 0.5).
  void set_gain_scales(double kp_scale, double kd_scale);

  std::uint64_t tick() const { return tick_; }
  double sim_time_s() const { return static_cast<double>(tick_) * config_.tick_period_s(); }
  /// max_sim_time_s reached (never when it is 0), or the physics diverged.
  bool finished() const { return finished_; }
  /// Wall time since the first command was applied, for the real-time factor (0 before).
  double wall_time_since_first_command_s(Clock::time_point now) const;
  std::uint64_t ticks_since_first_command() const { return got_command_ ? tick_ - first_command_tick_ : 0; }

 private:
  void update_lockstep(Clock::time_point now, bool may_step);
  void update_realtime(Clock::time_point now);
  /// Applies `pending_` if it passes validation; false when refused (previous targets held).
  bool apply_pending(Clock::time_point now);
  bool valid(const walk::msg::JointCommand& command, const char*& reason) const;
  /// The tick already has a pending command: an identical copy is a re-send (ignored), another one is
  /// dropped and counted. True when `command` was handled so.
  bool second_for_pending_tick(const walk::msg::JointCommand& command);
  void advance_and_publish(Clock::time_point now);
  void publish_current(Clock::time_point now);

  SimNodeConfig config_;
  Simulation& sim_;
  JointArray initial_pose_;
  JointRanges ranges_;
  Vec3 sole_in_foot_m_;
  TickSink& sink_;

  std::uint64_t tick_ = 0;
  std::uint64_t max_ticks_ = 0;  // 0 = unlimited
  bool finished_ = false;
  SensorSample sample_;
  GroundTruth truth_;
  walk::msg::SensorState sensor_msg_;
  walk::msg::GroundTruth truth_msg_;
  walk::msg::JointCommand pending_;
  bool have_pending_ = false;
  std::uint64_t last_applied_tick_ = 0;
  bool got_command_ = false;
  std::uint64_t first_command_tick_ = 0;
  Clock::time_point first_command_time_{};
  Clock::time_point last_publish_time_{};
  // Realtime pacing.
  Clock::time_point next_tick_time_{};
  bool paused_ = false;
  int ticks_without_command_ = 0;
};

}  // namespace walk_sim::node
