#include "bump_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace walk_sim::test {
namespace {

constexpr double kLookBack_m = 0.01;

Vec3 rotate(const QuatWxyz& q, const Vec3& v) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {(1 - 2 * (y * y + z * z)) * v[0] + 2 * (x * y - w * z) * v[1] + 2 * (x * z + w * y) * v[2],
          2 * (x * y + w * z) * v[0] + (1 - 2 * (x * x + z * z)) * v[1] + 2 * (y * z - w * x) * v[2],
          2 * (x * z - w * y) * v[0] + 2 * (y * z + w * x) * v[1] + (1 - 2 * (x * x + y * y)) * v[2]};
}

/// A planar patch z = base + slope * u over |u| <= half_u, |v| <= half_v, where (u, v) are the
/// horizontal coordinates along `u_dir` / `v_dir` from `centre`.
struct Patch {
  double cx, cy;
  double ux, uy, vx, vy;
  double half_u, half_v;
  double base_z, slope;
};

double hit(const Patch& p, const Vec3& c, const Vec3& d) {
  const double u0 = (c[0] - p.cx) * p.ux + (c[1] - p.cy) * p.uy;
  const double du = d[0] * p.ux + d[1] * p.uy;
  // c_z + t d_z = base + slope (u0 + t du)
  const double denominator = d[2] - p.slope * du;
  if (std::abs(denominator) < 1e-12) return std::numeric_limits<double>::infinity();
  const double t = (p.base_z + p.slope * u0 - c[2]) / denominator;
  if (t < -kLookBack_m) return std::numeric_limits<double>::infinity();
  const double u = u0 + t * du;
  const double v = (c[0] + t * d[0] - p.cx) * p.vx + (c[1] + t * d[1] - p.cy) * p.vy;
  if (std::abs(u) > p.half_u || std::abs(v) > p.half_v) return std::numeric_limits<double>::infinity();
  return t;
}

}  // namespace

double distance_to_terrain(const Terrain& terrain, const Vec3& corner, const Vec3& down) {
  const double g = terrain.ground_height_error_m;
  double best = std::numeric_limits<double>::infinity();
  if (down[2] < -1e-12) {
    const double t = (g - corner[2]) / down[2];
    if (t >= -kLookBack_m) best = t;
  }
  for (const BoxObstacle& b : terrain.boxes) {
    const double cy = std::cos(b.yaw_rad), sy = std::sin(b.yaw_rad);
    const Patch top{b.centre_x_m, b.centre_y_m, cy, sy, -sy, cy, b.size_x_m / 2, b.size_y_m / 2, g + b.height_m, 0.0};
    best = std::min(best, hit(top, corner, down));
  }
  for (const WedgeObstacle& w : terrain.wedges) {
    const double cy = std::cos(w.yaw_rad), sy = std::sin(w.yaw_rad);
    // Rise direction: local +x (pitched) or local +y (rolled), after yaw.
    const bool along_x = w.rise == WedgeRise::kAlongX;
    const double ux = along_x ? cy : -sy, uy = along_x ? sy : cy;
    const double vx = along_x ? -sy : cy, vy = along_x ? cy : sy;
    const double slope = w.height_m / w.length_m;
    const Patch top{w.centre_x_m,  w.centre_y_m,       ux,   uy, vx, vy, w.length_m / 2,
                    w.width_m / 2, g + w.height_m / 2, slope};
    best = std::min(best, hit(top, corner, down));
  }
  return best;
}

bool near_wedge_edge(const Terrain& terrain, const Vec3& point, double margin_m) {
  for (const WedgeObstacle& w : terrain.wedges) {
    const double cy = std::cos(w.yaw_rad), sy = std::sin(w.yaw_rad);
    const double dx = point[0] - w.centre_x_m, dy = point[1] - w.centre_y_m;
    const double local_x = dx * cy + dy * sy, local_y = -dx * sy + dy * cy;
    const bool along_x = w.rise == WedgeRise::kAlongX;
    const double half_x = (along_x ? w.length_m : w.width_m) / 2;
    const double half_y = (along_x ? w.width_m : w.length_m) / 2;
    const bool inside_grown = std::abs(local_x) < half_x + margin_m && std::abs(local_y) < half_y + margin_m;
    const bool inside_shrunk = std::abs(local_x) < half_x - margin_m && std::abs(local_y) < half_y - margin_m;
    if (inside_grown && !inside_shrunk) return true;
  }
  return false;
}

bool ray_near_wedge_edge(const Terrain& terrain, const Vec3& corner, const Vec3& down, double margin_m) {
  if (near_wedge_edge(terrain, corner, margin_m)) return true;
  const double d = distance_to_terrain(terrain, corner, down);
  if (!std::isfinite(d)) return false;
  const Vec3 hit_point{corner[0] + d * down[0], corner[1] + d * down[1], corner[2] + d * down[2]};
  return near_wedge_edge(terrain, hit_point, margin_m);
}

Vec3 sole_down(const Pose& ankle_in_world) { return rotate(ankle_in_world.orientation_wxyz, {0.0, 0.0, -1.0}); }

std::array<Vec3, 4> corners_in_world(const Pose& ankle_in_world) {
  std::array<Vec3, 4> out{};
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec3 offset = rotate(ankle_in_world.orientation_wxyz, kCornersInAnkle[i]);
    out[i] = {ankle_in_world.position_m[0] + offset[0], ankle_in_world.position_m[1] + offset[1],
              ankle_in_world.position_m[2] + offset[2]};
  }
  return out;
}

std::array<double, 4> expected_compressions(const Terrain& terrain, const Pose& ankle_in_world) {
  const Vec3 down = rotate(ankle_in_world.orientation_wxyz, {0.0, 0.0, -1.0});
  const std::array<Vec3, 4> corners = corners_in_world(ankle_in_world);
  std::array<double, 4> out{};
  for (std::size_t i = 0; i < 4; ++i) {
    const double d = distance_to_terrain(terrain, corners[i], down);
    out[i] = std::clamp(kBumpTravel_m - d, 0.0, kBumpTravel_m);
  }
  return out;
}

}  // namespace walk_sim::test
