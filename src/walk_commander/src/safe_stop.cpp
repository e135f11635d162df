#include "walk_commander/safe_stop.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace walk_commander {
namespace {

// 0 -> 1 with zero slope at both ends.
double cosine_ramp(double fraction) {
  const double f = std::clamp(fraction, 0.0, 1.0);
  return 0.5 - 0.5 * std::cos(M_PI * f);
}

bool loaded(const FootForcesN& forces_n, std::size_t foot, double contact_force_n) {
  return std::isfinite(forces_n[foot]) && forces_n[foot] > contact_force_n;
}

}  // namespace

// The geometry first: the F/T (unscreened here) never picks a foot the encoders see lower.
int SafeStop::foot_in_the_air(const GaitTarget& last, const FootForcesN& forces_n) const {
  const double rise_m = last.ankle[0].position_in_world.z() - last.ankle[1].position_in_world.z();
  if (rise_m > config_.in_air_above_m) return 0;
  if (-rise_m > config_.in_air_above_m) return 1;
  const bool right = loaded(forces_n, 0, config_.contact_force_n);
  const bool left = loaded(forces_n, 1, config_.contact_force_n);
  const bool known = std::isfinite(forces_n[0]) && std::isfinite(forces_n[1]);
  return known && right != left ? (right ? 1 : 0) : -1;
}

void SafeStop::begin(const GaitTarget& last, const FootForcesN& forces_n, double wait_s) {
  start_ = last;
  elapsed_s_ = 0.0;
  wait_s_ = std::isfinite(wait_s) && wait_s > 0.0 ? wait_s : 0.0;
  shift_start_s_ = wait_s_;
  searched_m_ = 0.0;
  lowered_foot_ = foot_in_the_air(last, forces_n);
  phase_ = lowered_foot_ >= 0 ? Phase::kLowering : Phase::kShifting;
}

GaitTarget SafeStop::step(double dt_s, const FootForcesN& forces_n) {
  if (phase_ == Phase::kOff) return start_;
  const double dt = std::isfinite(dt_s) && dt_s > 0.0 ? dt_s : 0.0;
  elapsed_s_ += dt;
  const double lowering_s = std::max(0.0, elapsed_s_ - wait_s_);
  const double lower = config_.lower_time_s > 0.0 ? lowering_s / config_.lower_time_s : 1.0;
  if (phase_ == Phase::kLowering && lower >= 1.0) phase_ = Phase::kSearching;
  if (phase_ == Phase::kSearching) search(dt, forces_n);
  const double shift =
      config_.shift_time_s > 0.0 ? std::max(0.0, elapsed_s_ - shift_start_s_) / config_.shift_time_s : 1.0;
  if (phase_ == Phase::kShifting && shift >= 1.0) phase_ = Phase::kHeld;
  const bool shifting = phase_ == Phase::kShifting || phase_ == Phase::kHeld;
  if (shifting && lowered_foot_ >= 0) share_load(dt, forces_n);
  return at(lower, shifting ? shift : 0.0);
}

// Down at the search speed while the lowered foot's sensor says it carries too little. Contact, or an
// unknown reading (nothing to feel with: the geometry is trusted, as without a sensor), ends the search
// and the CoM shift begins; no ground within the depth holds the robot on its stance foot.
void SafeStop::search(double dt_s, const FootForcesN& forces_n) {
  const double force_n = forces_n[static_cast<std::size_t>(lowered_foot_)];
  if (!std::isfinite(force_n) || force_n >= config_.search_force_n) {
    phase_ = Phase::kShifting;
    shift_start_s_ = elapsed_s_;
    return;
  }
  if (searched_m_ >= config_.search_depth_m) {
    phase_ = Phase::kHeldOnOneFoot;
    return;
  }
  searched_m_ = std::min(config_.search_depth_m, searched_m_ + config_.search_speed_m_per_s * dt_s);
}

void SafeStop::share_load(double dt_s, const FootForcesN& forces_n) {
  const auto lowered = static_cast<std::size_t>(lowered_foot_);
  const double total_n = forces_n[0] + forces_n[1];
  if (!std::isfinite(total_n) || total_n <= config_.contact_force_n) return;  // unknown, or in the air
  const double share = forces_n[lowered] / total_n;
  const double step_m = config_.search_speed_m_per_s * dt_s;
  if (share < config_.share_low) searched_m_ = std::min(config_.search_depth_m, searched_m_ + step_m);
  if (share > config_.share_high) searched_m_ = std::max(-config_.search_depth_m, searched_m_ - step_m);
}

GaitTarget SafeStop::at(double lower_fraction, double shift_fraction) const {
  GaitTarget target = start_;
  if (lowered_foot_ >= 0) {
    const AnkleTarget& from = start_.ankle[static_cast<std::size_t>(lowered_foot_)];
    const AnkleTarget& stance = start_.ankle[static_cast<std::size_t>(1 - lowered_foot_)];
    AnkleTarget& foot = target.ankle[static_cast<std::size_t>(lowered_foot_)];
    const double s = cosine_ramp(lower_fraction);
    foot.position_in_world.z() =
        from.position_in_world.z() + s * (stance.position_in_world.z() - from.position_in_world.z()) - searched_m_;
    const Eigen::Quaterniond tilted(from.rotation_in_world);
    const Eigen::Quaterniond level(Eigen::AngleAxisd(from.yaw_rad(), Eigen::Vector3d::UnitZ()));
    foot.rotation_in_world = tilted.slerp(s, level).toRotationMatrix();
  }
  const Eigen::Vector2d midpoint =
      0.5 * (target.ankle[0].position_in_world.head<2>() + target.ankle[1].position_in_world.head<2>());
  const double s = cosine_ramp(shift_fraction);
  target.com_in_world.head<2>() = start_.com_in_world.head<2>() + s * (midpoint - start_.com_in_world.head<2>());
  // The CoM goes down with a searching foot: a leg at full reach lowers its foot only with the pelvis.
  target.com_in_world.z() = start_.com_in_world.z() - std::max(0.0, searched_m_);
  return target;
}

const char* to_string(SafeStop::Phase phase) {
  switch (phase) {
    case SafeStop::Phase::kOff: return "off";
    case SafeStop::Phase::kLowering: return "lowering the foot in the air";
    case SafeStop::Phase::kSearching: return "feeling for the ground";
    case SafeStop::Phase::kShifting: return "moving the CoM between the feet";
    case SafeStop::Phase::kHeld: return "held in double support";
    case SafeStop::Phase::kHeldOnOneFoot: return "held on one foot: no ground found under the lowered foot";
  }
  return "?";
}

}  // namespace walk_commander
