#pragma once
// Heading: a stance foot that spins on what it stands on (on an edge or a strip's step there is little
// friction torque) turns the whole robot with it, because the IK places the pelvis and the swing foot
// relative to the stance foot's planned pose: every later step then leaves the path (read on the courses
// and the uneven floor: a 6-9 deg spin in one stance, the feet 10-15 cm off sideways three steps later).
//
// The spin e is measured: the stance foot's heading (the IMU's through the stance leg's encoders; hip yaw
// and ankle roll do not deflect) minus its target's. The swing foot's target is turned about the stance
// ankle by -e, ramped in over the first ramp_fraction of the swing, so it lands on the plan's foothold and
// heading. The stance foot's own correction fades with fade_time_s, which turns the pelvis back onto the
// path about a foot that now holds; in double support both corrections are held (the two feet close a loop).
// The stance foot's target never follows its measured heading: that is positive feedback, the foot pivots
// further (docs/decisions.md, "Heading hold"). Each foot's correction is a planar rigid motion (dx, dy,
// dyaw) of its target. No I/O, no allocation.
#include <array>

#include "walk_commander/gait_target.hpp"
#include "walk_control/touchdown_hold.hpp"

namespace walk_commander {

/// The numbers are rows of the commander's schema (commander_params.hpp: heading_*).
struct HeadingKeeperConfig {
  bool enabled = false;
  double fade_time_s = 0.3;          ///< the stance foot's correction decays with this time constant
  double ramp_fraction = 0.5;        ///< of the swing, over which the swing foot takes the correction
  double max_correction_rad = 0.35;  ///< |e| used at most (a swing hip's yaw range is about 0.28-0.4 rad)
};

class HeadingKeeper {
 public:
  explicit HeadingKeeper(const HeadingKeeperConfig& config = {}) : config_(config) {}

  /// One tick: `target` with each foot's correction applied. measured_yaw_rad: each foot's heading in
  /// world from the sensors (only the stance foot's is used).
  GaitTarget apply(const GaitTarget& target, const walk_control::PlannedContact& plan,
                   const walk_control::PerFoot<double>& measured_yaw_rad, double dt_s);
  void reset();

  /// The spin of the stance foot last measured [rad] (0 in double support).
  double stance_spin_rad() const { return spin_rad_; }
  /// Foot's correction: its target's heading change [rad].
  double correction_yaw_rad(std::size_t foot) const { return feet_[foot].yaw_rad; }

 private:
  struct Planar {
    double x_m = 0.0;
    double y_m = 0.0;
    double yaw_rad = 0.0;
  };
  static Planar mapping(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double yaw_rad);
  static Planar blend(const Planar& from, const Planar& to, double weight, const Eigen::Vector2d& pivot);
  static AnkleTarget moved(const AnkleTarget& ankle, const Planar& motion);

  HeadingKeeperConfig config_;
  std::array<Planar, 2> feet_{};
  std::array<Planar, 2> at_lift_off_{};
  std::array<bool, 2> was_in_air_{};
  double spin_rad_ = 0.0;
};

}  // namespace walk_commander
