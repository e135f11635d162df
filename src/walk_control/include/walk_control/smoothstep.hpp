#pragma once
// The cubic blend 3 s^2 - 2 s^3 of s clamped to [0, 1]: zero slope at both ends, for ramps that must not
// step a target's velocity (the swing foot's corrections ramp in with it).
#include <algorithm>

namespace walk_control {

inline double smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

}  // namespace walk_control
