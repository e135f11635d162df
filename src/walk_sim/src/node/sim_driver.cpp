#include "sim_driver.hpp"

#include <cmath>

#include "sim_messages.hpp"

namespace walk_sim::node {
namespace {

/// Round-off slack on the URDF ranges (a commander clamping exactly to a limit must pass).
constexpr double kLimitSlack_rad = 1e-9;
/// Realtime: when the loop is this many ticks behind the wall clock it re-anchors (and counts it)
/// instead of stepping a burst.
constexpr int kMaxCatchUpTicks = 5;

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

SimDriver::SimDriver(const SimNodeConfig& config, Simulation& sim, const JointArray& initial_pose,
                     const JointRanges& ranges, const Vec3& sole_in_foot_m, TickSink& sink)
    : config_(config),
      sim_(sim),
      initial_pose_(initial_pose),
      ranges_(ranges),
      sole_in_foot_m_(sole_in_foot_m),
      sink_(sink) {
  if (config_.max_sim_time_s > 0.0) {
    max_ticks_ = static_cast<std::uint64_t>(std::llround(config_.max_sim_time_s * config_.control_rate_hz));
  }
}

void SimDriver::start(Clock::time_point now) {
  const Placement& at = config_.placement;
  sim_.reset(initial_pose_, at.x_m, at.y_m);
  if (at.drop_height_m > 0.0) {
    sim_.read_ground_truth(truth_);
    Pose base = truth_.base_in_world;
    base.position_m[2] += at.drop_height_m;
    sim_.place(base, truth_.joint_position_rad);
  }
  tick_ = 0;
  finished_ = max_ticks_ == 0 ? false : tick_ >= max_ticks_;
  next_tick_time_ = now + seconds(config_.tick_period_s());
  publish_current(now);
}

void SimDriver::on_command(const walk::msg::JointCommand& command) {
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

void SimDriver::update(Clock::time_point now, bool active, bool may_step) {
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

void SimDriver::update_lockstep(Clock::time_point now, bool may_step) {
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

void SimDriver::update_realtime(Clock::time_point now) {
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
      sim_.set_joint_targets(sample_.joint_position_rad);
      sink_.holding_measured();
    }
    advance_and_publish(now);
    next_tick_time_ += seconds(config_.tick_period_s());
    ++ticks_done;
  }
}

bool SimDriver::second_for_pending_tick(const walk::msg::JointCommand& command) {
  if (!have_pending_ || pending_.stamp().tick() != command.stamp().tick()) return false;
  if (!(pending_ == command)) sink_.dropped("a second, different command for the tick");
  return true;
}

bool SimDriver::valid(const walk::msg::JointCommand& command, const char*& reason) const {
  for (std::size_t j = 0; j < kJointCount; ++j) {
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

bool SimDriver::apply_pending(Clock::time_point now) {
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
  sim_.set_joint_targets(pending_.position());
  return true;
}

void SimDriver::advance_and_publish(Clock::time_point now) {
  if (sim_.step(config_.steps_per_tick()) != StepStatus::kOk) {
    finished_ = true;
    sink_.diverged(tick_);
    return;
  }
  ++tick_;
  if (max_ticks_ != 0 && tick_ >= max_ticks_) finished_ = true;
  publish_current(now);
}

void SimDriver::publish_current(Clock::time_point now) {
  sim_.read_sensors(sample_);  // one noise draw per tick: re-publishing sends this same sample
  sim_.read_ground_truth(truth_);
  const walk::msg::TickStamp stamp = tick_stamp(tick_, config_.control_rate_hz);
  to_message(sample_, stamp, sensor_msg_);
  to_message(truth_, stamp, sole_in_foot_m_, truth_msg_);
  sink_.publish(sensor_msg_, truth_msg_);
  last_publish_time_ = now;
}

void SimDriver::set_gain_scales(double kp_scale, double kd_scale) {
  PdGains gains = config_.sim.gains;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    gains.kp_nm_per_rad[j] *= kp_scale;
    gains.kd_nms_per_rad[j] *= kd_scale;
  }
  sim_.set_pd_gains(gains);
}

double SimDriver::wall_time_since_first_command_s(Clock::time_point now) const {
  return got_command_ ? std::chrono::duration<double>(now - first_command_time_).count() : 0.0;
}

}  // namespace walk_sim::node
