#pragma once
// A DataReader on one topic with the raw type support: every valid sample's bytes go into the record
// queue with its receive time (log time) and source timestamp (publish time). Runs on DDS listener
// threads and does nothing else, so the file writer never slows DDS down.
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include "walk_interfaces/topics.hpp"
#include "walk_record/node/raw_type.hpp"
#include "walk_record/node/record_queue.hpp"
#include "walk_runtime/participant.hpp"

namespace walk_record::node {

// The tick of a per-tick message from its serialized bytes: every control-loop type starts with a
// TickStamp, whose uint64 tick follows the 4-byte encapsulation header (little-endian CDR only).
// Returns false for anything else.
bool stamp_tick(const std::uint8_t* payload, std::size_t size, std::uint64_t& tick);

class RawTopicReader : public eprosima::fastdds::dds::DataReaderListener {
 public:
  // Called on the DDS thread with the stamp tick of every sample received (for the progress report).
  using OnTick = std::function<void(std::uint64_t)>;
  // Reads `topic` with the QoS profile its writers use (the topic table's delivery) and a deeper reader history,
  // so that a burst is never overwritten before the listener took it.
  RawTopicReader(walk::runtime::Participant& participant, eprosima::fastdds::dds::Subscriber* subscriber,
                 const walk::topics::TopicInfo& topic, std::uint16_t channel_id, RecordQueue& queue,
                 const std::atomic<bool>& recording, OnTick on_tick = {});
  ~RawTopicReader() override;
  RawTopicReader(const RawTopicReader&) = delete;
  RawTopicReader& operator=(const RawTopicReader&) = delete;

  const std::string& topic() const { return topic_; }
  std::uint64_t recorded() const { return recorded_.load(); }
  // Refused by the full queue.
  std::uint64_t dropped() const { return dropped_.load(); }
  // Reported lost by DDS (a reliable writer's history overwrote a sample before we received it).
  std::uint64_t lost() const { return lost_.load(); }
  int matched_writers() const { return matched_.load(); }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void on_sample_lost(eprosima::fastdds::dds::DataReader* reader,
                      const eprosima::fastdds::dds::SampleLostStatus& status) override;
  void on_subscription_matched(eprosima::fastdds::dds::DataReader* reader,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override;

 private:
  eprosima::fastdds::dds::Subscriber* subscriber_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::string topic_;
  std::uint16_t channel_id_;
  RecordQueue& queue_;
  const std::atomic<bool>& recording_;
  OnTick on_tick_;
  std::mutex take_mutex_;
  RawSample sample_;            // reused: its buffer keeps its capacity
  std::uint32_t sequence_ = 0;  // MCAP sequence: per channel, counts what was queued
  std::atomic<std::uint64_t> recorded_{0};
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> lost_{0};
  std::atomic<int> matched_{0};
};

}  // namespace walk_record::node
