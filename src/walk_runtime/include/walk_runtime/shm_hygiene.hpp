#pragma once
// Fast DDS leaves its shared-memory files in /dev/shm when a process is killed, and `fastdds shm clean`
// does not remove the data-sharing ones. The launcher calls this before starting and after stopping a
// run: every Fast DDS file that no live process has mapped or open is stale and is removed.
#include <string>
#include <vector>

namespace walk::runtime {

// Names (not paths) of the Fast DDS files in `shm_dir`.
std::vector<std::string> fastdds_shm_files(const std::string& shm_dir = "/dev/shm");
// Which processes' mappings and open files keep a file alive.
enum class ShmUsers {
  kAll,     // before a run, or while participants live in this process
  kOthers,  // after this process deleted its participants: Fast DDS keeps peers' segments mapped in a
            // process-wide cache (a killed peer's segment would outlive the run), so ours do not count
};
// Removes the Fast DDS files in `shm_dir` that no counted process uses; returns the names removed.
std::vector<std::string> remove_stale_shm(const std::string& shm_dir = "/dev/shm", ShmUsers users = ShmUsers::kAll);

}  // namespace walk::runtime
