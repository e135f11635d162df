#pragma once
// The four feedback layers as components: each is a ControllerAdapter (src/layers/*.cpp) that runs as its
// own process (walk_force_layer, ...: src/layer_main.cpp) or, several at once, in walk_layer_container.
#include <memory>
#include <string_view>
#include <vector>

#include "walk_runtime/controller_node.hpp"

namespace walk_controllers {

std::unique_ptr<walk::runtime::ControllerAdapter> make_force_layer();
std::unique_ptr<walk::runtime::ControllerAdapter> make_bump_layer();
std::unique_ptr<walk::runtime::ControllerAdapter> make_ankle_orientation();
std::unique_ptr<walk::runtime::ControllerAdapter> make_zmp_admittance();

struct LayerKind {
  const char* name;        ///< the default node name, e.g. "force_layer"
  const char* executable;  ///< its own process, e.g. "walk_force_layer"
  std::unique_ptr<walk::runtime::ControllerAdapter> (*make)();
};

const std::vector<LayerKind>& layer_kinds();
/// The layer whose name or executable (a path's last part) this is, or nullptr.
const LayerKind* find_layer(std::string_view name_or_executable);
/// Runs one layer as a node until it is stopped (a signal, or `stopper` in a container): `argv` as its own
/// process would take it.
int run_layer(const LayerKind& kind, int argc, char** argv, walk::runtime::LoopStopper* stopper = nullptr);

}  // namespace walk_controllers
