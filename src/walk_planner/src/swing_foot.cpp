#include "walk_planner/swing_foot.hpp"

#include <algorithm>

namespace walk_planner {

SwingFoot::SwingFoot(const Eigen::Vector2d& from_xy, const Eigen::Vector2d& to_xy, double apex_height_m,
                     double duration_s)
    : from_xy_(from_xy), to_xy_(to_xy), apex_height_m_(apex_height_m), duration_s_(duration_s) {}

FootMotion SwingFoot::at(double time_since_liftoff_s) const {
  const double u = std::clamp(time_since_liftoff_s / duration_s_, 0.0, 1.0);
  const double u2 = u * u;
  const double u3 = u2 * u;
  // Horizontal blend s(u) and its derivatives in u.
  const double s = u3 * (10.0 - 15.0 * u + 6.0 * u2);
  const double ds = 30.0 * u2 * (1.0 - u) * (1.0 - u);
  const double dds = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u);
  // Height z(u) = 64 h (u - u^2)^3 and its derivatives in u.
  const double w = u - u2;
  const double dw = 1.0 - 2.0 * u;
  const double z = 64.0 * apex_height_m_ * w * w * w;
  const double dz = 64.0 * apex_height_m_ * 3.0 * w * w * dw;
  const double ddz = 64.0 * apex_height_m_ * (6.0 * w * dw * dw - 6.0 * w * w);

  const double rate = 1.0 / duration_s_;
  const Eigen::Vector2d delta = to_xy_ - from_xy_;
  FootMotion motion;
  motion.position << from_xy_ + s * delta, z;
  motion.velocity << ds * rate * delta, dz * rate;
  motion.acceleration << dds * rate * rate * delta, ddz * rate * rate;
  return motion;
}

}  // namespace walk_planner
