#pragma once
// One DDS participant per process, with the topic registry and QoS profiles of the system.
#include <map>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "walk_runtime/qos.hpp"

namespace walk::runtime {

// Domain id from the WALK_DOMAIN_ID environment variable (default 0): tests isolate themselves by it.
int domain_id_from_env();

// Marks the participants of nodes (NodeRuntime) in their user data, so that tools can tell which
// discovered participants will publish a NodeStatus (a recorder's second participant will not).
inline constexpr char kNodeParticipantMark[] = "walk_node";
enum class ParticipantKind { kPlain, kNode };

// What a reader of a control-loop topic gets on matching: the writer's recent history (the default,
// every process of the loop and the recorder), or only samples written from now on (walkctl echo/hz:
// a tool wants the present, not the last 32 ticks).
enum class History { kWithHistory, kFromNow };

class Participant {
 public:
  // `listener` (may be null) hears participant discovery; it must outlive this object.
  Participant(const std::string& name, int domain_id, ParticipantKind kind = ParticipantKind::kPlain,
              eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);
  ~Participant();  // deletes every entity, which also removes this process's shared-memory segments
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // Registers `type` (once per type name) and returns the topic (once per topic name).
  eprosima::fastdds::dds::Topic* topic(const std::string& name, const eprosima::fastdds::dds::TypeSupport& type);
  eprosima::fastdds::dds::DataWriter* create_writer(eprosima::fastdds::dds::Topic* topic, QosProfile profile,
                                                    eprosima::fastdds::dds::DataWriterListener* listener);
  eprosima::fastdds::dds::DataReader* create_reader(eprosima::fastdds::dds::Topic* topic, QosProfile profile,
                                                    eprosima::fastdds::dds::DataReaderListener* listener,
                                                    History history = History::kWithHistory);
  void delete_writer(eprosima::fastdds::dds::DataWriter* writer);
  void delete_reader(eprosima::fastdds::dds::DataReader* reader);
  eprosima::fastdds::dds::DomainParticipant* raw() { return participant_; }
  // For an endpoint DDS refused: in secure mode, " (secure mode: identity X's permissions ...)", else "".
  std::string refused_hint(const char* verb) const;

 private:
  std::string identity_;  // secure mode's identity (walk_runtime/security.hpp), "" otherwise
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

eprosima::fastdds::dds::DataWriterQos writer_qos(QosProfile profile);
eprosima::fastdds::dds::DataReaderQos reader_qos(QosProfile profile, History history = History::kWithHistory);

}  // namespace walk::runtime
