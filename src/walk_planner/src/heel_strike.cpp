#include "walk_planner/heel_strike.hpp"

#include <algorithm>
#include <cmath>

namespace walk_planner {
namespace {

double smoothstep(double x) {
  const double s = std::clamp(x, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

}  // namespace

double HeelStrike::swing_pitch_rad(double u) const {
  if (toe_up_rad <= 0.0) return 0.0;
  return -toe_up_rad * smoothstep((u - start_fraction) / (1.0 - start_fraction));
}

double HeelStrike::landing_pitch_rad(double v) const { return -toe_up_rad * (1.0 - smoothstep(v)); }

Eigen::Vector3d HeelStrike::ankle_offset_m(double pitch_rad, double yaw_rad) const {
  // Heel in the ankle frame h = (-b, 0, -a); pitched by p it is at (-b cos p - a sin p, 0, b sin p - a cos p).
  // The ankle moves by h - R(p) h so that the heel stays put.
  const double b = heel_back_m, a = ankle_height_m;
  const double c = std::cos(pitch_rad), s = std::sin(pitch_rad);
  const double forward = -b - (-b * c - a * s);
  const double up = -a - (b * s - a * c);
  return {forward * std::cos(yaw_rad), forward * std::sin(yaw_rad), up};
}

}  // namespace walk_planner
