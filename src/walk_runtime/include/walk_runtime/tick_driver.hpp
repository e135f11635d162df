#pragma once
// The driver boundary (docs/architecture.md, "The driver boundary"): the tick protocol every sensor driver
// speaks (src/walk_sim/README.md, docs/timing.md), over a small back-end interface. The protocol is the
// lockstep and real-time state machines, command validation against the URDF ranges, the hold policies
// and the pause while inactive; the back-end is the robot: MuJoCo (walk_sim), a recorded run
// (walk_replay), or a hardware interface. No DDS here: outputs go to a TickSink, time is an argument, so
// the protocol is unit-tested without processes (src/walk_sim/test/sim_driver_test.cpp).
#include <array>
#include <chrono>
#include <cstdint>
#include <string>

#include "walk_interfaces/topics.hpp"

namespace walk::runtime {

using DriverClock = std::chrono::steady_clock;
inline constexpr std::size_t kDriverJoints = 12;
using JointTargets = std::array<double, kDriverJoints>;  // [rad], URDF order (docs/conventions.md)

enum class Timing {
  kLockstep,  ///< step only when the commander's command for the current tick arrived
  kRealtime,  ///< wall-clock paced, newest command applied each tick (as hardware would)
};

/// The tick's stamp: tick k of the control loop, time k / control_rate_hz (the division keeps the stamp
/// exact and equal in every process).
msg::TickStamp tick_stamp(std::uint64_t tick, int control_rate_hz);

/// What the tick protocol needs of the robot it drives.
class DriverBackend {
 public:
  enum class StepResult { kOk, kFailed, kEnded };

  virtual ~DriverBackend() = default;
  /// The robot in its initial state; tick 0's readings follow.
  virtual void start() = 0;
  /// Joint position targets from the first tick after this call on.
  virtual void set_joint_targets(const JointTargets& q_rad) = 0;
  /// The commander went silent: hold the joints where they are now.
  virtual void hold_measured() = 0;
  /// One control tick on. kFailed (the physics diverged) and kEnded (a recording ran out) stop the
  /// driver; `why` says what happened.
  virtual StepResult step(std::string& why) = 0;
  /// This tick's readings, stamped `stamp`; called once per published tick (one noise draw per tick).
  virtual void read(const msg::TickStamp& stamp, msg::SensorState& sensor, msg::GroundTruth& truth) = 0;
};

/// Where the driver's outputs and events go (the DDS writers and NodeRuntime counters in the process).
class TickSink {
 public:
  virtual ~TickSink() = default;
  /// A new tick: sensor and ground truth for stamp.tick.
  virtual void publish(const msg::SensorState& sensor, const msg::GroundTruth& truth) = 0;
  /// The same sensor tick again (lockstep, while waiting for its command).
  virtual void republish(const msg::SensorState& sensor) = 0;
  /// A command was refused for its values (NaN/inf, outside the URDF range); its tick holds the targets.
  virtual void rejected(const char* reason) = 0;
  /// A command was dropped for its tick: one not published yet, or a second, different one for a tick
  /// that already has its command (only the first command of a tick is applied).
  virtual void dropped(const char* reason) = 0;
  /// Realtime: a command arrived too late to be applied, or the loop fell behind the wall clock.
  virtual void late() = 0;
  /// Realtime: no new command for hold_after_missed_ticks ticks; now holding the measured position.
  virtual void holding_measured() = 0;
  /// The back-end failed (the physics diverged); the driver stops stepping.
  virtual void failed(std::uint64_t tick, const std::string& why) = 0;
};

struct TickDriverConfig {
  Timing timing = Timing::kLockstep;
  int control_rate_hz = 200;
  double max_time_s = 0.0;  ///< 0 = run until stopped
  double republish_period_s = 2.0;
  int hold_after_missed_ticks = 20;

  double tick_period_s() const { return 1.0 / control_rate_hz; }
};

/// The joint range every command must respect (the URDF's), [rad].
struct JointRanges {
  JointTargets lower_rad{};
  JointTargets upper_rad{};
};

class TickDriver {
 public:
  using Clock = DriverClock;

  TickDriver(const TickDriverConfig& config, DriverBackend& backend, const JointRanges& ranges, TickSink& sink);

  /// Puts the back-end in its initial state and publishes tick 0.
  void start(Clock::time_point now);
  /// A command from walk/commander/joint_command (loop thread), from the one writer the reader is bound
  /// to (a second writer's samples are dropped before, walk_runtime/writer_binding.hpp). Only stored and
  /// classified here.
  void on_command(const msg::JointCommand& command);
  /// Advances as far as the protocol allows at `now`. Inactive: paused (lockstep keeps re-publishing
  /// the current tick, time does not advance). `may_step` false (lockstep: the recorder is behind):
  /// the command waits, nothing is re-published.
  void update(Clock::time_point now, bool active, bool may_step = true);

  std::uint64_t tick() const { return tick_; }
  double time_s() const { return static_cast<double>(tick_) * config_.tick_period_s(); }
  /// max_time_s reached (never when it is 0), or the back-end stopped (failed or ended).
  bool finished() const { return finished_; }
  /// Realtime: when the next tick is due (the driver's loop sleeps until then).
  Clock::time_point next_tick_time() const { return next_tick_time_; }
  /// Wall time since the first command was applied, for the real-time factor (0 before).
  double wall_time_since_first_command_s(Clock::time_point now) const;
  std::uint64_t ticks_since_first_command() const { return got_command_ ? tick_ - first_command_tick_ : 0; }

 private:
  void update_lockstep(Clock::time_point now, bool may_step);
  void update_realtime(Clock::time_point now);
  /// Applies `pending_` if it passes validation; false when refused (previous targets held).
  bool apply_pending(Clock::time_point now);
  bool valid(const msg::JointCommand& command, const char*& reason) const;
  /// The tick already has a pending command: an identical copy is a re-send (ignored), another one is
  /// dropped and counted. True when `command` was handled so.
  bool second_for_pending_tick(const msg::JointCommand& command);
  void advance_and_publish(Clock::time_point now);
  void publish_current(Clock::time_point now);

  TickDriverConfig config_;
  DriverBackend& backend_;
  JointRanges ranges_;
  TickSink& sink_;

  std::uint64_t tick_ = 0;
  std::uint64_t max_ticks_ = 0;  // 0 = unlimited
  bool finished_ = false;
  msg::SensorState sensor_msg_;
  msg::GroundTruth truth_msg_;
  msg::JointCommand pending_;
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

}  // namespace walk::runtime
