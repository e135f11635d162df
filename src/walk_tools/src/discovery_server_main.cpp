// walk_discovery_server: a Fast DDS discovery server for the two-host setup (docs/deployment.md), in
// place of Fast DDS's own tool: the same participant (SERVER, the default GUID prefix of server ID, so
// that ROS_DISCOVERY_SERVER's list finds it), and in secure mode (WALK_SECURITY_DIR) it authenticates
// as the identity `discovery_server` unless WALK_IDENTITY names another. Runs until SIGINT or SIGTERM,
// then removes the shared-memory files no live process uses (as walk_launch does after a run).
#include <csignal>
#include <cstdio>
#include <string>

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "walk_runtime/command_line.hpp"
#include "walk_runtime/participant.hpp"
#include "walk_runtime/security.hpp"
#include "walk_runtime/shm_hygiene.hpp"

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

volatile std::sig_atomic_t stop_requested = 0;
void request_stop(int /*signal*/) { stop_requested = 1; }

fdds::DomainParticipantQos server_qos(int id, const std::string& address, int port) {
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  qos.name("discovery_server_" + std::to_string(id));
  qos.wire_protocol().builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::SERVER;
  if (!eprosima::fastdds::rtps::get_server_client_default_guidPrefix(id, qos.wire_protocol().prefix)) {
    throw std::runtime_error("no default GUID prefix for server id " + std::to_string(id));
  }
  rtps::Locator_t locator;
  if (!rtps::IPLocator::setIPv4(locator, address))
    throw std::runtime_error("--address: not an IPv4 address: " + address);
  rtps::IPLocator::setPhysicalPort(locator, static_cast<uint16_t>(port));
  qos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(locator);
  if (const auto security = walk::runtime::security_from_env()) walk::runtime::apply_security(*security, qos);
  return qos;
}

}  // namespace

// Failures are reported and returned as exit codes; an exception that still escapes (allocation, the
// standard library) ends the program through std::terminate, with its message.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  int id = 0;
  std::string address = "0.0.0.0";
  int port = 11811;
  CLI::App app("A Fast DDS discovery server for clients with ROS_DISCOVERY_SERVER=ADDRESS:PORT (no multicast).",
               "walk_discovery_server");
  walk::runtime::set_up_command_line(app);
  app.add_option("--id", id, "server ID: its place in ROS_DISCOVERY_SERVER's list")
      ->check(CLI::Range(0, 255))
      ->capture_default_str();
  app.add_option("--address", address, "IPv4 address to listen on")->capture_default_str();
  app.add_option("--port", port, "UDP port to listen on")->check(CLI::Range(1, 65535))->capture_default_str();
  if (const auto code = walk::runtime::parse_command_line(app, argc, argv)) return *code;
  walk::runtime::speak_as("discovery_server", walk::runtime::GivenIdentity::kKeep);
  fdds::DomainParticipantQos qos;
  try {
    qos = server_qos(id, address, port);
  } catch (const std::exception& e) {
    return walk::runtime::command_line_error("walk_discovery_server", e.what());
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* server = factory->create_participant(walk::runtime::domain_id_from_env(), qos);
  if (server == nullptr) {
    std::fprintf(stderr, "walk_discovery_server: cannot create the server participant on %s:%d\n", address.c_str(),
                 port);
    return 1;
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::printf("walk_discovery_server: server %d listening on %s:%d\n", id, address.c_str(), port);
  std::fflush(stdout);
  while (stop_requested == 0) pause();
  factory->delete_participant(server);
  // The server maps every client's shared-memory port, so the clients' launcher could not remove them
  // after its run; the server, usually the last to stop, removes what no other process uses now.
  const auto removed = walk::runtime::remove_stale_shm("/dev/shm", walk::runtime::ShmUsers::kOthers);
  if (!removed.empty()) std::printf("walk_discovery_server: removed %zu stale shared-memory files\n", removed.size());
  return 0;
}
