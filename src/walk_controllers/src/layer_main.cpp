// walk_force_layer, walk_bump_layer, walk_ankle_orientation, walk_zmp_admittance: one feedback layer as its
// own process (WALK_LAYER, set per executable in CMakeLists.txt). The layers are in src/layers/.
#include "walk_controllers/layers.hpp"

int main(int argc, char** argv) {
  return walk_controllers::run_layer(*walk_controllers::find_layer(WALK_LAYER), argc, argv);
}
