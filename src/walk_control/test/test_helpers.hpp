#pragma once
// Builders shared by the tests: the cores configured from the project URDF's robot description, as the
// layer processes do, and bump readings for a known ground plane under the sole.

#include <cmath>
#include <cstddef>

#include "walk_control/bump_geometry.hpp"
#include "walk_control/foot.hpp"
#include "walk_control/joint_command_limiter.hpp"
#include "walk_control/zmp_estimator.hpp"
#include "walk_kinematics/project_robot.hpp"

namespace walk_control::test {

/// The layers' control period (200 Hz) and the feet's indices (0 = right, 1 = left), as the tests use them.
inline constexpr double kDt = 0.005;
inline constexpr std::size_t kR = index(Foot::kRight);
inline constexpr std::size_t kL = index(Foot::kLeft);

inline const walk_kinematics::RobotDescription& surena() { return walk_kinematics::project_robot(); }

inline BumpGeometryConfig geometry_config() {
  BumpGeometryConfig config;
  config.corner_in_ankle = surena().bump_corner_in_ankle;
  return config;
}

inline BumpGeometry geometry() { return BumpGeometry(geometry_config()); }

inline ZmpEstimatorConfig zmp_config() {
  ZmpEstimatorConfig config;
  config.sole_depth_m = surena().sole_depth_m;
  return config;
}

/// Readings for a planar ground whose distance below the sole is h(x, y) = h0 + gx*x + gy*y at each corner.
inline BumpReading reading_for_plane(double h0_m, double gx, double gy) {
  BumpReading reading;
  for (std::size_t i = 0; i < bump_layout::kCornerCount; ++i) {
    const auto& c = surena().bump_corner_in_ankle[i];
    const double distance = h0_m + gx * c.x_m + gy * c.y_m;
    reading.compression_m[i] = std::max(0.0, bump_layout::kTravel_m - distance);
  }
  return reading;
}

/// Readings for a sole that must rotate by Ry(pitch)*Rx(roll) to lie parallel to the ground, h0_m below the
/// ankle's sole point: the ground normal in the sole frame is Ry*Rx*e_z = (sin p cos r, -sin r, cos p cos r).
inline BumpReading reading_for_angles(double h0_m, double pitch_rad, double roll_rad) {
  const double nx = std::sin(pitch_rad) * std::cos(roll_rad);
  const double ny = -std::sin(roll_rad);
  const double nz = std::cos(pitch_rad) * std::cos(roll_rad);
  return reading_for_plane(h0_m, nx / nz, ny / nz);
}

inline BumpReading flat_reading(double distance_m) { return reading_for_plane(distance_m, 0.0, 0.0); }

/// A limiter of +-1 rad and 5 rad/s on every joint, started at zero (the benchmarks' and the allocation
/// test's: wide enough never to clamp what they send).
inline JointCommandLimiter wide_limiter() {
  JointLimits limits;
  limits.position_min_rad.fill(-1.0);
  limits.position_max_rad.fill(1.0);
  limits.velocity_max_rad_per_s.fill(5.0);
  JointCommandLimiter limiter(limits);
  limiter.reset(JointVector{});
  return limiter;
}

}  // namespace walk_control::test
