#include "walk_runtime/participant_id.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <mutex>
#include <random>
#include <set>

namespace walk::runtime {
namespace {

constexpr std::uint32_t kPortBase = 7400;
constexpr std::uint32_t kDomainGain = 250;
constexpr std::uint32_t kParticipantGain = 2;
constexpr std::uint32_t kMetatrafficUnicastOffset = 10;
constexpr std::uint32_t kUserUnicastOffset = 11;
// Fast DDS moves a port that cannot be opened up by kParticipantGain, at most 100 times: keep room.
constexpr std::uint32_t kMutationRoom = 100 * kParticipantGain;
constexpr std::uint32_t kHighestUdpPort = 65535;

// Ids below this keep every port of the participant, mutations included, a valid UDP port.
int id_limit(int domain_id) {
  const std::uint32_t first = user_unicast_port(domain_id, 0) + kMutationRoom;
  if (first > kHighestUdpPort) return 0;
  return std::min<int>(kMaxParticipantIds, static_cast<int>((kHighestUdpPort - first) / kParticipantGain) + 1);
}

// The metatraffic unicast port is even, like every domain's multicast port PB + DG * d.
bool on_a_multicast_port(int participant_id) {
  return (kMetatrafficUnicastOffset + kParticipantGain * static_cast<std::uint32_t>(participant_id)) % kDomainGain == 0;
}

}  // namespace

std::uint32_t metatraffic_unicast_port(int domain_id, int participant_id) {
  return kPortBase + kDomainGain * static_cast<std::uint32_t>(domain_id) + kMetatrafficUnicastOffset +
         kParticipantGain * static_cast<std::uint32_t>(participant_id);
}

std::uint32_t user_unicast_port(int domain_id, int participant_id) {
  return metatraffic_unicast_port(domain_id, participant_id) + (kUserUnicastOffset - kMetatrafficUnicastOffset);
}

int choose_participant_id(int domain_id, std::uint32_t start, const std::function<bool(std::uint32_t)>& port_taken) {
  const int limit = id_limit(domain_id);
  for (int i = 0; i < limit; ++i) {
    const int id = static_cast<int>((start + static_cast<std::uint32_t>(i)) % static_cast<std::uint32_t>(limit));
    if (on_a_multicast_port(id)) continue;
    if (!port_taken(metatraffic_unicast_port(domain_id, id)) && !port_taken(user_unicast_port(domain_id, id))) {
      return id;
    }
  }
  return -1;
}

int choose_participant_id(int domain_id, const std::string& shm_dir) {
  // Ports this process has handed out count as taken too: a process with two participants (the
  // recorder) creates the second before the first's segments may exist, and one id twice in a process
  // is refused by Fast DDS.
  static std::mutex mutex;
  static std::set<std::uint32_t> handed_out;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto taken = [&](std::uint32_t port) {
    struct stat info {};
    return handed_out.count(port) > 0 || stat((shm_dir + "/fastrtps_port" + std::to_string(port)).c_str(), &info) == 0;
  };
  const int id = choose_participant_id(domain_id, std::random_device{}(), taken);
  if (id >= 0) handed_out.insert({metatraffic_unicast_port(domain_id, id), user_unicast_port(domain_id, id)});
  return id;
}

}  // namespace walk::runtime
