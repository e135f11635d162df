#include "walk_commander/heading_keeper.hpp"

#include <algorithm>
#include <cmath>

#include "walk_control/smoothstep.hpp"

namespace walk_commander {
namespace {

double wrapped(double angle_rad) { return std::atan2(std::sin(angle_rad), std::cos(angle_rad)); }

}  // namespace

// x' = R(yaw) (x - from) + to, as x' = R x + t.
HeadingKeeper::Planar HeadingKeeper::mapping(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double yaw_rad) {
  const Eigen::Rotation2Dd rotation(yaw_rad);
  const Eigen::Vector2d t = to - rotation * from;
  return {t.x(), t.y(), yaw_rad};
}

// Blended about `pivot`: the pivot's displacement and the yaw are interpolated, so the point that matters
// (the foot's planned ankle) moves on a straight line between its two images. Interpolating the motions'
// translations instead would blend about the world origin: off by w (1 - w) yaw^2 / 2 times the foot's
// distance from it (1 cm at 0.2 rad and 2 m).
HeadingKeeper::Planar HeadingKeeper::blend(const Planar& from, const Planar& to, double weight,
                                           const Eigen::Vector2d& pivot) {
  const auto displacement = [&pivot](const Planar& m) {
    return Eigen::Vector2d(Eigen::Rotation2Dd(m.yaw_rad) * pivot + Eigen::Vector2d(m.x_m, m.y_m) - pivot);
  };
  const Eigen::Vector2d d = displacement(from) + weight * (displacement(to) - displacement(from));
  const double yaw_rad = from.yaw_rad + weight * (to.yaw_rad - from.yaw_rad);
  const Eigen::Vector2d t = pivot + d - Eigen::Rotation2Dd(yaw_rad) * pivot;
  return {t.x(), t.y(), yaw_rad};
}

AnkleTarget HeadingKeeper::moved(const AnkleTarget& ankle, const Planar& motion) {
  AnkleTarget out = ankle;
  const Eigen::Rotation2Dd rotation(motion.yaw_rad);
  out.position_in_world.head<2>() =
      rotation * ankle.position_in_world.head<2>() + Eigen::Vector2d(motion.x_m, motion.y_m);
  out.rotation_in_world =
      Eigen::AngleAxisd(motion.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * ankle.rotation_in_world;
  return out;
}

GaitTarget HeadingKeeper::apply(const GaitTarget& target, const walk_control::PlannedContact& plan,
                                const walk_control::PerFoot<double>& measured_yaw_rad, double dt_s) {
  spin_rad_ = 0.0;
  if (!config_.enabled) return target;
  const bool single_support = plan.in_air[0] != plan.in_air[1];
  if (single_support) {
    const std::size_t swing = plan.in_air[0] ? 0 : 1;
    const std::size_t stance = 1 - swing;
    const double keep = std::exp(-std::max(dt_s, 0.0) / config_.fade_time_s);
    feet_[stance] = blend({}, feet_[stance], keep, target.ankle[stance].position_in_world.head<2>());
    const AnkleTarget stance_target = moved(target.ankle[stance], feet_[stance]);
    if (std::isfinite(measured_yaw_rad[stance])) {
      spin_rad_ = std::clamp(wrapped(measured_yaw_rad[stance] - stance_target.yaw_rad()), -config_.max_correction_rad,
                             config_.max_correction_rad);
    }
    if (!was_in_air_[swing]) at_lift_off_[swing] = feet_[swing];
    // World -> the IK's frame, where the stance foot stands at its corrected target: the swing foot's
    // planned foothold (world) mapped by it lands there in the world.
    const Planar wanted = mapping(target.ankle[stance].position_in_world.head<2>(),
                                  stance_target.position_in_world.head<2>(), -spin_rad_);
    feet_[swing] =
        blend(at_lift_off_[swing], wanted, walk_control::smoothstep(plan.swing_progress / config_.ramp_fraction),
              target.ankle[swing].position_in_world.head<2>());
  }
  for (std::size_t f = 0; f < 2; ++f) was_in_air_[f] = plan.in_air[f];
  GaitTarget out = target;
  for (std::size_t f = 0; f < 2; ++f) out.ankle[f] = moved(target.ankle[f], feet_[f]);
  return out;
}

void HeadingKeeper::reset() {
  feet_ = {};
  at_lift_off_ = {};
  was_in_air_ = {};
  spin_rad_ = 0.0;
}

}  // namespace walk_commander
