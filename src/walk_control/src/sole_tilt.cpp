#include "walk_control/sole_tilt.hpp"

#include <algorithm>
#include <cmath>

namespace walk_control {
namespace {

Eigen::Matrix3d rotation_of(SoleTilt tilt) {
  return (Eigen::AngleAxisd(tilt.pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(tilt.roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

SoleTilt tilt_of(const Eigen::Matrix3d& r) {
  // Rz(y) Ry(p) Rx(r): row 2 is (-sin p, cos p sin r, cos p cos r), independent of the yaw.
  return {std::asin(std::clamp(-r(2, 0), -1.0, 1.0)), std::atan2(r(2, 1), r(2, 2))};
}

SoleTilt ground_under(SoleTilt sole, SoleTilt align) { return tilt_of(rotation_of(sole) * rotation_of(align)); }

}  // namespace walk_control
