#include "walk_runtime/shm_hygiene.hpp"

#include <dirent.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <set>

namespace walk::runtime {
namespace {

bool is_fastdds_file(const std::string& name) {
  for (const char* prefix : {"fastrtps_", "fast_datasharing_", "sem.fastrtps_"}) {
    if (name.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

std::vector<std::string> list_dir(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* handle = opendir(dir.c_str())) {
    while (const dirent* entry = readdir(handle)) names.emplace_back(entry->d_name);
    closedir(handle);
  }
  return names;
}

// Every path under `shm_dir` that some counted process maps or holds open. Per process the open files are
// read before the mappings: Fast DDS opens a segment, maps it, then closes it, so a segment missed among
// the open files because it was just closed is already among the mappings.
std::set<std::string> paths_in_use(const std::string& shm_dir, ShmUsers users) {
  std::set<std::string> used;
  const std::string own_pid = std::to_string(getpid());
  for (const auto& pid : list_dir("/proc")) {
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (users == ShmUsers::kOthers && pid == own_pid) continue;
    const std::string fd_dir = "/proc/" + pid + "/fd";
    for (const auto& fd : list_dir(fd_dir)) {
      char target[512];
      const ssize_t n = readlink((fd_dir + "/" + fd).c_str(), target, sizeof(target) - 1);
      if (n > 0) used.insert(std::string(target, static_cast<std::size_t>(n)));
    }
    std::ifstream maps("/proc/" + pid + "/maps");
    for (std::string line; std::getline(maps, line);) {
      const auto at = line.find(shm_dir + "/");
      if (at != std::string::npos) used.insert(line.substr(at, line.find(' ', at) - at));
    }
  }
  return used;
}

}  // namespace

std::vector<std::string> fastdds_shm_files(const std::string& shm_dir) {
  std::vector<std::string> out;
  for (const auto& name : list_dir(shm_dir)) {
    if (is_fastdds_file(name)) out.push_back(name);
  }
  return out;
}

std::vector<std::string> remove_stale_shm(const std::string& shm_dir, ShmUsers users) {
  // Only files that existed before the scan of the processes began: one created during the scan (a
  // process starting beside us) may not be among the paths in use yet, and removing it splits its users
  // between two segments of the same name (processes that cannot hear each other).
  const auto listed_before = fastdds_shm_files(shm_dir);
  const auto used = paths_in_use(shm_dir, users);
  std::vector<std::string> removed;
  for (const auto& name : listed_before) {
    const std::string path = shm_dir + "/" + name;
    if (used.count(path) == 0 && std::remove(path.c_str()) == 0) removed.push_back(name);
  }
  return removed;
}

}  // namespace walk::runtime
