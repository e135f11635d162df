#pragma once

#include <Eigen/Geometry>

#include "walk_control/foot.hpp"

namespace walk_control {

/// One foot's ankle F/T wrench (what the foot receives from the ground, ankle axes, at the ankle origin,
/// docs/conventions.md) and the ankle pose in world (from the kinematics).
struct FootWrench {
  Eigen::Vector3d force_in_ankle_n{Eigen::Vector3d::Zero()};
  Eigen::Vector3d moment_in_ankle_nm{Eigen::Vector3d::Zero()};
  Eigen::Isometry3d ankle_in_world{Eigen::Isometry3d::Identity()};
};

/// Centre of pressure of one foot on its sole plane z = -sole_depth_m, in ankle axes [m] (the formula of
/// ZmpEstimator below). Not finite for fz = 0: check the load first.
inline Eigen::Vector3d cop_in_ankle(const Eigen::Vector3d& force_n, const Eigen::Vector3d& moment_nm,
                                    double sole_depth_m) {
  return {(-moment_nm.y() - sole_depth_m * force_n.x()) / force_n.z(),
          (moment_nm.x() - sole_depth_m * force_n.y()) / force_n.z(), -sole_depth_m};
}

struct ZmpEstimate {
  Eigen::Vector3d zmp_in_world{Eigen::Vector3d::Zero()};  ///< z: force-weighted sole height
  bool valid = false;                                     ///< total Fz >= min_total_fz
  PerFoot<Eigen::Vector3d> cop_in_world{};                ///< per-foot centre of pressure on its sole
  PerFoot<bool> cop_valid{};                              ///< foot Fz (ankle axes) >= min_foot_fz
  PerFoot<double> fz_in_world_n{};                        ///< vertical component of each foot's force
  double total_fz_n = 0.0;                                ///< over the feet with a valid CoP
};

/// Tuning of ZmpEstimator.
struct ZmpEstimatorConfig {
  double sole_depth_m = 0.0;  ///< ankle origin to sole surface: RobotDescription::sole_depth_m (no default)
  double min_foot_fz_n = 5.0;
  double min_total_fz_n = 30.0;
};

/// Measured ZMP from the two ankle wrenches (Kajita et al., "Introduction to Humanoid Robotics", §3.3).
/// Per foot, the CoP on the sole plane z = -d (d = sole_depth_m) of the ankle frame, where the horizontal
/// moment vanishes:  px = (-my - d*fx)/fz,  py = (mx - d*fy)/fz;  mapped to world with the ankle pose.
/// The ZMP is the CoPs weighted by each foot's world vertical force:
///   p = (p_R*fz_R + p_L*fz_L) / (fz_R + fz_L)
/// over the feet carrying at least min_foot_fz, and valid only if that total reaches min_total_fz.
class ZmpEstimator {
 public:
  using Config = ZmpEstimatorConfig;

  /// Throws std::invalid_argument naming the bad field.
  explicit ZmpEstimator(Config config);

  ZmpEstimate estimate(const PerFoot<FootWrench>& feet) const;

  const Config& config() const { return config_; }

 private:
  Config config_;
};

}  // namespace walk_control
