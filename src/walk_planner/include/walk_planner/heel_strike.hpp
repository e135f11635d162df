#pragma once
// Heel strike: the swing foot comes down toe up by toe_up_rad and rolls flat in the double support that
// follows, pivoting about its heel. Why: at 1 km/h the flat-foot touchdown asks more of the swing leg
// than its length (the commander's soft-reach cap holds the foot 7-9 mm above its plan for the last
// 0.2 s of every swing, then it lands flat about 40 ms late: docs/decisions.md). Toe up by 5 deg, the
// heel reaches the ground with the ankle heel_back * sin(5 deg), about 7 mm, higher. 0 = flat landing.
//
// Frames: pitch about the foot's heading-frame y, + = toe down (so the toe-up pitch is negative); the
// heel point is heel_back_m behind the ankle and ankle_height_m below it, on the sole.
#include <Eigen/Core>

namespace walk_planner {

struct HeelStrike {
  double toe_up_rad = 0.0;      ///< toe-up angle at touchdown, [0, 0.2]
  double heel_back_m = 0.0;     ///< ankle to the heel, along the sole (GaitConfig: robot description)
  double ankle_height_m = 0.0;  ///< ankle above the sole (GaitConfig: robot description)
  double start_fraction = 0.5;  ///< of the swing: the toe starts to rise here

  /// Ankle pitch during the swing, u = time since lift-off / swing duration in [0, 1].
  double swing_pitch_rad(double u) const;
  /// Ankle pitch of the foot that just landed, v = time since touchdown / double support in [0, 1].
  double landing_pitch_rad(double v) const;
  /// Ankle position offset (world, yaw of the foot) for a pitch: the heel stays where a flat foot's
  /// heel is, so the foot rolls about it.
  Eigen::Vector3d ankle_offset_m(double pitch_rad, double yaw_rad) const;
};

}  // namespace walk_planner
