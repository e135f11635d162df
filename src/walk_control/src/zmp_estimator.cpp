#include "walk_control/zmp_estimator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace walk_control {

ZmpEstimator::ZmpEstimator(Config config) : config_(config) {
  if (!(std::isfinite(config.sole_depth_m) && config.sole_depth_m > 0.0 && config.sole_depth_m < 0.2)) {
    throw std::invalid_argument("ZMP estimator: sole_depth_m must be in (0, 0.2) m (robot description), got " +
                                std::to_string(config.sole_depth_m));
  }
  if (!(std::isfinite(config.min_foot_fz_n) && config.min_foot_fz_n > 0.0)) {
    throw std::invalid_argument("ZMP estimator: min_foot_fz_n must be > 0 N, got " +
                                std::to_string(config.min_foot_fz_n));
  }
  if (!(std::isfinite(config.min_total_fz_n) && config.min_total_fz_n >= config.min_foot_fz_n)) {
    throw std::invalid_argument("ZMP estimator: min_total_fz_n must be >= min_foot_fz_n, got " +
                                std::to_string(config.min_total_fz_n));
  }
}

ZmpEstimate ZmpEstimator::estimate(const PerFoot<FootWrench>& feet) const {
  ZmpEstimate out;
  const double d = config_.sole_depth_m;
  Eigen::Vector3d weighted_sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < kFootCount; ++i) {
    const Eigen::Vector3d& f = feet[i].force_in_ankle_n;
    const Eigen::Vector3d& m = feet[i].moment_in_ankle_nm;
    const Eigen::Isometry3d& pose = feet[i].ankle_in_world;
    const bool finite = f.allFinite() && m.allFinite() && pose.matrix().allFinite();
    if (!finite || !(f.z() >= config_.min_foot_fz_n)) continue;
    out.cop_in_world[i] = pose * cop_in_ankle(f, m, d);
    out.fz_in_world_n[i] = (pose.linear() * f).z();
    if (!(out.fz_in_world_n[i] > 0.0)) continue;  // a foot pushed upward carries no weight
    out.cop_valid[i] = true;
    out.total_fz_n += out.fz_in_world_n[i];
    weighted_sum += out.fz_in_world_n[i] * out.cop_in_world[i];
  }
  if (out.total_fz_n >= config_.min_total_fz_n) {
    out.zmp_in_world = weighted_sum / out.total_fz_n;
    out.valid = true;
  }
  return out;
}

}  // namespace walk_control
