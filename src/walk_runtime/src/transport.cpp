#include "walk_runtime/transport.hpp"

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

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

void deliver_in_process_through_transport() {
  eprosima::fastdds::dds::DomainParticipantFactory::get_instance();  // loads the XML profiles first
  eprosima::fastrtps::LibrarySettingsAttributes settings;
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
}

}  // namespace walk::runtime
