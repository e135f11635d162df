#pragma once
// When a lockstep driver may publish tick 0 and when it may step: the roll call (every launched
// process configured, the commander expecting every controller) before tick 0, and the recorder's
// back-pressure after it (never more than `window` ticks ahead of walk/record/progress), so that a
// run is the same from its first tick and its recording complete at any speed. No DDS here: the
// process feeds it the launcher table, node statuses and progress samples (docs/timing.md).
#include <chrono>
#include <cstdint>
#include <string>

#include "walk_runtime/roll_call.hpp"

namespace walk::runtime {

class LockstepGate {
 public:
  using Clock = std::chrono::steady_clock;
  struct Settings {
    double roll_call_timeout_s = 60.0;
    double launcher_wait_s = 3.0;
    int window_ticks = 8;
  };

  LockstepGate(std::string self, Settings settings, Clock::time_point created);

  RollCall& roll() { return roll_; }
  void on_progress(std::uint64_t tick);

  // Tick 0 may go out: the roll call is complete, or it timed out (then `why` says what was missing).
  bool may_start(Clock::time_point now, int recorder_writers, std::string& why) const;
  // The command for `tick` may be applied (a recorder, if any is alive, is close enough behind).
  bool may_step(std::uint64_t tick, int recorder_writers) const;
  // The recorder (if any is alive) has received everything up to `tick`.
  bool recorded(std::uint64_t tick, int recorder_writers) const;

 private:
  RollCall roll_;
  Settings settings_;
  Clock::time_point created_;
  std::int64_t progress_ = -1;  // the recorder's newest complete tick; -1 before its first report
};

}  // namespace walk::runtime
