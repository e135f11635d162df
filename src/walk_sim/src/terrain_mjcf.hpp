#pragma once
#include <sstream>

#include "walk_sim/sim_config.hpp"
#include "walk_sim/terrain.hpp"

namespace walk_sim {

/// Contact classes of the model: terrain (contype 1, conaffinity 2) touches robot collision geoms
/// (contype 2, conaffinity 1); terrain never collides with terrain, feet never with each other.
inline constexpr int kTerrainContype = 1;
inline constexpr int kTerrainConaffinity = 2;
inline constexpr int kRobotContype = 2;
inline constexpr int kRobotConaffinity = 1;
/// Geom group of terrain geoms (ground-truth height rays look at this group only).
inline constexpr int kTerrainGeomGroup = 0;
inline constexpr int kRobotGeomGroup = 1;

/// Writes the ground plane and obstacles as worldbody geoms.
void write_terrain_geoms(std::ostringstream& out, const Terrain& terrain, const ContactParams& contact);

}  // namespace walk_sim
