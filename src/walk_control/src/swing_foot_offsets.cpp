#include "walk_control/swing_foot_offsets.hpp"

#include "walk_control/smoothstep.hpp"

namespace walk_control {

void SwingFootOffsets::note_lift_off(std::size_t swing) {
  if (!was_in_air_[swing]) at_lift_off_m_[swing] = offset_m_[swing];
}

void SwingFootOffsets::move_swing_foot(std::size_t swing, const Eigen::Vector2d& wanted_m, double swing_progress,
                                       double ramp_fraction) {
  note_lift_off(swing);
  const double weight = smoothstep(swing_progress / ramp_fraction);
  offset_m_[swing] = at_lift_off_m_[swing] + weight * (wanted_m - at_lift_off_m_[swing]);
}

void SwingFootOffsets::scale(double factor) {
  for (auto& offset : offset_m_) offset *= factor;
}

void SwingFootOffsets::reset() {
  offset_m_ = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  at_lift_off_m_ = offset_m_;
  was_in_air_ = {};
}

}  // namespace walk_control
