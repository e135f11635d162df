#pragma once
// Terrain description: the ground plus box and wedge obstacles. The controllers plan for z = 0. The
// robot starts on ground at z = 0 (the plan is right there); ground_height_error_m is where the floor
// really is under the later steps: the ground ramps from 0 to the error between x0 and x0 + ramp
// (world x), and every obstacle stands on the ground under its centre.
#include <cstdint>
#include <vector>

#include "walk_config/param_table.hpp"

namespace walk_sim {

/// A flat-topped block standing on the ground.
struct BoxObstacle {
  double centre_x_m = 0.0;
  double centre_y_m = 0.0;
  double size_x_m = 0.1;  ///< full length along its own x (before yaw)
  double size_y_m = 0.1;
  double height_m = 0.02;
  double yaw_rad = 0.0;
  double friction = 1.0;
};

/// Which local axis the incline rises along. Pitched: rises along local +x (a slope about y);
/// rolled: rises along local +y (a slope about x).
enum class WedgeRise { kAlongX, kAlongY };

/// An inclined ramp standing on the ground: its top face rises from 0 at the low edge to height_m
/// at the high edge over the horizontal run length_m. Built as a thin box rotated by the slope and
/// sunk so that the low edge of its top face meets the ground. (x, y) is the centre of the ramp's
/// footprint; the rise direction is the wedge's local +x or +y after yaw.
struct WedgeObstacle {
  double centre_x_m = 0.0;
  double centre_y_m = 0.0;
  double yaw_rad = 0.0;
  double length_m = 0.15;   ///< horizontal run along the rise direction
  double width_m = 0.3;     ///< across the rise direction
  double height_m = 0.025;  ///< height of the high edge above the ground
  WedgeRise rise = WedgeRise::kAlongX;
  double friction = 1.0;

  double slope_rad() const;
};

/// A wedge of the given height and slope (the run follows from them).
WedgeObstacle make_wedge(double centre_x_m, double centre_y_m, double yaw_rad, double width_m, double height_m,
                         double slope_rad, WedgeRise rise, double friction = 1.0);

/// Seeded jitter applied once when the terrain is built. Uniform in [-range, +range].
struct TerrainRandomisation {
  bool enabled = false;
  std::uint32_t seed = 0;
  double position_range_m = 0.0;  ///< on centre x and y
  double height_range_m = 0.0;    ///< on every obstacle height (kept >= 1 mm)
  double slope_range_rad = 0.0;   ///< on wedge slopes (height kept, run recomputed)
};

/// An uneven floor: strips across the path (along world y), each raised by a seeded random height in
/// [0, max_m] above the ground, between from_x_m and to_x_m. Not in the plan: a few mm of real floor.
struct GroundUnevenness {
  double max_m = 0.0;  ///< 0 = flat
  double strip_m = 0.25;
  double from_x_m = 0.2;
  double to_x_m = 3.0;
  double half_width_m = 0.5;
  std::uint32_t seed = 1;

  /// The `ground_unevenness:` section's numbers (src/sim_params.cpp; `seed` is read beside them).
  static const walk::config::ParamTable<GroundUnevenness>& describe();
};

struct Terrain {
  double ground_height_error_m = 0.0;   ///< true ground z beyond the ramp (the plan assumes 0)
  double ground_error_start_x_m = 0.2;  ///< x0: where the ground starts to leave z = 0
  double ground_error_ramp_m = 0.5;     ///< over this run it reaches the error (a gentle slope)
  GroundUnevenness unevenness;
  double ground_friction = 1.0;
  std::vector<BoxObstacle> boxes;
  std::vector<WedgeObstacle> wedges;
  TerrainRandomisation randomisation;

  /// The ground error's three keys, at the top level of config/sim/sim.yaml (src/sim_params.cpp); the
  /// obstacles come from the scenario file.
  static const walk::config::ParamTable<Terrain>& describe();
};

/// True height of the ground (the error's ramp plus the unevenness strip there; no obstacle) at world x.
double ground_z_at(const Terrain& terrain, double x_m);

/// Heights of the unevenness strips, in order from from_x_m (empty when max_m is 0).
std::vector<double> unevenness_heights(const GroundUnevenness& u);

/// The terrain after its randomisation (a copy; the input is unchanged; identity when disabled).
Terrain randomised(const Terrain& terrain);

}  // namespace walk_sim
