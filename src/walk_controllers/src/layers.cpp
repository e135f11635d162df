#include "walk_controllers/layers.hpp"

namespace walk_controllers {

const std::vector<LayerKind>& layer_kinds() {
  static const std::vector<LayerKind> kinds{
      {"force_layer", "walk_force_layer", &make_force_layer},
      {"bump_layer", "walk_bump_layer", &make_bump_layer},
      {"ankle_orientation", "walk_ankle_orientation", &make_ankle_orientation},
      {"zmp_admittance", "walk_zmp_admittance", &make_zmp_admittance},
  };
  return kinds;
}

const LayerKind* find_layer(std::string_view name_or_executable) {
  const auto slash = name_or_executable.rfind('/');
  if (slash != std::string_view::npos) name_or_executable.remove_prefix(slash + 1);
  for (const LayerKind& kind : layer_kinds()) {
    if (name_or_executable == kind.name || name_or_executable == kind.executable) return &kind;
  }
  return nullptr;
}

int run_layer(const LayerKind& kind, int argc, char** argv, walk::runtime::LoopStopper* stopper) {
  const auto adapter = kind.make();
  return walk::runtime::run_controller_node(argc, argv, kind.name, *adapter, stopper);
}

}  // namespace walk_controllers
