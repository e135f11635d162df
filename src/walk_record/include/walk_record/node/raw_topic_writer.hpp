#pragma once
// A DataWriter on one topic with the raw type support: writes recorded payload bytes as they are,
// stamped with their recorded publish time, on the QoS profile the topic's own writers use.
#include <atomic>
#include <cstdint>
#include <string>

#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>

#include "walk_record/node/raw_type.hpp"
#include "walk_runtime/participant.hpp"

namespace walk_record::node {

class RawTopicWriter : public eprosima::fastdds::dds::DataWriterListener {
 public:
  RawTopicWriter(walk::runtime::Participant& participant, eprosima::fastdds::dds::Publisher* publisher,
                 const std::string& topic, const std::string& type_name, walk::runtime::QosProfile profile);
  ~RawTopicWriter() override;
  RawTopicWriter(const RawTopicWriter&) = delete;
  RawTopicWriter& operator=(const RawTopicWriter&) = delete;

  // false when DDS refused the sample (bytes too big for the type, not this type's key, ...).
  bool write(const std::uint8_t* data, std::size_t size, std::uint64_t publish_time_ns);
  // Waits until every matched reader acknowledged everything written; false on timeout.
  bool wait_for_acks(double timeout_s);
  int matched() const { return matched_.load(); }
  const std::string& topic() const { return topic_; }

  void on_publication_matched(eprosima::fastdds::dds::DataWriter* writer,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& status) override;

 private:
  eprosima::fastdds::dds::Publisher* publisher_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::string topic_;
  RawSample sample_;
  std::atomic<int> matched_{0};
};

}  // namespace walk_record::node
