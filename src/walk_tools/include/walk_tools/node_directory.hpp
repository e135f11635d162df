#pragma once
// Which nodes exist, from DDS participant discovery (the first thing a new participant learns),
// so that a tool can wait until it holds the status of every one of them instead of guessing how
// long discovery takes on a loaded machine.
#include <map>
#include <mutex>
#include <set>
#include <string>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

namespace walk::tools {

class NodeDirectory : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  // Names of the node participants currently discovered.
  std::set<std::string> names() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::string> name_by_guid_;
};

}  // namespace walk::tools
