#pragma once
// What the commander does when the plan stops mid-walk (the planner died or hangs): with no plan there
// is no next step, so the robot is put into a held double-support posture, quasi-statically, starting
// from the last target the commander placed (corrections included, so nothing steps):
//   0. wait (wait_s, given to begin): the target stays where it starts (a restarted commander's
//      start-up blend from the measured joints runs out first);
//   1. lower (lower_time_s): a foot in the air goes straight down to the other ankle's height, sole
//      level (heading kept), in a cosine ramp; the CoM is held. Which foot is in the air: the
//      geometry (an ankle more than in_air_above_m above the other); where it cannot tell, the force
//      sensors (one foot carries more than contact_force_n, the other not: the encoders do not see the
//      links bend, so a foot can be up by less than in_air_above_m in their view);
//   2. search: if that foot's F/T then carries less than search_force_n, it feels for the ground at
//      a constant search_speed_m_per_s (slow: no impact to mistake for contact), at most
//      search_depth_m further down; the CoM goes down as far (a leg at full reach lowers its foot
//      only with the pelvis: measured, a swing foot behind the robot moved 2 mm for a 2 cm search). The encoders' view
//      of its height is off by what the links bend and the robot leans (about a centimetre after a second held on one
//      foot, in real time). No ground within the depth: held on one foot, the CoM not moved (kHeldOnOneFoot);
//   3. shift (shift_time_s): the CoM moves in xy to the midpoint of the two ankles, inside the
//      double-support polygon, in a cosine ramp; its height is kept;
//   4. held.
// From the shift on, the lowered foot also shares the load: on a position-controlled robot the split
// between two feet on the ground follows their heights more than the CoM, so while its F/T carries
// less than share_low of the two feet's load it goes down, above share_high up, at the search speed
// and within search_depth_m of the other foot's height.
// Frames: world, as GaitTarget. No I/O.
#include <array>
#include <limits>

#include "walk_commander/gait_target.hpp"

namespace walk_commander {

struct SafeStopConfig {
  double lower_time_s = 0.6;
  double shift_time_s = 2.0;
  double in_air_above_m = 0.005;
  double contact_force_n = 40.0;  // about 10 % of the 429 N weight
  double search_force_n = 100.0;  // about a quarter of it: the lowered foot takes a share
  double search_speed_m_per_s = 0.01;
  double search_depth_m = 0.02;
  double share_low = 0.35;
  double share_high = 0.65;
};

/// Vertical force on each foot's sensor [N], 0 right, 1 left; NaN where unknown.
using FootForcesN = std::array<double, 2>;
constexpr FootForcesN kUnknownForces{std::numeric_limits<double>::quiet_NaN(),
                                     std::numeric_limits<double>::quiet_NaN()};

class SafeStop {
 public:
  enum class Phase { kOff, kLowering, kSearching, kShifting, kHeld, kHeldOnOneFoot };

  explicit SafeStop(const SafeStopConfig& config = SafeStopConfig{}) : config_(config) {}

  void begin(const GaitTarget& last, const FootForcesN& forces_n = kUnknownForces, double wait_s = 0.0);
  void reset() { phase_ = Phase::kOff; }
  /// The target for this tick: advances the motion by dt_s; the forces end the search.
  GaitTarget step(double dt_s, const FootForcesN& forces_n = kUnknownForces);

  bool engaged() const { return phase_ != Phase::kOff; }
  Phase phase() const { return phase_; }
  int lowered_foot() const { return lowered_foot_; }  ///< 0 right, 1 left, -1: both were down
  double searched_m() const { return searched_m_; }   ///< how far the search went below the other foot

 private:
  GaitTarget at(double lower_fraction, double shift_fraction) const;
  void search(double dt_s, const FootForcesN& forces_n);
  void share_load(double dt_s, const FootForcesN& forces_n);
  int foot_in_the_air(const GaitTarget& last, const FootForcesN& forces_n) const;

  SafeStopConfig config_;
  Phase phase_ = Phase::kOff;
  GaitTarget start_;
  int lowered_foot_ = -1;
  double elapsed_s_ = 0.0;
  double wait_s_ = 0.0;
  double shift_start_s_ = 0.0;
  double searched_m_ = 0.0;
};

const char* to_string(SafeStop::Phase phase);

}  // namespace walk_commander
