#pragma once

#include "walk_control/bump_sensor_layout.hpp"
#include "walk_control/param_table.hpp"
#include "walk_control/sole_tilt.hpp"

namespace walk_control {

/// One foot's four plunger compressions [m], corners A-D; a corner whose sensor reported a fault is !valid.
struct BumpReading {
  bump_layout::PerCorner<double> compression_m{};
  bump_layout::PerCorner<bool> valid{{true, true, true, true}};
};

/// What the sole's bump sensors say about the ground under it. Angles and heights are in the sole frame.
struct BumpEstimate {
  /// Distance from each corner down to the ground: travel - compression, clamped >= 0 [m].
  bump_layout::PerCorner<double> corner_distance_m{};
  /// Valid reading strictly inside the travel (compression > threshold): only then is the distance known.
  bump_layout::PerCorner<bool> corner_in_travel{};
  /// Valid and finite reading: the corner is free or in travel as it says. An unusable corner (a fault the
  /// monitor excluded) reads the full travel above and tells nothing about the ground.
  bump_layout::PerCorner<bool> corner_usable{};
  int corners_in_travel = 0;

  /// Eq. (4): mean distance over the corners in travel [m]; smallest of them.
  double mean_height_m = 0.0;
  double min_distance_m = 0.0;
  bool height_valid = false;

  /// Rotation of the sole (ankle pitch, then roll, as the joints) that would make it parallel to the
  /// ground plane through the corner points. Ground rising toward the toe -> pitch < 0 (toe up);
  /// ground rising to the left -> roll > 0 (docs/conventions.md).
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
  bool plane_valid = false;
  /// The plane is only a bound (BumpGeometryConfig::edge_bound_above_rad): two corners in travel.
  bool plane_is_bound = false;
};

/// Tuning of BumpGeometry.
struct BumpGeometryConfig {
  /// Corners in the ankle frame: RobotDescription::bump_corner_in_ankle (no default: the URDF's).
  bump_layout::PerCorner<bump_layout::CornerXY> corner_in_ankle{};
  double travel_m = bump_layout::kTravel_m;
  /// A corner counts as in travel when its compression exceeds this [m] (0: strictly > 0, as the brief).
  double in_travel_threshold_m = 0.0;
  int min_corners_for_height = 1;
  int min_corners_for_plane = 3;  ///< 3 or 4
  /// With one side's two corners (left or right) in travel and the other two valid but free, fit the plane
  /// through all four, the free ones at the travel: the least roll the ground under the sole can have (a
  /// step and a slope read alike). Without it a sole coming down on an edge sees no plane until the far
  /// corners arrive, which is at contact. Marked plane_is_bound. (Not for the heel or toe pair: a flat
  /// landing touches heel first, and a pitch bound then turns the toe down.) Only a bound beyond this roll
  /// counts: a swing sole that meets flat ground 1-2 deg off (the stance hip's deflection) lands best on its
  /// edge [rad]. 0 = no bound.
  double edge_bound_above_rad = 0.0;

  /// The rows a layer's config sets (in_travel_threshold_m, min_corners_for_plane, edge_bound_above_rad).
  static const ParamTable<BumpGeometryConfig>& describe();
};

/// Estimator of the sole-to-ground height (paper eq. 4) and sole-ground angles (the quantity behind
/// eqs. 8-9) from one foot's four bump readings. Instead of the paper's proportional forms it fits the
/// plane h(x, y) = h0 + gx*x + gy*y through the corner distances (least squares over 3 or 4 corners, exact
/// for planar ground); the ground in the sole frame is z = -h, its normal is along (gx, gy, 1), and the
/// joint-order rotation Ry(pitch)*Rx(roll) aligning the sole z with it is
///   pitch = atan(gx),   roll = atan2(-gy, sqrt(1 + gx^2)).
class BumpGeometry {
 public:
  using Config = BumpGeometryConfig;

  /// Throws std::invalid_argument naming the bad field (corners that are not the rectangle A-D included).
  explicit BumpGeometry(Config config);

  BumpEstimate estimate(const BumpReading& reading) const;

  /// Eq. (4) for a sole that is not level: each corner in travel gives the height of the ankle's sole
  /// point above the ground as its distance plus what the sole's tilt (from the IMU and the encoders)
  /// lowered that corner by, h = d_i + x_i sin(pitch) - y_i sin(roll) cos(pitch); the mean of those. A
  /// level sole gives mean_height_m. Without it a swing foot tipped toe-down reads its toe, not its sole.
  double level_height_m(const BumpEstimate& estimate, SoleTilt sole) const;

  const Config& config() const { return config_; }

 private:
  /// Through the corners in travel, or through all four (a bound: the free ones at the travel).
  void fit_plane(BumpEstimate& estimate, bool all_corners) const;
  bool edge_pair_in_travel(const BumpReading& reading, const BumpEstimate& estimate) const;

  Config config_;
};

}  // namespace walk_control
