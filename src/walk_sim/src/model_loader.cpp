#include "model_loader.hpp"

#include <cstring>
#include <memory>
#include <stdexcept>

namespace walk_sim {

mjModel* compile_mjcf(const std::string& mjcf_text) {
  static constexpr const char* kFileName = "walk_sim_model.xml";
  auto vfs = std::make_unique<mjVFS>();  // large struct: keep it off the stack
  mj_defaultVFS(vfs.get());
  const int size = static_cast<int>(mjcf_text.size());
  if (mj_makeEmptyFileVFS(vfs.get(), kFileName, size) != 0) {
    throw std::runtime_error("MuJoCo VFS: cannot create the model file");
  }
  const int index = mj_findFileVFS(vfs.get(), kFileName);
  std::memcpy(vfs->filedata[index], mjcf_text.data(), mjcf_text.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML(kFileName, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (model == nullptr) throw std::runtime_error(std::string("MuJoCo cannot compile the MJCF: ") + error);
  return model;
}

int require_id(const mjModel* model, mjtObj type, const std::string& name) {
  const int id = mj_name2id(model, type, name.c_str());
  if (id < 0) throw std::runtime_error("MuJoCo model has no object named '" + name + "'");
  return id;
}

}  // namespace walk_sim
