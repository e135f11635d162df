#pragma once
// Typed writer and reader over one topic, on the participant's QoS profiles. A Reader hands every
// valid sample to a callback on the DDS listener thread: callbacks copy into an Inbox and wake the node
// (NodeRuntime::wake), so one thread at a time runs the node's logic (logic_runner.hpp). A control-loop reader may hear
// one writer per instance only (Writers::kOnePerInstance, writer_binding.hpp): samples from any other writer are
// dropped and counted before they reach the callback.
#include <atomic>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "walk_interfaces/topics.hpp"
#include "walk_runtime/participant.hpp"
#include "walk_runtime/poll.hpp"
#include "walk_runtime/writer_binding.hpp"
#include "walk_runtime/writer_presence.hpp"

namespace walk::runtime {

enum class Writers { kAny, kOnePerInstance };

inline EndpointKey endpoint_key(const eprosima::fastdds::dds::InstanceHandle_t& handle) {
  EndpointKey key{};
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = handle.value[i];
  return key;
}

template <class T>
eprosima::fastdds::dds::TypeSupport type_support() {
  return eprosima::fastdds::dds::TypeSupport(new typename walk::msg::TypeSupportOf<T>::type());
}

template <class T>
class Writer : public eprosima::fastdds::dds::DataWriterListener {
 public:
  // A row of the topic table (walk_interfaces/topics.hpp): its name, and its delivery as the QoS.
  Writer(Participant& participant, const topics::Topic<T>& topic) : Writer(participant, topic.name, topic.delivery) {}
  // By name, for topics outside the table (tests).
  Writer(Participant& participant, const std::string& topic, QosProfile profile) : participant_(participant) {
    writer_ = participant.create_writer(participant.topic(topic, type_support<T>()), profile, this);
  }
  ~Writer() override { participant_.delete_writer(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  bool write(const T& message) { return writer_->write(const_cast<T*>(&message)); }
  int matched() const { return matched_.load(); }
  // Waits until at least `count` readers matched; false on timeout.
  bool wait_for_readers(int count, double timeout_s) const {
    return poll_until([&] { return matched_.load() >= count; }, timeout_s);
  }
  // Waits until every matched reader acknowledged what was written (before a tool exits).
  bool wait_for_acks(double timeout_s) {
    const auto s = static_cast<int32_t>(timeout_s);
    return writer_->wait_for_acknowledgments({s, static_cast<uint32_t>((timeout_s - s) * 1e9)}) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& status) override {
    matched_ = status.current_count;
  }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::atomic<int> matched_{0};
};

template <class T>
class Reader : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using OnSample = std::function<void(const T&)>;
  // Called with the key fields filled when an instance lost all its writers (keyed types only).
  using OnGone = std::function<void(const T&)>;

  // A row of the topic table (walk_interfaces/topics.hpp): its name, and its delivery as the QoS.
  Reader(Participant& participant, const topics::Topic<T>& topic, OnSample on_sample, OnGone on_gone = {},
         History history = History::kWithHistory, Writers writers = Writers::kAny)
      : Reader(participant, topic.name, topic.delivery, std::move(on_sample), std::move(on_gone), history, writers) {}
  // By name, for topics outside the table (tests) and tools that read a row by its name.
  Reader(Participant& participant, const std::string& topic, QosProfile profile, OnSample on_sample,
         OnGone on_gone = {}, History history = History::kWithHistory, Writers writers = Writers::kAny)
      : participant_(participant),
        on_sample_(std::move(on_sample)),
        on_gone_(std::move(on_gone)),
        topic_(topic),
        one_writer_per_instance_(writers == Writers::kOnePerInstance) {
    reader_ = participant.create_reader(participant.topic(topic, type_support<T>()), profile, this, history);
  }
  ~Reader() override {
    reader_->set_listener(nullptr);
    participant_.delete_reader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  int matched() const { return matched_.load(); }
  // Matched writers not declared lost by liveliness since (writer_presence.hpp: why not DDS's count).
  int present_writers() const {
    std::lock_guard<std::mutex> lock(writers_mutex_);
    return presence_.present();
  }
  // DDS's own alive count, for diagnostics only.
  int dds_alive_count() const { return dds_alive_count_.load(); }
  unsigned long missed_deadlines() const { return missed_deadlines_.load(); }
  // Samples refused because another writer is bound to their instance (Writers::kOnePerInstance).
  unsigned long dropped_samples() const { return dropped_samples_.load(); }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        if (!from_bound_writer(info)) {
          ++dropped_samples_;
          continue;
        }
        on_sample_(sample_);
      } else if (on_gone_ && info.instance_state != eprosima::fastdds::dds::ALIVE_INSTANCE_STATE) {
        T key;
        if (reader->get_key_value(&key, info.instance_handle) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
          on_gone_(key);
        }
      }
    }
  }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
    matched_ = status.current_count;
    track_writer(status.last_publication_handle, status.current_count_change, &WriterPresence::on_matched,
                 &WriterPresence::on_unmatched);
  }
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& status) override {
    dds_alive_count_ = status.alive_count;
    track_writer(status.last_publication_handle, status.alive_count_change, &WriterPresence::on_alive,
                 &WriterPresence::on_lost);
  }
  void on_requested_deadline_missed(eprosima::fastdds::dds::DataReader*,
                                    const eprosima::fastdds::dds::RequestedDeadlineMissedStatus&) override {
    ++missed_deadlines_;
  }

 private:
  // A writer matched or came alive (change > 0), or was unmatched or lost (change < 0, which also frees
  // its binding so that a restarted writer can take over at once).
  void track_writer(const eprosima::fastdds::dds::InstanceHandle_t& handle, int change,
                    void (WriterPresence::*up)(const EndpointKey&), void (WriterPresence::*down)(const EndpointKey&)) {
    const EndpointKey writer = endpoint_key(handle);
    std::lock_guard<std::mutex> lock(writers_mutex_);
    if (change > 0) (presence_.*up)(writer);
    if (change < 0) {
      (presence_.*down)(writer);
      binding_.release(writer);
    }
  }
  bool from_bound_writer(const eprosima::fastdds::dds::SampleInfo& info) {
    if (!one_writer_per_instance_) return true;
    std::lock_guard<std::mutex> lock(writers_mutex_);
    const unsigned long takeovers = binding_.takeovers();
    const bool accepted = binding_.accept(endpoint_key(info.instance_handle), endpoint_key(info.publication_handle));
    // Rare (a restarted process) and worth a trace: a stream changed hands without DDS saying so.
    if (binding_.takeovers() != takeovers)
      std::fprintf(stderr, "%s: a new writer took over from a silent one\n", topic_.c_str());
    return accepted;
  }

  Participant& participant_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  OnSample on_sample_;
  OnGone on_gone_;
  const std::string topic_;
  const bool one_writer_per_instance_;
  mutable std::mutex writers_mutex_;  // the listener's callbacks may come from different DDS threads
  WriterBinding<> binding_;
  WriterPresence presence_;
  std::atomic<unsigned long> dropped_samples_{0};
  T sample_;  // reused: no allocation per sample for bounded types
  std::atomic<int> matched_{0};
  std::atomic<int> dds_alive_count_{0};
  std::atomic<unsigned long> missed_deadlines_{0};
};

}  // namespace walk::runtime
