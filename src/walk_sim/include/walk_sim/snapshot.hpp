#pragma once
// Offscreen snapshots of the simulation for reports (library walk_sim_render, OSMesa: software
// OpenGL, no X server or GPU needed). Not for the tick path: each call builds a GL context.
#include <array>
#include <string>

#include "walk_sim/simulation.hpp"

namespace walk_sim {

/// MuJoCo free camera: looks at `lookat_m` from `distance_m` away.
struct CameraParams {
  std::array<double, 3> lookat_m{0.0, 0.0, 0.45};
  double distance_m = 2.2;
  double azimuth_deg = 135.0;    ///< about world z, 0 = looking along +x
  double elevation_deg = -15.0;  ///< negative looks down
};

/// Renders the current state to an RGB PNG. width/height at most 1920 x 1080 (the model's
/// offscreen buffer). Throws std::runtime_error naming what failed (context, size, file).
void save_png(const Simulation& sim, const std::string& path, int width, int height,
              const CameraParams& camera = CameraParams{});

/// Writes 8-bit RGB rows (top row first) as a PNG; throws naming the path on I/O failure.
void write_png_rgb(const std::string& path, int width, int height, const unsigned char* rgb);

}  // namespace walk_sim
