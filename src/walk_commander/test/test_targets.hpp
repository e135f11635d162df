#pragma once
// A standing target for the commander tests: feet 0.195 m apart, CoM above their midpoint.
#include "walk_commander/gait_target.hpp"

inline walk_commander::GaitTarget standing_target(double com_height_m = 0.61) {
  walk_commander::GaitTarget t;
  t.com_in_world = {0.0, 0.0, com_height_m};
  t.ankle[0].position_in_world = {0.0, -0.0975, 0.055};
  t.ankle[1].position_in_world = {0.0, 0.0975, 0.055};
  return t;
}
