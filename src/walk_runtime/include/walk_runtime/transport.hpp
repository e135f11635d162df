#pragma once
// Which transports a participant uses (docs/deployment.md, two hosts), from WALK_TRANSPORT:
//   unset, "" or "default": Fast DDS's builtin shared memory (within the host) and UDPv4;
//   "udp": UDPv4 only, for a process whose peers are on another host, or a second "host" on this
//          machine (shared memory would reach across: both see one /dev/shm).
// Discovery is Fast DDS's own: multicast, or with ROS_DISCOVERY_SERVER=IP:PORT[;IP:PORT] set, a client
// of those discovery servers (`fastdds discovery -i 0 -l IP -p PORT`).
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace walk::runtime {

// Applies WALK_TRANSPORT to `qos`; throws std::runtime_error for any other value.
void apply_transport_from_env(eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace walk::runtime
