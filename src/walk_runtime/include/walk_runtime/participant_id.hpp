#pragma once
// Which RTPS participant id (hence which shared-memory ports) a new process takes.
//
// Why not Fast DDS's automatic choice: every process starts at id 0 and moves up past ports whose
// exclusive lock is held, so a new process takes over the port of any process that died. Fast DDS 2.9
// then resets that port's segment, but a live peer that still maps the old segment keeps writing into
// it whenever nothing marked it broken (its watchdog only catches a listener that died *waiting*; one
// killed while processing a message is never noticed). The new process is deaf to that peer for its
// whole life: the restarted recorder that recorded nothing, the walkctl that saw no node for 40 s.
// A port whose segment file still exists may be mapped by such a peer, so a new process takes only ids
// whose ports have no segment file, starting at a random id so that processes starting together rarely
// race for the same one (the loser is moved on by Fast DDS's own mutation).
#include <cstdint>
#include <functional>
#include <string>

namespace walk::runtime {

// Fast DDS's default RTPS port mapping (DDS-RTPS 9.6.1.1: PB 7400, DG 250, PG 2, d1 10, d3 11).
std::uint32_t metatraffic_unicast_port(int domain_id, int participant_id);
std::uint32_t user_unicast_port(int domain_id, int participant_id);

// A participant id in [0, kMaxParticipantIds) whose two unicast ports are not taken, scanning up from
// `start` (wrapping); ids whose metatraffic port equals a domain's discovery multicast port are skipped.
// Returns -1 (let Fast DDS choose) when the domain's port range leaves no room or every id is taken.
inline constexpr int kMaxParticipantIds = 1000;
int choose_participant_id(int domain_id, std::uint32_t start,
                          const std::function<bool(std::uint32_t port)>& port_taken);

// The same for this machine: a port is taken while its segment file exists in `shm_dir`, or once this
// process has handed it out (thread-safe).
int choose_participant_id(int domain_id, const std::string& shm_dir = "/dev/shm");

}  // namespace walk::runtime
