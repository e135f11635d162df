#pragma once

#include <Eigen/Core>

namespace walk_planner {

/// Sole position, velocity and acceleration in world [m, m/s, m/s^2].
struct FootMotion {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

/// Swing-foot trajectory of one step, sole frame origin in world, lift-off at time 0, touchdown at
/// duration_s. Horizontal: minimum-jerk blend s(u) = 10u^3 - 15u^4 + 6u^5, u = t / duration;
/// height: z(u) = 64 h u^3 (1 - u)^3. Both have zero velocity and acceleration at lift-off and
/// touchdown, and the height peaks at h = apex_height_m at mid-swing (u = 1/2).
/// Outside [0, duration] the foot rests at the nearer end. Cheap, no allocation.
class SwingFoot {
 public:
  SwingFoot(const Eigen::Vector2d& from_xy, const Eigen::Vector2d& to_xy, double apex_height_m, double duration_s);

  FootMotion at(double time_since_liftoff_s) const;

 private:
  Eigen::Vector2d from_xy_;
  Eigen::Vector2d to_xy_;
  double apex_height_m_;
  double duration_s_;
};

}  // namespace walk_planner
