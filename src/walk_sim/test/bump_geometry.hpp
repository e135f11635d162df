#pragma once
// Independent check of the bump sensors: what an ideal plunger at each sole corner should read, from
// the foot pose and the terrain description alone (ray along the sole's -z against the ground plane
// and the top faces of boxes and wedges). Corner positions from docs/conventions.md, not from the sim.
#include <array>

#include "walk_sim/sensor_sample.hpp"
#include "walk_sim/terrain.hpp"

namespace walk_sim::test {

/// Corners A, B, C, D in the ankle frame, at the sole (docs/conventions.md).
inline constexpr std::array<Vec3, 4> kCornersInAnkle = {
    {{0.165, 0.075, -0.055}, {0.165, -0.075, -0.055}, {-0.085, -0.075, -0.055}, {-0.085, 0.075, -0.055}}};
inline constexpr double kBumpTravel_m = 0.02;

/// Distance from `corner` along `down` (unit) to the first terrain surface: ground plane, box tops,
/// wedge top faces. Negative when the corner is below that surface (at most 1 cm is looked back).
double distance_to_terrain(const Terrain& terrain, const Vec3& corner, const Vec3& down);

/// True when the horizontal position of `point` is within `margin_m` of a wedge's footprint edge:
/// there the simulator's wedge (a tilted box) differs from the ideal ramp (its end face leans out by
/// height * tan(slope), 4.4 mm for 2.5 cm at 10 deg), so a comparison is not meaningful.
bool near_wedge_edge(const Terrain& terrain, const Vec3& point, double margin_m);

/// near_wedge_edge at the corner or where its ray meets the terrain (a tilted ray can reach an edge).
bool ray_near_wedge_edge(const Terrain& terrain, const Vec3& corner, const Vec3& down, double margin_m);

/// Unit ray direction of a foot's plungers: the sole's -z in world.
Vec3 sole_down(const Pose& ankle_in_world);

/// Corner positions of a foot in world.
std::array<Vec3, 4> corners_in_world(const Pose& ankle_in_world);

/// Expected plunger compressions [m] of the four corners of a foot at `ankle_in_world`.
std::array<double, 4> expected_compressions(const Terrain& terrain, const Pose& ankle_in_world);

}  // namespace walk_sim::test
