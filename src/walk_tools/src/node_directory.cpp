#include "walk_tools/node_directory.hpp"

#include <sstream>

#include "walk_runtime/participant.hpp"

namespace walk::tools {
namespace {

using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;

bool is_node(const eprosima::fastrtps::rtps::ParticipantProxyData& data) {
  const auto& bytes = data.m_userData.data_vec();
  return std::string(bytes.begin(), bytes.end()) == runtime::kNodeParticipantMark;
}

std::string guid_text(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

}  // namespace

void NodeDirectory::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*, Info&& info) {
  const std::string guid = guid_text(info.info.m_guid);
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == Info::DISCOVERED_PARTICIPANT && is_node(info.info)) {
    name_by_guid_[guid] = info.info.m_participantName.to_string();
  } else if (info.status == Info::REMOVED_PARTICIPANT || info.status == Info::DROPPED_PARTICIPANT) {
    name_by_guid_.erase(guid);
  }
}

std::set<std::string> NodeDirectory::names() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::set<std::string> names;
  for (const auto& [guid, name] : name_by_guid_) names.insert(name);
  return names;
}

}  // namespace walk::tools
