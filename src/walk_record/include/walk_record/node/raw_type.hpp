#pragma once
// A Fast DDS type support that moves serialized samples without decoding them: the recorder and the
// player see the CDR payload exactly as it travels (4-byte encapsulation header included), so a
// recording holds the writer's bytes untouched and a replay puts the same bytes back on the wire.
//
// It registers under the real type name (walk::msg::SensorState, ...) so that it matches the typed
// readers and writers of the system, and takes its size bound and key definition from the generated
// type support. Key: for keyed types (Correction, NodeStatus) getKey() decodes the bytes with the
// generated type and asks it for the key, so instances (one per controller / node) stay apart on
// replay exactly as with the typed writers.
// is_bounded()/is_plain() are false: no data-sharing loans, every sample is copied out of DDS.
#include <cstdint>
#include <memory>
#include <mutex>
#include <string_view>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

namespace walk_record::node {

// One sample as bytes: the serialized payload with its encapsulation header.
struct RawSample {
  std::vector<std::uint8_t> bytes;
};

class RawPubSubType : public eprosima::fastdds::dds::TopicDataType {
 public:
  // `generated` is the fastddsgen type support of the same type; it lends its name, size, key.
  explicit RawPubSubType(std::unique_ptr<eprosima::fastdds::dds::TopicDataType> generated);
  ~RawPubSubType() override;

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5 = false) override;
  bool is_bounded() const override { return false; }
  bool is_plain() const override { return false; }

 private:
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> generated_;
  std::mutex key_mutex_;        // getKey may be called from the writer's and DDS's threads
  void* key_sample_ = nullptr;  // generated sample reused to decode keys
};

// The generated type support of one of the system's types (walk::msg::SensorState, ...), or nullptr
// when `type_name` is not one of them.
std::unique_ptr<eprosima::fastdds::dds::TopicDataType> make_generated_type(std::string_view type_name);

// A raw type support for `type_name`; throws std::invalid_argument for a type the system does not have.
eprosima::fastdds::dds::TypeSupport raw_type_support(std::string_view type_name);

}  // namespace walk_record::node
