#pragma once
// Keeps a leg out of its straight-knee singularity. Near full extension the knee angle needed per
// metre of hip-ankle distance grows without bound, so an ankle target that crosses full reach makes
// the knee snap to straight (the joint limiter then rate-limits the jump: a jolt at the sole). Here
// distances beyond (full - 2 band) are compressed smoothly (continuous slope) towards (full - band),
// along the hip-ankle line: the ankle stays a little short of its target and the knee stays bent.
#include <Eigen/Geometry>

namespace walk_kinematics {

/// d for d <= full - 2 band; above, (full - 2 band) + band (1 - exp(-(d - full + 2 band) / band)).
/// band <= 0 disables it (returns d).
double soft_reach_distance(double distance_m, double full_reach_m, double band_m);

/// The ankle target moved along the hip-ankle line to soft_reach_distance; orientation unchanged.
/// `shortened_m` receives how far it moved (0 when inside the free range).
Eigen::Isometry3d soften_reach(const Eigen::Isometry3d& ankle_in_pelvis, const Eigen::Vector3d& hip_in_pelvis,
                               double full_reach_m, double band_m, double& shortened_m);

}  // namespace walk_kinematics
