#include "walk_record/node/raw_type.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

#include "walk_interfaces/topics.hpp"

namespace walk_record::node {
namespace rtps = eprosima::fastrtps::rtps;
using eprosima::fastdds::dds::TopicDataType;

namespace {

// Lends `bytes` to a SerializedPayload_t for the generated type's deserialize(); the payload must
// not free memory it does not own, so `data` is taken back before it is destroyed.
class BorrowedPayload {
 public:
  explicit BorrowedPayload(std::vector<std::uint8_t>& bytes) {
    payload_.data = bytes.data();
    payload_.length = static_cast<uint32_t>(bytes.size());
    payload_.max_size = static_cast<uint32_t>(bytes.size());
  }
  ~BorrowedPayload() { payload_.data = nullptr; }
  BorrowedPayload(const BorrowedPayload&) = delete;
  BorrowedPayload& operator=(const BorrowedPayload&) = delete;
  rtps::SerializedPayload_t* get() { return &payload_; }

 private:
  rtps::SerializedPayload_t payload_;
};

template <class T>
std::unique_ptr<TopicDataType> make() {
  return std::make_unique<typename walk::msg::TypeSupportOf<T>::type>();
}

}  // namespace

// Every type of the topic table, by its registered name.
std::unique_ptr<TopicDataType> make_generated_type(std::string_view type_name) {
#define WALK_MAKE_ROW(id, topic_name, Type, how) \
  if (type_name == #Type) return make<Type>();
  WALK_TOPIC_TABLE(WALK_MAKE_ROW)
#undef WALK_MAKE_ROW
  return nullptr;
}

eprosima::fastdds::dds::TypeSupport raw_type_support(std::string_view type_name) {
  auto generated = make_generated_type(type_name);
  if (!generated)
    throw std::invalid_argument("no type named '" + std::string(type_name) + "' in walk_msgs.idl or foxglove_msgs.idl");
  return eprosima::fastdds::dds::TypeSupport(new RawPubSubType(std::move(generated)));
}

RawPubSubType::RawPubSubType(std::unique_ptr<TopicDataType> generated) : generated_(std::move(generated)) {
  setName(generated_->getName());
  m_typeSize = generated_->m_typeSize;
  m_isGetKeyDefined = generated_->m_isGetKeyDefined;
  if (m_isGetKeyDefined) key_sample_ = generated_->createData();
}

RawPubSubType::~RawPubSubType() {
  if (key_sample_ != nullptr) generated_->deleteData(key_sample_);
}

bool RawPubSubType::serialize(void* data, rtps::SerializedPayload_t* payload) {
  const auto& bytes = static_cast<RawSample*>(data)->bytes;
  if (bytes.size() < 4 || bytes.size() > payload->max_size) return false;
  std::memcpy(payload->data, bytes.data(), bytes.size());
  payload->length = static_cast<uint32_t>(bytes.size());
  // Encapsulation id, byte 1 of the header: 0x01 = CDR little-endian, 0x00 = big-endian.
  payload->encapsulation = bytes[1] == 0x01 ? CDR_LE : CDR_BE;
  return true;
}

bool RawPubSubType::deserialize(rtps::SerializedPayload_t* payload, void* data) {
  auto& bytes = static_cast<RawSample*>(data)->bytes;
  bytes.assign(payload->data, payload->data + payload->length);  // reuses the sample's capacity
  return true;
}

std::function<uint32_t()> RawPubSubType::getSerializedSizeProvider(void* data) {
  return [data]() { return static_cast<uint32_t>(static_cast<RawSample*>(data)->bytes.size()); };
}

void* RawPubSubType::createData() { return new RawSample(); }

void RawPubSubType::deleteData(void* data) { delete static_cast<RawSample*>(data); }

bool RawPubSubType::getKey(void* data, rtps::InstanceHandle_t* handle, bool force_md5) {
  if (!m_isGetKeyDefined) return false;
  std::lock_guard<std::mutex> lock(key_mutex_);
  BorrowedPayload payload(static_cast<RawSample*>(data)->bytes);
  try {
    if (!generated_->deserialize(payload.get(), key_sample_)) return false;
    return generated_->getKey(key_sample_, handle, force_md5);
  } catch (const std::exception&) {
    return false;  // bytes that are not this type: DDS refuses the sample
  }
}

}  // namespace walk_record::node
