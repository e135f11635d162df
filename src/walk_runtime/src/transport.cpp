#include "walk_runtime/transport.hpp"

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

namespace walk::runtime {

void apply_transport_from_env(eprosima::fastdds::dds::DomainParticipantQos& qos) {
  const char* value = std::getenv("WALK_TRANSPORT");
  const std::string transport = value == nullptr ? "" : value;
  if (transport.empty() || transport == "default") return;
  if (transport != "udp") {
    throw std::runtime_error("WALK_TRANSPORT: expected default or udp, got \"" + transport + "\"");
  }
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
}

}  // namespace walk::runtime
