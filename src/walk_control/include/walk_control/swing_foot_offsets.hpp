#pragma once
// Per-foot horizontal foothold offsets that move only while a foot is in the air: the shape the step
// adjuster and the foothold keeper share. A swing foot leaves the offset it lifted off with and reaches
// the wanted one over the first ramp_fraction of its swing (smoothstep), following it after that; a landed
// foot keeps its offset through its stance and starts its next swing from it. No I/O, no allocation.
#include <Eigen/Core>

#include "walk_control/foot.hpp"

namespace walk_control {

class SwingFootOffsets {
 public:
  /// The swing foot this tick: its offset toward wanted_m (world xy) at swing_progress of the swing.
  void move_swing_foot(std::size_t swing, const Eigen::Vector2d& wanted_m, double swing_progress, double ramp_fraction);
  /// Ends a tick: in_air, the plan's swing foot (a foot seen in the air for the first time lifts off).
  void end_tick(const PerFoot<bool>& in_air) { was_in_air_ = in_air; }
  /// Scales both offsets (a disabled law fading out).
  void scale(double factor);
  void reset();
  const PerFoot<Eigen::Vector2d>& offset_m() const { return offset_m_; }
  /// Where the foot's offset was when it last lifted off.
  const Eigen::Vector2d& at_lift_off_m(std::size_t foot) const { return at_lift_off_m_[foot]; }
  /// Takes the lift-off offset of a foot seen in the air for the first time, without moving it.
  void note_lift_off(std::size_t swing);

 private:
  PerFoot<Eigen::Vector2d> offset_m_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  PerFoot<Eigen::Vector2d> at_lift_off_m_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  PerFoot<bool> was_in_air_{};
};

}  // namespace walk_control
