#include "walk_control/touchdown_hold.hpp"

#include <algorithm>
#include <cmath>

namespace walk_control {
namespace {

// 0 -> 1 with zero slope at both ends.
double cosine_ramp(double u) { return 0.5 * (1.0 - std::cos(M_PI * std::clamp(u, 0.0, 1.0))); }

}  // namespace

PlannedContact planned_contact(const SupportState& support, double swing_progress) {
  PlannedContact plan;
  if (!support.is_single_support()) return plan;
  plan.in_air[index(support.swing_foot())] = true;
  plan.swing_progress = swing_progress;
  return plan;
}

void TouchdownHold::reset() {
  feet_ = {};
  for (auto& offset : offsets_m_) offset.setZero();
}

// The sole's load in the air (its own inertia, and any bias of the sensor) is measured in the swing's
// middle; contact is a rise of contact_force_n over it, two ticks in a row (one is a spike), late in the swing.
bool TouchdownHold::sensed_contact(AirLoad& air, double progress, double force_n) const {
  if (!std::isfinite(force_n)) {
    air.rising_ticks = 0;
    return false;
  }
  if (progress > kAirWindow[0] && progress < kAirWindow[1]) {
    air.sum_n += force_n;
    ++air.samples;
    return false;
  }
  if (progress <= config_.min_swing_progress || air.samples == 0) return false;
  const bool rising = force_n - air.sum_n / air.samples > config_.contact_force_n;
  air.rising_ticks = rising ? air.rising_ticks + 1 : 0;
  return air.rising_ticks >= 2;
}

Eigen::Vector2d TouchdownHold::step(FootHold& foot, const Eigen::Vector2d& planned_xy,
                                    const Eigen::Vector2d& last_offset, bool in_air, double progress,
                                    double force_n) const {
  const bool lifting_off = in_air && !foot.was_in_air;
  foot.was_in_air = in_air;
  if (lifting_off) foot.air = {};
  const bool early_contact = config_.enabled && in_air && sensed_contact(foot.air, progress, force_n);
  if (early_contact && foot.state != State::kHeld) {
    foot.state = State::kHeld;
    foot.held_xy_m = planned_xy + last_offset;  // where the foot was sent (a leaving foot: with its offset)
  } else if (foot.state == State::kHeld && lifting_off) {
    foot.state = State::kLeaving;
    foot.leaving_offset_m = foot.held_xy_m - planned_xy;
  } else if (foot.state == State::kLeaving && !in_air) {
    foot.state = State::kFree;
  }
  switch (foot.state) {
    case State::kHeld: return foot.held_xy_m - planned_xy;
    case State::kLeaving: return (1.0 - cosine_ramp(progress)) * foot.leaving_offset_m;
    case State::kFree: break;
  }
  return Eigen::Vector2d::Zero();
}

const PerFoot<Eigen::Vector2d>& TouchdownHold::update(const PerFoot<Eigen::Vector2d>& planned_xy_m,
                                                      const PlannedContact& plan, const PerFoot<double>& forces_n) {
  for (std::size_t f = 0; f < kFootCount; ++f)
    offsets_m_[f] = step(feet_[f], planned_xy_m[f], offsets_m_[f], plan.in_air[f], plan.swing_progress, forces_n[f]);
  return offsets_m_;
}

}  // namespace walk_control
