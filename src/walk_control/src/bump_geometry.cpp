#include "walk_control/bump_geometry.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace walk_control {

using bump_layout::kCornerCount;

const ParamTable<BumpGeometryConfig>& BumpGeometryConfig::describe() {
  using C = BumpGeometryConfig;
  static const ParamTable<C> table{
      {"in_travel_threshold_m", "m", &C::in_travel_threshold_m, 0.0, 0.01, false,
       "a corner is in travel when its compression exceeds this (0: any compression)"},
      {"min_corners_for_plane", "1", &C::min_corners_for_plane, 3, 4, false,
       "corners in travel a sole-ground plane needs (3 or 4)"},
      {"edge_bound_above_rad", "rad", &C::edge_bound_above_rad, 0.0, 0.5, false,
       "one side's pair in travel, the other free: the plane through all four bounds the roll beyond this (0: off)"},
  };
  return table;
}

namespace {

/// A front-left, B front-right, C rear-right, D rear-left, edges along the ankle axes.
bool is_corner_rectangle(const bump_layout::PerCorner<bump_layout::CornerXY>& c) {
  return c[0].x_m == c[1].x_m && c[2].x_m == c[3].x_m && c[0].y_m == c[3].y_m && c[1].y_m == c[2].y_m &&
         c[0].x_m > c[2].x_m && c[0].y_m > c[1].y_m;
}

}  // namespace

BumpGeometry::BumpGeometry(Config config) : config_(config) {
  if (!is_corner_rectangle(config.corner_in_ankle)) {
    throw std::invalid_argument(
        "bump geometry: corner_in_ankle must be the rectangle A front-left, B front-right, C rear-right, "
        "D rear-left (set it from the robot description)");
  }
  if (!(std::isfinite(config.travel_m) && config.travel_m > 0.0 && config.travel_m < 0.1)) {
    throw std::invalid_argument("bump geometry: travel_m must be in (0, 0.1) m, got " +
                                std::to_string(config.travel_m));
  }
  if (!(std::isfinite(config.in_travel_threshold_m) && config.in_travel_threshold_m >= 0.0 &&
        config.in_travel_threshold_m < config.travel_m)) {
    throw std::invalid_argument("bump geometry: in_travel_threshold_m must be in [0, travel_m), got " +
                                std::to_string(config.in_travel_threshold_m));
  }
  if (config.min_corners_for_height < 1 || config.min_corners_for_height > 4) {
    throw std::invalid_argument("bump geometry: min_corners_for_height must be 1..4, got " +
                                std::to_string(config.min_corners_for_height));
  }
  if (!(std::isfinite(config.edge_bound_above_rad) && config.edge_bound_above_rad >= 0.0 &&
        config.edge_bound_above_rad <= 0.5)) {
    throw std::invalid_argument("bump geometry: edge_bound_above_rad must be in [0, 0.5] rad, got " +
                                std::to_string(config.edge_bound_above_rad));
  }
  if (config.min_corners_for_plane < 3 || config.min_corners_for_plane > 4) {
    throw std::invalid_argument("bump geometry: min_corners_for_plane must be 3 or 4 (a plane needs 3 points), got " +
                                std::to_string(config.min_corners_for_plane));
  }
}

BumpEstimate BumpGeometry::estimate(const BumpReading& reading) const {
  BumpEstimate out;
  double sum_m = 0.0;
  double min_m = config_.travel_m;
  for (std::size_t i = 0; i < kCornerCount; ++i) {
    const double compression = reading.compression_m[i];
    const bool usable = reading.valid[i] && std::isfinite(compression);
    const double distance = usable ? std::max(0.0, config_.travel_m - compression) : config_.travel_m;
    out.corner_distance_m[i] = distance;
    out.corner_usable[i] = usable;
    out.corner_in_travel[i] = usable && compression > config_.in_travel_threshold_m;
    if (out.corner_in_travel[i]) {
      ++out.corners_in_travel;
      sum_m += distance;
      min_m = std::min(min_m, distance);
    }
  }
  if (out.corners_in_travel >= config_.min_corners_for_height) {
    out.height_valid = true;
    out.mean_height_m = sum_m / out.corners_in_travel;
    out.min_distance_m = min_m;
  }
  if (out.corners_in_travel >= config_.min_corners_for_plane) {
    fit_plane(out, false);
  } else if (config_.edge_bound_above_rad > 0.0 && edge_pair_in_travel(reading, out)) {
    fit_plane(out, true);
    out.plane_valid = out.plane_valid && std::abs(out.roll_rad) > config_.edge_bound_above_rad;
    out.plane_is_bound = out.plane_valid;
  }
  return out;
}

bool BumpGeometry::edge_pair_in_travel(const BumpReading& reading, const BumpEstimate& estimate) const {
  if (estimate.corners_in_travel != 2) return false;
  std::array<std::size_t, 2> pair{};
  std::size_t n = 0;
  for (std::size_t i = 0; i < kCornerCount; ++i) {
    if (estimate.corner_in_travel[i]) {
      pair[n++] = i;
    } else if (!reading.valid[i] || !std::isfinite(reading.compression_m[i])) {
      return false;  // a corner that says nothing is not a free one
    }
  }
  const auto& a = config_.corner_in_ankle[pair[0]];
  const auto& b = config_.corner_in_ankle[pair[1]];
  constexpr double kSame_m = 1e-6;  // the left or the right pair (same y): a roll bound
  return std::abs(a.y_m - b.y_m) < kSame_m;
}

double BumpGeometry::level_height_m(const BumpEstimate& estimate, SoleTilt sole) const {
  if (!estimate.height_valid) return estimate.mean_height_m;
  double sum_m = 0.0;
  for (std::size_t i = 0; i < kCornerCount; ++i) {
    if (!estimate.corner_in_travel[i]) continue;
    const auto& corner = config_.corner_in_ankle[i];
    sum_m += estimate.corner_distance_m[i] + corner.x_m * std::sin(sole.pitch_rad) -
             corner.y_m * std::sin(sole.roll_rad) * std::cos(sole.pitch_rad);
  }
  return sum_m / estimate.corners_in_travel;
}

void BumpGeometry::fit_plane(BumpEstimate& estimate, bool all_corners) const {
  // Least squares on h_i = h0 + gx*x_i + gy*y_i through the corners in travel, or all four for a bound
  // (normal equations, 3x3).
  // Any three corners of the rectangle are non-collinear, so the system is well conditioned.
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < kCornerCount; ++i) {
    if (!all_corners && !estimate.corner_in_travel[i]) continue;
    const Eigen::Vector3d row(1.0, config_.corner_in_ankle[i].x_m, config_.corner_in_ankle[i].y_m);
    normal += row * row.transpose();
    rhs += row * estimate.corner_distance_m[i];
  }
  const Eigen::Vector3d coefficients = normal.ldlt().solve(rhs);
  const double gx = coefficients.y();
  const double gy = coefficients.z();
  if (!std::isfinite(gx) || !std::isfinite(gy)) return;
  estimate.pitch_rad = std::atan(gx);
  estimate.roll_rad = std::atan2(-gy, std::sqrt(1.0 + gx * gx));
  estimate.plane_valid = true;
}

}  // namespace walk_control
