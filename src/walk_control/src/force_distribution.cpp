#include "walk_control/force_distribution.hpp"

#include <algorithm>

namespace walk_control {

PerFoot<double> desired_vertical_forces(const Eigen::Vector2d& planned_zmp_xy_in_world,
                                        const PerFoot<Eigen::Vector2d>& ankle_xy_in_world, double total_fz_n) {
  const Eigen::Vector2d& right = ankle_xy_in_world[index(Foot::kRight)];
  const Eigen::Vector2d right_to_left = ankle_xy_in_world[index(Foot::kLeft)] - right;
  const double span_sq = right_to_left.squaredNorm();
  constexpr double kMinSpanSq_m2 = 1e-8;  // ankles within 0.1 mm: no meaningful direction
  double left_share = 0.5;
  if (span_sq > kMinSpanSq_m2) {
    left_share = std::clamp((planned_zmp_xy_in_world - right).dot(right_to_left) / span_sq, 0.0, 1.0);
  }
  PerFoot<double> fz{};
  fz[index(Foot::kLeft)] = left_share * total_fz_n;
  fz[index(Foot::kRight)] = (1.0 - left_share) * total_fz_n;
  return fz;
}

}  // namespace walk_control
