#include "walk_runtime/lockstep_gate.hpp"

#include <algorithm>

namespace walk::runtime {

LockstepGate::LockstepGate(std::string self, Settings settings, Clock::time_point created)
    : roll_(std::move(self)), settings_(settings), created_(created) {}

void LockstepGate::on_progress(std::uint64_t tick) { progress_ = std::max(progress_, static_cast<std::int64_t>(tick)); }

bool LockstepGate::may_start(Clock::time_point now, int recorder_writers, std::string& why) const {
  why = roll_.missing(recorder_writers);
  if (why.empty()) return true;
  const double waited_s = std::chrono::duration<double>(now - created_).count();
  if (!roll_.launcher_seen() && waited_s >= settings_.launcher_wait_s) {
    why = "no launcher table (not started by walk_launch): starting without a roll call";
    return true;
  }
  if (waited_s >= settings_.roll_call_timeout_s) {
    why = "roll call timed out, still missing: " + why;
    return true;
  }
  return false;
}

bool LockstepGate::may_step(std::uint64_t tick, int recorder_writers) const {
  if (recorder_writers == 0) return true;
  return static_cast<std::int64_t>(tick) - progress_ <= settings_.window_ticks;
}

bool LockstepGate::recorded(std::uint64_t tick, int recorder_writers) const {
  return recorder_writers == 0 || progress_ >= static_cast<std::int64_t>(tick);
}

}  // namespace walk::runtime
