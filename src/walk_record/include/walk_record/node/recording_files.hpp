#pragma once
// Where a recording goes, and what becomes of the ones a crash left behind.
#include <ctime>
#include <string>
#include <vector>

namespace walk_record::node {

// Replaces "{stamp}" in `pattern` with the local time as YYYYMMDD-HHMMSS.
std::string expand_output_path(const std::string& pattern, std::time_t when);

// `path` when neither it nor its .tmp exists, else the first free "STEM-N.mcap" (N = 1, 2, ...).
std::string free_output_path(const std::string& path);

struct LeftoverRecovery {
  std::string tmp_path;
  std::string recovered_path;  // empty when recovery failed
  std::string summary;         // what was kept or why it failed
};

// Recovers every "*.mcap.tmp" in `directory` (a recording whose process was killed) into the name
// without ".tmp", or "NAME.recovered-N.mcap" when that exists. A recovered .tmp is removed; one that
// cannot be recovered (not MCAP at all) is left for a human to look at.
std::vector<LeftoverRecovery> recover_leftovers(const std::string& directory);

}  // namespace walk_record::node
