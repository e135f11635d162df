#include "walk_record/node/raw_topic_reader.hpp"

#include <stdexcept>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "walk_record/node/topic_selection.hpp"
#include "walk_runtime/wall_clock.hpp"

namespace walk_record::node {
namespace dds = eprosima::fastdds::dds;

namespace {

// Reader history per instance and instance limit. The DDS default of 10 instances would refuse the
// status of the 11th node; history depth is not part of QoS matching, so deepening it is safe.
constexpr int kHistoryDepth = 64;
constexpr int kMaxInstances = 256;

std::uint64_t to_ns(const eprosima::fastrtps::rtps::Time_t& t) {
  return t.seconds() < 0 ? 0 : static_cast<std::uint64_t>(t.to_ns());
}

dds::DataReaderQos recorder_qos(const walk::topics::TopicInfo& topic) {
  dds::DataReaderQos qos = walk::runtime::reader_qos(topic.delivery);
  qos.history().depth = kHistoryDepth;
  qos.resource_limits().max_instances = kMaxInstances;
  qos.resource_limits().max_samples_per_instance = kHistoryDepth;
  qos.resource_limits().max_samples = kHistoryDepth * kMaxInstances;  // allocated as needed
  // The profile's deadline and liveliness lease are there for consumers that act on the data. The
  // recorder only stores it, and each of them restarts a timer per sample (a thread wake-up: about
  // a third of the recorder's CPU at 1 kHz, measured). Asking for none is compatible with every
  // writer of the profile: a reader may request less than a writer offers.
  // Keyed types (Correction, NodeStatus): the writers then send each sample's key hash inline, so DDS
  // need not find its instance by RawPubSubType::getKey (a deserialization and an MD5 per sample, 3 %
  // of the recorder's perf samples at 1 kHz). Not part of QoS matching.
  qos.expects_inline_qos(make_generated_type(topic.type_name)->m_isGetKeyDefined);
  qos.deadline().period = eprosima::fastrtps::c_TimeInfinite;
  qos.liveliness().lease_duration = eprosima::fastrtps::c_TimeInfinite;
  return qos;
}

}  // namespace

bool stamp_tick(const std::uint8_t* payload, std::size_t size, std::uint64_t& tick) {
  constexpr std::size_t kHeader = 4;
  if (size < kHeader + sizeof(std::uint64_t) || payload[0] != 0x00 || payload[1] != 0x01) return false;  // CDR_LE
  tick = 0;
  for (std::size_t i = 0; i < sizeof(std::uint64_t); ++i) tick |= std::uint64_t{payload[kHeader + i]} << (8 * i);
  return true;
}

RawTopicReader::RawTopicReader(walk::runtime::Participant& participant, dds::Subscriber* subscriber,
                               const walk::topics::TopicInfo& topic, std::uint16_t channel_id, RecordQueue& queue,
                               const std::atomic<bool>& recording, OnTick on_tick)
    : subscriber_(subscriber),
      topic_(topic.topic),
      channel_id_(channel_id),
      queue_(queue),
      recording_(recording),
      on_tick_(std::move(on_tick)) {
  dds::Topic* dds_topic = participant.topic(topic_, raw_type_support(topic.type_name));
  reader_ = subscriber_->create_datareader(dds_topic, recorder_qos(topic), this);
  if (reader_ == nullptr)
    throw std::runtime_error("cannot create a reader on " + topic_ + participant.refused_hint("read"));
}

RawTopicReader::~RawTopicReader() {
  reader_->set_listener(nullptr);
  subscriber_->delete_datareader(reader_);
}

void RawTopicReader::on_data_available(dds::DataReader* reader) {
  // Two transports' receive threads may deliver to the same reader: sample_ and sequence_ are shared.
  std::lock_guard<std::mutex> lock(take_mutex_);
  dds::SampleInfo info;
  while (reader->take_next_sample(&sample_, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    std::uint64_t tick = 0;
    if (on_tick_ && stamp_tick(sample_.bytes.data(), sample_.bytes.size(), tick)) on_tick_(tick);
    if (!recording_.load(std::memory_order_relaxed)) continue;
    QueuedMessage header;
    header.channel_id = channel_id_;
    header.sequence = sequence_;
    const std::uint64_t received_ns = to_ns(info.reception_timestamp);
    header.log_time_ns = received_ns > 0 ? received_ns : walk::runtime::wall_time_ns();
    const std::uint64_t source_ns = to_ns(info.source_timestamp);
    header.publish_time_ns = source_ns > 0 ? source_ns : header.log_time_ns;
    if (queue_.push(header, sample_.bytes.data(), sample_.bytes.size())) {
      ++sequence_;
      recorded_.fetch_add(1, std::memory_order_relaxed);
    } else {
      dropped_.fetch_add(1, std::memory_order_relaxed);
    }
  }
}

void RawTopicReader::on_sample_lost(dds::DataReader*, const dds::SampleLostStatus& status) {
  lost_.fetch_add(static_cast<std::uint64_t>(status.total_count_change), std::memory_order_relaxed);
}

void RawTopicReader::on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& status) {
  matched_ = status.current_count;
}

}  // namespace walk_record::node
