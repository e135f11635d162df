#include "walk_record/node/raw_topic_writer.hpp"

#include <stdexcept>

#include <fastdds/dds/publisher/DataWriter.hpp>

namespace walk_record::node {
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// One writer replays every instance of a keyed topic (all nodes' statuses), and a replay in real
// time may burst: deeper history and more instances than the typed writers need. Neither is part
// of QoS matching.
constexpr int kHistoryDepth = 64;
constexpr int kMaxInstances = 256;
constexpr uint32_t kHeartbeatPeriod_ns = 2000000;

dds::DataWriterQos player_qos(walk::runtime::QosProfile profile) {
  dds::DataWriterQos qos = walk::runtime::writer_qos(profile);
  qos.history().depth = kHistoryDepth;
  qos.resource_limits().max_instances = kMaxInstances;
  qos.resource_limits().max_samples_per_instance = kHistoryDepth;
  qos.resource_limits().max_samples = kHistoryDepth * kMaxInstances;
  // A reader acknowledges only when the writer sends a heartbeat (default every 3 s): --fast waits
  // for an acknowledgement per message, so heartbeat often. Periodic heartbeats run only while
  // something is unacknowledged, so this costs nothing when idle.
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, kHeartbeatPeriod_ns);
  return qos;
}

eprosima::fastrtps::Time_t time_of(std::uint64_t ns) {
  return eprosima::fastrtps::Time_t(static_cast<int32_t>(ns / 1000000000ull),
                                    static_cast<uint32_t>(ns % 1000000000ull));
}

}  // namespace

RawTopicWriter::RawTopicWriter(walk::runtime::Participant& participant, dds::Publisher* publisher,
                               const std::string& topic, const std::string& type_name,
                               walk::runtime::QosProfile profile)
    : publisher_(publisher), topic_(topic) {
  dds::Topic* dds_topic = participant.topic(topic, raw_type_support(type_name));
  writer_ = publisher_->create_datawriter(dds_topic, player_qos(profile), this);
  if (writer_ == nullptr)
    throw std::runtime_error("cannot create a writer on " + topic + participant.refused_hint("write"));
}

RawTopicWriter::~RawTopicWriter() {
  writer_->set_listener(nullptr);
  publisher_->delete_datawriter(writer_);
}

bool RawTopicWriter::write(const std::uint8_t* data, std::size_t size, std::uint64_t publish_time_ns) {
  sample_.bytes.assign(data, data + size);
  return writer_->write_w_timestamp(&sample_, dds::HANDLE_NIL, time_of(publish_time_ns)) == ReturnCode_t::RETCODE_OK;
}

bool RawTopicWriter::wait_for_acks(double timeout_s) {
  const auto whole = static_cast<int32_t>(timeout_s);
  return writer_->wait_for_acknowledgments({whole, static_cast<uint32_t>((timeout_s - whole) * 1e9)}) ==
         ReturnCode_t::RETCODE_OK;
}

void RawTopicWriter::on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& status) {
  matched_ = status.current_count;
}

}  // namespace walk_record::node
