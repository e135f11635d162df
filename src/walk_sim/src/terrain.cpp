#include "walk_sim/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace walk_sim {

double WedgeObstacle::slope_rad() const { return std::atan2(height_m, length_m); }

WedgeObstacle make_wedge(double centre_x_m, double centre_y_m, double yaw_rad, double width_m, double height_m,
                         double slope_rad, WedgeRise rise, double friction) {
  const double length_m = height_m / std::tan(slope_rad);
  return WedgeObstacle{centre_x_m, centre_y_m, yaw_rad, length_m, width_m, height_m, rise, friction};
}

double ground_z_at(const Terrain& terrain, double x_m) {
  const double e = terrain.ground_height_error_m;
  const double x0 = terrain.ground_error_start_x_m;
  const double run = std::max(terrain.ground_error_ramp_m, 1e-6);
  const double ramp = e * std::clamp((x_m - x0) / run, 0.0, 1.0);
  const GroundUnevenness& u = terrain.unevenness;
  const std::vector<double> strips = unevenness_heights(u);
  const double k = std::floor((x_m - u.from_x_m) / u.strip_m);
  const bool on_strip = !strips.empty() && k >= 0.0 && k < static_cast<double>(strips.size());
  return ramp + (on_strip ? strips[static_cast<std::size_t>(k)] : 0.0);
}

std::vector<double> unevenness_heights(const GroundUnevenness& u) {
  std::vector<double> heights;
  if (!(u.max_m > 0.0) || !(u.strip_m > 0.0) || u.to_x_m <= u.from_x_m) return heights;
  std::mt19937 rng(u.seed);
  std::uniform_real_distribution<double> height(0.0, u.max_m);
  const auto strips = static_cast<std::size_t>(std::ceil((u.to_x_m - u.from_x_m) / u.strip_m));
  for (std::size_t k = 0; k < strips; ++k) heights.push_back(height(rng));
  return heights;
}

namespace {
constexpr double kMinHeightM = 0.001;
constexpr double kMinSlopeRad = 0.001;
constexpr double kMaxSlopeRad = 1.2;
}  // namespace

Terrain randomised(const Terrain& terrain) {
  Terrain out = terrain;
  const TerrainRandomisation& r = terrain.randomisation;
  if (!r.enabled) return out;
  std::mt19937 rng(r.seed);
  auto jitter = [&rng](double range) {
    if (range <= 0.0) return 0.0;
    return std::uniform_real_distribution<double>(-range, range)(rng);
  };
  for (BoxObstacle& box : out.boxes) {
    box.centre_x_m += jitter(r.position_range_m);
    box.centre_y_m += jitter(r.position_range_m);
    box.height_m = std::max(kMinHeightM, box.height_m + jitter(r.height_range_m));
  }
  for (WedgeObstacle& wedge : out.wedges) {
    wedge.centre_x_m += jitter(r.position_range_m);
    wedge.centre_y_m += jitter(r.position_range_m);
    const double slope = std::clamp(wedge.slope_rad() + jitter(r.slope_range_rad), kMinSlopeRad, kMaxSlopeRad);
    wedge.height_m = std::max(kMinHeightM, wedge.height_m + jitter(r.height_range_m));
    wedge.length_m = wedge.height_m / std::tan(slope);
  }
  return out;
}

}  // namespace walk_sim
