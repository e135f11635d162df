#include "node_test_support.hpp"

#include <unistd.h>

#include <filesystem>

namespace walk_record::node::test {

std::string temp_dir(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("walk_record_node_test_" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace walk_record::node::test
