#pragma once
// The one robot description every process loads (the URDF: joints, masses, sole, bump corners), named in its
// config by `urdf` (the recorder's `robot_description`, which it attaches to each recording); this file is
// where its default is written, once.
#include <string>

#include "walk_config/config_reader.hpp"

namespace walk::config {

inline constexpr const char* kDefaultRobotDescriptionPath = "config/robot/surena_v.urdf";

/// The URDF the config names under `key`, or the default.
inline std::string robot_description_path(const ConfigReader& cfg, const std::string& key = "urdf") {
  return cfg.text_or(key, kDefaultRobotDescriptionPath);
}

}  // namespace walk::config
