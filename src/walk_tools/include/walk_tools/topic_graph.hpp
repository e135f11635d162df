#pragma once
// The writers and readers of each topic as DDS discovery sees them (walkctl topic info): every
// participant's name, host and process, and every endpoint's topic, type and offered QoS, kept up to
// date by Fast DDS's discovery callbacks. Also a NodeDirectory, so one listener serves a ToolClient.
#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "walk_runtime/qos.hpp"
#include "walk_tools/node_directory.hpp"

namespace walk::tools {

struct Endpoint {
  std::string participant;  // the participant's name: the node name, walkctl_<pid>, ...
  std::string guid_prefix;  // the participant's GUID prefix
  std::string host;         // Fast DDS's physical data, "" when the participant did not send it
  std::string process;      // process id
  std::string type_name;
  std::string reliability;  // as announced: RELIABLE or BEST_EFFORT
  std::string durability;   // VOLATILE, TRANSIENT_LOCAL, ...
};

struct TopicEndpoints {
  std::vector<Endpoint> writers;
  std::vector<Endpoint> readers;
};

class TopicGraph : public NodeDirectory {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;

  // The endpoints on `topic`, leaving out those of the participant with GUID prefix `own_prefix`.
  TopicEndpoints endpoints(const std::string& topic, const std::string& own_prefix) const;
  // Counts every change of the graph, so that a caller can wait until discovery has settled.
  std::size_t changes() const;

 private:
  struct ParticipantInfo {
    std::string name, host, process;
  };
  struct Announced {
    std::string topic;
    bool writer = false;
    Endpoint endpoint;
  };
  Endpoint with_participant(Endpoint endpoint) const;  // with mutex_ held
  // A writer (`writer`) or reader announced with `data`, or its removal (`removed`).
  template <class ProxyData>
  void on_endpoint_discovery(const ProxyData& data, bool writer, bool removed);

  mutable std::mutex graph_mutex_;
  std::map<std::string, ParticipantInfo> participants_;  // by GUID prefix
  std::map<std::string, Announced> endpoints_;           // by endpoint GUID
  std::size_t changes_ = 0;
};

// A profile's QoS in words, read from the QoS the system's writers are created with:
// "control loop: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 32, deadline 1 s, liveliness AUTOMATIC 0.5 s".
std::string qos_text(runtime::QosProfile profile);

}  // namespace walk::tools
