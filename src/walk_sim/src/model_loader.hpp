#pragma once
#include <mujoco/mujoco.h>

#include <string>

namespace walk_sim {

/// Compiles MJCF text through MuJoCo's virtual file system (no temp file); throws
/// std::runtime_error with MuJoCo's message on failure.
mjModel* compile_mjcf(const std::string& mjcf_text);

/// Id of a named MuJoCo object; throws naming the object when absent.
int require_id(const mjModel* model, mjtObj type, const std::string& name);

}  // namespace walk_sim
