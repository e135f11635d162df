#include "walk_runtime/participant.hpp"

#include <cstdlib>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "walk_runtime/participant_id.hpp"
#include "walk_runtime/security.hpp"
#include "walk_runtime/transport.hpp"

namespace walk::runtime {
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

namespace {

Duration_t seconds(double s) {
  const auto whole = static_cast<int32_t>(s);
  return Duration_t(whole, static_cast<uint32_t>((s - whole) * 1e9));
}

// Shared by both ends of a topic, so that writer and reader QoS of a profile always match.
template <class Qos>
void apply_profile(Qos& qos, QosProfile profile) {
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  // Data sharing off on every profile: with it, control-loop runs stalled now and then after exactly
  // kControlLoopHistoryDepth ticks (every reader stopped receiving; seen with a late-joining
  // recorder), and readers kept failing to open the segments of short-lived tools (walkctl). Our
  // samples are under 1 kB; the shared-memory transport still carries them between processes.
  qos.data_sharing().off();

  switch (profile) {
    case QosProfile::kControlLoop:
      // Deeper than 1 so that a reader which does not gate the loop (the recorder, a probe) still gets
      // every tick: with depth 1 a new sample replaces one not yet taken (measured: 1-10 % lost at
      // 200 Hz in lockstep). Loop processes take every sample at once and use the newest.
      qos.history().depth = kControlLoopHistoryDepth;
      // TRANSIENT_LOCAL: a reader that matches late (a layer, the commander, the recorder at start-up)
      // still gets the writer's last kControlLoopHistoryDepth samples, so tick 0 and the planner's first
      // reference reach everyone whatever the discovery order (docs/timing.md, the lockstep start).
      qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
      qos.deadline().period = seconds(kControlDeadline_s);
      qos.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
      qos.liveliness().lease_duration = seconds(kLivelinessLease_s);
      break;
    case QosProfile::kState:
      qos.history().depth = 1;
      // Keyed by node name: the default limit of 10 instances would silently refuse the eleventh node.
      // (Only here: on the plain control-loop types a larger limit enlarges, and with data sharing
      // exhausted, the shared-memory pool; measured: lockstep stalled after 32 ticks.)
      qos.resource_limits().max_instances = kMaxInstances;
      qos.resource_limits().max_samples_per_instance = 1;
      qos.resource_limits().max_samples = kMaxInstances;
      qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
      qos.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
      qos.liveliness().lease_duration = seconds(kLivelinessLease_s);
      break;
    case QosProfile::kEvent:
      qos.history().depth = 64;
      qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      break;
  }
}

}  // namespace

int domain_id_from_env() {
  const char* text = std::getenv("WALK_DOMAIN_ID");
  if (text == nullptr || *text == '\0') return 0;
  char* end = nullptr;
  const long id = std::strtol(text, &end, 10);
  if (*end != '\0' || id < 0 || id > 232) {
    throw std::runtime_error(std::string("WALK_DOMAIN_ID: expected an integer in [0, 232], got \"") + text + "\"");
  }
  return static_cast<int>(id);
}

dds::DataWriterQos writer_qos(QosProfile profile) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  apply_profile(qos, profile);
  if (profile != QosProfile::kEvent) {
    qos.liveliness().announcement_period = seconds(kLivelinessLease_s / 3.0);
  }
  // The default 3 s heartbeat would leave a lost sample (a latched status, a request to a tool)
  // unrepaired for seconds on a loaded machine; 0.1 s costs a few small packets per writer.
  qos.reliable_writer_qos().times.heartbeatPeriod = seconds(kReliableHeartbeatPeriod_s);
  return qos;
}

dds::DataReaderQos reader_qos(QosProfile profile, History history) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  apply_profile(qos, profile);
  // A reader may ask for less durability than the writer offers: it matches and gets only new samples.
  if (history == History::kFromNow) qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  return qos;
}

Participant::Participant(const std::string& name, int domain_id, ParticipantKind kind,
                         dds::DomainParticipantListener* listener) {
  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  qos.name(name);
  // Announce every 0.5 s (default 3 s: a new walkctl whose first announcements were missed stayed
  // blind for seconds). The lease stays at Fast DDS's 20 s: with 3 s, one full real-time run in CI
  // never started (no endpoint matched in 30 s; cause not proven, the lease was the suspect).
  qos.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod = seconds(kDiscoveryAnnouncement_s);
  // Never a port some peer may still map from a dead process (participant_id.hpp says why).
  qos.wire_protocol().participant_id = choose_participant_id(domain_id);
  apply_transport_from_env(qos);
  if (const auto security = security_from_env()) {
    apply_security(*security, qos);
    identity_ = security->identity;
  }
  if (kind == ParticipantKind::kNode) {
    const std::string mark = kNodeParticipantMark;
    qos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(mark.begin(), mark.end()));
  }
  participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(domain_id, qos, listener,
                                                                                   dds::StatusMask::none());
  if (participant_ == nullptr) throw std::runtime_error(name + ": cannot create the DDS participant");
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw std::runtime_error(name + ": cannot create the DDS publisher/subscriber");
  }
}

// In secure mode the usual reason an endpoint is refused: the identity's permissions.
std::string Participant::refused_hint(const char* verb) const {
  if (identity_.empty()) return "";
  return std::string(" (secure mode: identity ") + identity_ + "'s permissions may not let it " + verb +
         " this topic; config/security/permissions.yaml)";
}

Participant::~Participant() {
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* Participant::topic(const std::string& name, const dds::TypeSupport& type) {
  auto found = topics_.find(name);
  if (found != topics_.end()) return found->second;
  if (participant_->find_type(type.get_type_name()).empty()) type.register_type(participant_);
  dds::Topic* created = participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (created == nullptr) throw std::runtime_error("cannot create topic " + name);
  topics_[name] = created;
  return created;
}

dds::DataWriter* Participant::create_writer(dds::Topic* topic, QosProfile profile, dds::DataWriterListener* listener) {
  dds::DataWriter* writer = publisher_->create_datawriter(topic, writer_qos(profile), listener);
  if (writer == nullptr)
    throw std::runtime_error("cannot create a writer on " + topic->get_name() + refused_hint("write"));
  return writer;
}

dds::DataReader* Participant::create_reader(dds::Topic* topic, QosProfile profile, dds::DataReaderListener* listener,
                                            History history) {
  dds::DataReader* reader = subscriber_->create_datareader(topic, reader_qos(profile, history), listener);
  if (reader == nullptr)
    throw std::runtime_error("cannot create a reader on " + topic->get_name() + refused_hint("read"));
  return reader;
}

void Participant::delete_writer(dds::DataWriter* writer) { publisher_->delete_datawriter(writer); }
void Participant::delete_reader(dds::DataReader* reader) { subscriber_->delete_datareader(reader); }

}  // namespace walk::runtime
