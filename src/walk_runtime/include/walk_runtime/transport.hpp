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

// Several nodes in one process (walk_layer_container) talk through the transport, as separate processes
// do, not through Fast DDS 2.9's intra-process delivery: with it a layer's reliable readers and writers
// deadlock against each other's (measured: all four layers stopped at tick 1329 of the flat walk and
// ignored SIGINT; with this, the walk is bit-identical to separate processes). Call before any participant.
void deliver_in_process_through_transport();

}  // namespace walk::runtime
