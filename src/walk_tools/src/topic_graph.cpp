#include "walk_tools/topic_graph.hpp"

#include <sstream>

#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/dds/core/policy/ParameterTypes.hpp>

#include "walk_runtime/participant.hpp"

namespace walk::tools {
namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

template <class T>
std::string text_of(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string property(const rtps::ParticipantProxyData& data, const char* name) {
  for (const auto& p : data.m_properties) {
    if (p.first() == name) return p.second();
  }
  return "";
}

const char* reliability_text(dds::ReliabilityQosPolicyKind kind) {
  return kind == dds::RELIABLE_RELIABILITY_QOS ? "RELIABLE" : "BEST_EFFORT";
}

const char* durability_text(dds::DurabilityQosPolicyKind kind) {
  switch (kind) {
    case dds::VOLATILE_DURABILITY_QOS: return "VOLATILE";
    case dds::TRANSIENT_LOCAL_DURABILITY_QOS: return "TRANSIENT_LOCAL";
    case dds::TRANSIENT_DURABILITY_QOS: return "TRANSIENT";
    case dds::PERSISTENT_DURABILITY_QOS: return "PERSISTENT";
  }
  return "?";
}

// What a writer's or reader's proxy data says about the endpoint itself.
template <class ProxyData>
Endpoint endpoint_of(const ProxyData& data) {
  Endpoint endpoint;
  endpoint.guid_prefix = text_of(data.guid().guidPrefix);
  endpoint.type_name = data.typeName().to_string();
  endpoint.reliability = reliability_text(data.m_qos.m_reliability.kind);
  endpoint.durability = durability_text(data.m_qos.m_durability.kind);
  return endpoint;
}

std::string seconds_text(const eprosima::fastrtps::Duration_t& d) { return text_of(d.to_ns() * 1e-9) + " s"; }

}  // namespace

void TopicGraph::on_participant_discovery(dds::DomainParticipant* participant, rtps::ParticipantDiscoveryInfo&& info) {
  using Info = rtps::ParticipantDiscoveryInfo;
  const std::string prefix = text_of(info.info.m_guid.guidPrefix);
  {
    std::lock_guard<std::mutex> lock(graph_mutex_);
    if (info.status == Info::DISCOVERED_PARTICIPANT || info.status == Info::CHANGED_QOS_PARTICIPANT) {
      participants_[prefix] = {info.info.m_participantName.to_string(),
                               property(info.info, dds::parameter_policy_physical_data_host),
                               property(info.info, dds::parameter_policy_physical_data_process)};
    } else {
      participants_.erase(prefix);
      for (auto it = endpoints_.begin(); it != endpoints_.end();) {
        it = it->second.endpoint.guid_prefix == prefix ? endpoints_.erase(it) : std::next(it);
      }
    }
    ++changes_;
  }
  NodeDirectory::on_participant_discovery(participant, std::move(info));
}

template <class ProxyData>
void TopicGraph::on_endpoint_discovery(const ProxyData& data, bool writer, bool removed) {
  const std::string guid = text_of(data.guid());
  std::lock_guard<std::mutex> lock(graph_mutex_);
  if (removed) {
    endpoints_.erase(guid);
  } else {
    endpoints_[guid] = {data.topicName().to_string(), writer, endpoint_of(data)};
  }
  ++changes_;
}

void TopicGraph::on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) {
  on_endpoint_discovery(info.info, true, info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER);
}

void TopicGraph::on_subscriber_discovery(dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) {
  on_endpoint_discovery(info.info, false, info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER);
}

Endpoint TopicGraph::with_participant(Endpoint endpoint) const {
  const auto found = participants_.find(endpoint.guid_prefix);
  if (found != participants_.end()) {
    endpoint.participant = found->second.name;
    endpoint.host = found->second.host;
    endpoint.process = found->second.process;
  }
  return endpoint;
}

TopicEndpoints TopicGraph::endpoints(const std::string& topic, const std::string& own_prefix) const {
  std::lock_guard<std::mutex> lock(graph_mutex_);
  TopicEndpoints result;
  for (const auto& [guid, announced] : endpoints_) {
    if (announced.topic != topic || announced.endpoint.guid_prefix == own_prefix) continue;
    (announced.writer ? result.writers : result.readers).push_back(with_participant(announced.endpoint));
  }
  return result;
}

std::size_t TopicGraph::changes() const {
  std::lock_guard<std::mutex> lock(graph_mutex_);
  return changes_;
}

std::string qos_text(runtime::QosProfile profile) {
  const dds::DataWriterQos qos = runtime::writer_qos(profile);
  std::ostringstream out;
  out << topics::delivery_name(profile) << ": " << reliability_text(qos.reliability().kind) << ", "
      << durability_text(qos.durability().kind) << ", "
      << (qos.history().kind == dds::KEEP_LAST_HISTORY_QOS ? "KEEP_LAST " : "KEEP_ALL ") << qos.history().depth;
  if (qos.deadline().period != eprosima::fastrtps::c_TimeInfinite) {
    out << ", deadline " << seconds_text(qos.deadline().period);
  }
  if (qos.liveliness().lease_duration != eprosima::fastrtps::c_TimeInfinite) {
    out << ", liveliness " << (qos.liveliness().kind == dds::AUTOMATIC_LIVELINESS_QOS ? "AUTOMATIC " : "MANUAL ")
        << seconds_text(qos.liveliness().lease_duration);
  }
  return out.str();
}

}  // namespace walk::tools
