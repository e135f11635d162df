#include "walk_record/node/recording_files.hpp"

#include <filesystem>
#include <set>
#include <sstream>

#include "walk_record/recover.hpp"

namespace walk_record::node {
namespace fs = std::filesystem;

namespace {

constexpr const char* kTmpSuffix = ".mcap.tmp";

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// NAME.mcap, else NAME.recovered-1.mcap, -2, ...: never overwrites a file.
std::string free_name_for(const std::string& tmp_path) {
  std::string final_path = tmp_path.substr(0, tmp_path.size() - 4);  // drop ".tmp"
  if (!fs::exists(final_path)) return final_path;
  const std::string stem = final_path.substr(0, final_path.size() - 5);  // drop ".mcap"
  for (int n = 1;; ++n) {
    std::string candidate = stem + ".recovered-" + std::to_string(n) + ".mcap";
    if (!fs::exists(candidate)) return candidate;
  }
}

// Canonical paths of every file some process holds open: a .tmp that is still being written by a live
// recorder (another one recording into the same folder) must not be "recovered" under its feet.
std::set<std::string> files_open_anywhere() {
  std::set<std::string> open_files;
  std::error_code error;
  for (const auto& process : fs::directory_iterator("/proc", error)) {
    const std::string pid = process.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::error_code fd_error;
    for (const auto& fd : fs::directory_iterator(process.path() / "fd", fd_error)) {
      std::error_code link_error;
      const fs::path target = fs::read_symlink(fd.path(), link_error);
      if (!link_error) open_files.insert(target.string());
    }
  }
  return open_files;
}

}  // namespace

std::string expand_output_path(const std::string& pattern, std::time_t when) {
  const std::string placeholder = "{stamp}";
  const std::size_t at = pattern.find(placeholder);
  if (at == std::string::npos) return pattern;
  std::tm local{};
  localtime_r(&when, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  return pattern.substr(0, at) + stamp + pattern.substr(at + placeholder.size());
}

std::string free_output_path(const std::string& path) {
  const auto taken = [](const std::string& p) { return fs::exists(p) || fs::exists(p + ".tmp"); };
  if (!taken(path)) return path;
  const std::string stem = ends_with(path, ".mcap") ? path.substr(0, path.size() - 5) : path;
  for (int n = 1;; ++n) {
    std::string candidate = stem + "-" + std::to_string(n) + ".mcap";
    if (!taken(candidate)) return candidate;
  }
}

std::vector<LeftoverRecovery> recover_leftovers(const std::string& directory) {
  std::vector<LeftoverRecovery> out;
  std::error_code error;
  if (!fs::is_directory(directory, error)) return out;
  std::vector<std::string> leftovers;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    if (entry.is_regular_file() && ends_with(entry.path().string(), kTmpSuffix))
      leftovers.push_back(entry.path().string());
  }
  const std::set<std::string> open_files = leftovers.empty() ? std::set<std::string>{} : files_open_anywhere();
  for (const std::string& tmp : leftovers) {
    if (open_files.count(fs::weakly_canonical(tmp, error).string()) > 0) continue;  // still being written
    LeftoverRecovery item{tmp, "", ""};
    const std::string target = free_name_for(tmp);
    const auto report = mcap::recover(tmp, target);
    std::ostringstream summary;
    if (report) {
      const auto& r = report.value();
      summary << r.messages_recovered << " messages in " << r.chunks_recovered << " chunks recovered";
      if (r.chunks_dropped > 0) summary << ", " << r.chunks_dropped << " corrupt chunks dropped";
      summary << ", " << r.bytes_discarded << " trailing bytes discarded";
      item.recovered_path = target;
      fs::remove(tmp, error);
    } else {
      summary << report.status().message();
    }
    item.summary = summary.str();
    out.push_back(item);
  }
  return out;
}

}  // namespace walk_record::node
