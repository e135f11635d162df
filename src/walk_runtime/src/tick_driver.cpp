#include "walk_runtime/tick_driver.hpp"

#include <cmath>

namespace walk::runtime {
namespace {

/// Round-off slack on the URDF ranges (a commander clamping exactly to a limit must pass).
constexpr double kLimitSlack_rad = 1e-9;
/// Realtime: when the loop is this many ticks behind the wall clock it re-anchors (and counts it)
/// instead of stepping a burst.
constexpr int kMaxCatchUpTicks = 5;

DriverClock::duration seconds(double s) {
  return std::chrono::duration_cast<DriverClock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

msg::TickStamp tick_stamp(std::uint64_t tick, int control_rate_hz) {
  msg::TickStamp stamp;
  stamp.tick(tick);
  stamp.time_s(static_cast<double>(tick) / static_cast<double>(control_rate_hz));
  return stamp;
}

TickDriver::TickDriver(const TickDriverConfig& config, DriverBackend& backend, const JointRanges& ranges,
                       TickSink& sink)
    : config_(config), backend_(backend), ranges_(ranges), sink_(sink) {
  if (config_.max_time_s > 0.0) {
    max_ticks_ = static_cast<std::uint64_t>(std::llround(config_.max_time_s * config_.control_rate_hz));
  }
}

void TickDriver::start(Clock::time_point now) {
  backend_.start();
  tick_ = 0;
  finished_ = max_ticks_ == 0 ? false : tick_ >= max_ticks_;
  next_tick_time_ = now + seconds(config_.tick_period_s());
  publish_current(now);
}

void TickDriver::on_command(const msg::JointCommand& command) {
  const std::uint64_t k = command.stamp().tick();
  if (k > tick_) {
    sink_.dropped("command for a tick not published yet");
    return;
  }
  if (second_for_pending_tick(command)) return;
  if (config_.timing == Timing::kLockstep) {
    if (k != tick_) return;  // an answer to an earlier tick (e.g. to a re-publish): already used
  } else {
    if (k + 1 < tick_) {
      sink_.late();
      return;
    }
    if (got_command_ && k <= last_applied_tick_) return;  // not newer than what is applied
  }
  pending_ = command;
  have_pending_ = true;
}

void TickDriver::update(Clock::time_point now, bool active, bool may_step) {
  if (finished_) return;
  if (!active) {
    paused_ = true;
    if (config_.timing == Timing::kLockstep && now - last_publish_time_ >= seconds(config_.republish_period_s)) {
      sink_.republish(sensor_msg_);
      last_publish_time_ = now;
    }
    return;
  }
  if (config_.timing == Timing::kLockstep) {
    update_lockstep(now, may_step);
  } else {
    update_realtime(now);
  }
}

void TickDriver::update_lockstep(Clock::time_point now, bool may_step) {
  if (have_pending_ && !may_step) return;
  if (have_pending_) {
    apply_pending(now);
    advance_and_publish(now);
    return;
  }
  if (now - last_publish_time_ >= seconds(config_.republish_period_s)) {
    sink_.republish(sensor_msg_);
    last_publish_time_ = now;
  }
}

void TickDriver::update_realtime(Clock::time_point now) {
  if (paused_) {
    next_tick_time_ = now + seconds(config_.tick_period_s());  // time stood still while paused
    paused_ = false;
    return;
  }
  int ticks_done = 0;
  while (now >= next_tick_time_ && !finished_) {
    if (ticks_done == kMaxCatchUpTicks) {
      sink_.late();
      next_tick_time_ = now + seconds(config_.tick_period_s());
      return;
    }
    if (have_pending_) {
      apply_pending(now);
      ticks_without_command_ = 0;
    } else if (got_command_ && ++ticks_without_command_ == config_.hold_after_missed_ticks) {
      // The commander went silent: hold where the joints are (as measured) rather than the last
      // target, which may have been a point on a moving trajectory.
      backend_.hold_measured();
      sink_.holding_measured();
    }
    advance_and_publish(now);
    next_tick_time_ += seconds(config_.tick_period_s());
    ++ticks_done;
  }
}

bool TickDriver::second_for_pending_tick(const msg::JointCommand& command) {
  if (!have_pending_ || pending_.stamp().tick() != command.stamp().tick()) return false;
  if (!(pending_ == command)) sink_.dropped("a second, different command for the tick");
  return true;
}

bool TickDriver::valid(const msg::JointCommand& command, const char*& reason) const {
  for (std::size_t j = 0; j < kDriverJoints; ++j) {
    const double q = command.position()[j];
    if (!std::isfinite(q)) {
      reason = "joint command is not finite";
      return false;
    }
    if (q < ranges_.lower_rad[j] - kLimitSlack_rad || q > ranges_.upper_rad[j] + kLimitSlack_rad) {
      reason = "joint command outside the URDF joint range";
      return false;
    }
  }
  return true;
}

bool TickDriver::apply_pending(Clock::time_point now) {
  have_pending_ = false;
  if (!got_command_) {
    got_command_ = true;
    first_command_tick_ = tick_;
    first_command_time_ = now;
  }
  last_applied_tick_ = pending_.stamp().tick();
  const char* reason = "";
  if (!valid(pending_, reason)) {
    sink_.rejected(reason);
    return false;
  }
  backend_.set_joint_targets(pending_.position());
  return true;
}

void TickDriver::advance_and_publish(Clock::time_point now) {
  std::string why;
  const DriverBackend::StepResult result = backend_.step(why);
  if (result != DriverBackend::StepResult::kOk) {
    finished_ = true;
    if (result == DriverBackend::StepResult::kFailed) sink_.failed(tick_, why);
    return;
  }
  ++tick_;
  if (max_ticks_ != 0 && tick_ >= max_ticks_) finished_ = true;
  publish_current(now);
}

void TickDriver::publish_current(Clock::time_point now) {
  // One reading per tick: re-publishing sends this same sample.
  backend_.read(tick_stamp(tick_, config_.control_rate_hz), sensor_msg_, truth_msg_);
  sink_.publish(sensor_msg_, truth_msg_);
  last_publish_time_ = now;
}

double TickDriver::wall_time_since_first_command_s(Clock::time_point now) const {
  return got_command_ ? std::chrono::duration<double>(now - first_command_time_).count() : 0.0;
}

}  // namespace walk::runtime
