#pragma once
// Early touchdown: a swing foot that meets the ground (an obstacle) before its planned touchdown stays
// where it met it. The plan's horizontal swing goes on to the planned foothold; with the sole already
// held by friction, a position-controlled leg that follows it shoves the body backwards instead (read on
// the courses: a foot stopped 4 cm short on a wedge, the leg pushed on, the body fell back over that
// foot's heel; docs/decisions.md, "Early touchdown").
//
// Per foot, from the plan's phase and the ankle F/T:
//   free     the foot is where the plan puts it (offset 0);
//   held     the foot is planned in the air, in the last quarter of its swing, but its F/T rises by
//            contact_force_n over its reading in mid-swing: its x and y stay where they were at that
//            tick, through the rest of the swing and the foot's stance;
//   leaving  the held foot's next swing starts from where it stands and blends into the plan's swing,
//            the offset fading with a cosine ramp over the swing, so the next foothold is the plan's.
// The commander moves its ankle targets by offset_m(); the ZMP layer's kinematic estimator anchors the
// support foot there too (the same class on the same reference and F/T gives both the same offsets).
// No I/O, no allocation.
#include <array>

#include <Eigen/Core>

#include "walk_control/foot.hpp"

namespace walk_control {

struct TouchdownHoldConfig {
  bool enabled = true;
  /// Early contact: the ankle F/T z rises this much over its reading in the middle of the swing (the
  /// foot's own inertia, 20-26 N, and any sensor bias), two ticks in a row.
  double contact_force_n = 80.0;
  /// Only this late in the swing: before, a sole that touches is leaving the ground, or scuffs an edge it
  /// must still clear, far from its foothold (held there, a scuff stopped a walk: docs/decisions.md).
  double min_swing_progress = 0.75;
};

/// What the plan says of each foot this tick (from the gait reference).
struct PlannedContact {
  PerFoot<bool> in_air{};       ///< planned swing foot
  double swing_progress = 0.0;  ///< 0..1 through the current single support
};

/// In single support the swing foot is in the air, swing_progress through the phase; else neither.
PlannedContact planned_contact(const SupportState& support, double swing_progress);

class TouchdownHold {
 public:
  enum class State { kFree, kHeld, kLeaving };

  explicit TouchdownHold(const TouchdownHoldConfig& config = {}) : config_(config) {}

  /// One tick: planned_xy_m, each ankle's planned horizontal position in world; forces_n, each ankle
  /// F/T's z force (NaN: unknown). Returns offset_m() of both feet.
  const PerFoot<Eigen::Vector2d>& update(const PerFoot<Eigen::Vector2d>& planned_xy_m, const PlannedContact& plan,
                                         const PerFoot<double>& forces_n);
  void reset();

  State state(std::size_t foot) const { return feet_[foot].state; }
  /// The foot's position minus the plan's, xy [m]: zero when free.
  const PerFoot<Eigen::Vector2d>& offset_m() const { return offsets_m_; }

 private:
  static constexpr double kAirWindow[2] = {0.3, 0.7};  // of the swing: where the sole's air load is read
  struct AirLoad {
    double sum_n = 0.0;
    int samples = 0;
    int rising_ticks = 0;
  };
  struct FootHold {
    State state = State::kFree;
    AirLoad air;
    Eigen::Vector2d held_xy_m = Eigen::Vector2d::Zero();
    Eigen::Vector2d leaving_offset_m = Eigen::Vector2d::Zero();  // at the start of the next swing
    bool was_in_air = false;
  };

  bool sensed_contact(AirLoad& air, double progress, double force_n) const;
  Eigen::Vector2d step(FootHold& foot, const Eigen::Vector2d& planned_xy, const Eigen::Vector2d& last_offset,
                       bool in_air, double progress, double force_n) const;

  TouchdownHoldConfig config_;
  std::array<FootHold, 2> feet_{};
  PerFoot<Eigen::Vector2d> offsets_m_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
};

}  // namespace walk_control
