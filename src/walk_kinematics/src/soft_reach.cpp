#include "walk_kinematics/soft_reach.hpp"

#include <cmath>

namespace walk_kinematics {

double soft_reach_distance(double distance_m, double full_reach_m, double band_m) {
  if (!(band_m > 0.0)) return distance_m;
  const double free_m = full_reach_m - 2.0 * band_m;
  if (distance_m <= free_m) return distance_m;
  return free_m + band_m * (1.0 - std::exp(-(distance_m - free_m) / band_m));
}

Eigen::Isometry3d soften_reach(const Eigen::Isometry3d& ankle_in_pelvis, const Eigen::Vector3d& hip_in_pelvis,
                               double full_reach_m, double band_m, double& shortened_m) {
  const Eigen::Vector3d hip_to_ankle = ankle_in_pelvis.translation() - hip_in_pelvis;
  const double distance_m = hip_to_ankle.norm();
  const double soft_m = soft_reach_distance(distance_m, full_reach_m, band_m);
  shortened_m = distance_m - soft_m;
  Eigen::Isometry3d out = ankle_in_pelvis;
  if (shortened_m > 0.0) out.translation() = hip_in_pelvis + hip_to_ankle * (soft_m / distance_m);
  return out;
}

}  // namespace walk_kinematics
