#pragma once
// Which of one foot's four bump corners to believe (docs/decisions.md, "Sensor faults"). A corner is
// distrusted while it is
//  - frozen: its reading has not changed at all while each of the other (trusted) corners moved and now
//    reads far from it (a dead corner reading 0 under a standing sole, or one stuck at a value); a
//    healthy corner changes with them, and one pinned by an obstacle at 0 is excluded by the geometry
//    anyway,
//  - noisy: it jitters from tick to tick (second difference: a landing corner moves steadily) while the
//    other trusted corners stand still,
//  - dropping: it is invalid too often (a single dropped tick is already excluded by BumpGeometry).
// The layers fit the plane through the trusted corners (eq. 4's mean over them too), and with fewer than
// three trusted corners a foot has no estimate, so the layer's correction decays as when it is inactive.
#include "walk_control/bump_geometry.hpp"
#include "walk_control/bump_sensor_layout.hpp"

namespace walk_control {

enum class CornerFault { kNone, kFrozen, kNoisy, kDropping };
const char* to_string(CornerFault fault);

struct BumpCornerMonitorConfig {
  /// A corner has "moved" once it left the reading it last moved from by this much [m].
  double move_m = 0.005;
  /// Frozen: unchanged this long after the last of the other three moved [s] (a healthy corner of a
  /// sole that lands tilted reaches the ground within this).
  double frozen_confirm_s = 0.15;
  /// Noisy: mean |second difference| of the reading, over ticks where the other trusted corners change by at
  /// most still_m, above noisy_above_m (cleared below noisy_clear_m) [m]; averaged with time constant jitter_tau_s.
  double still_m = 0.0004;       ///< about one encoder count
  double noisy_above_m = 0.001;  ///< a healthy walk: at most 0.28 mm (flat and wedge)
  double noisy_clear_m = 0.0005;
  double jitter_tau_s = 0.5;
  /// Dropping: share of invalid ticks (time constant dropout_tau_s) above dropping_above, cleared below
  /// dropping_clear.
  double dropping_above = 0.1;
  double dropping_clear = 0.02;
  double dropout_tau_s = 1.0;
  int min_trusted = 3;  ///< fewer trusted corners: no estimate for this foot
};

/// One foot's reading with the distrusted corners marked invalid.
struct CornerScreen {
  BumpReading reading;
  bump_layout::PerCorner<CornerFault> fault{};
  int trusted = 4;
  bool usable = true;  ///< trusted >= min_trusted
};

class BumpCornerMonitor {
 public:
  using Config = BumpCornerMonitorConfig;
  explicit BumpCornerMonitor(Config config = Config{}) : config_(config) {}

  CornerScreen screen(const BumpReading& raw, double dt_s);
  void reset() { *this = BumpCornerMonitor(config_); }

 private:
  void track_moves(const BumpReading& raw, const bump_layout::PerCorner<bool>& usable);
  CornerFault judge(std::size_t corner, const BumpReading& raw, const bump_layout::PerCorner<bool>& usable,
                    double dt_s);
  /// Every other trusted corner (at least two) moved since this one last changed, and now reads at least
  /// move_m away from it.
  bool others_disagree_since_change(std::size_t corner, const BumpReading& raw,
                                    const bump_layout::PerCorner<bool>& usable) const;

  Config config_;
  bool started_ = false;
  bump_layout::PerCorner<double> last_m_{};    // last valid reading
  bump_layout::PerCorner<double> anchor_m_{};  // reading at the last move
  bump_layout::PerCorner<unsigned long> moves_{};
  bump_layout::PerCorner<bump_layout::PerCorner<unsigned long>> moves_at_change_{};
  bump_layout::PerCorner<double> confirm_s_{};
  bump_layout::PerCorner<double> step_m_{};  // this tick's change (0 when invalid)
  bump_layout::PerCorner<double> last_step_m_{};
  bump_layout::PerCorner<double> curvature_m_{};  // |change of the change|
  bump_layout::PerCorner<bool> last_usable_{};
  bump_layout::PerCorner<double> jitter_m_{};
  bump_layout::PerCorner<double> invalid_share_{};
  bump_layout::PerCorner<CornerFault> fault_{};
};

/// BumpGeometry's estimate from the trusted corners; no height and no plane when the foot is not usable.
BumpEstimate screened_estimate(const BumpGeometry& geometry, const CornerScreen& screen);

}  // namespace walk_control
