// Fuzz target: one CDR sample as received from DDS. The first byte picks the topic of
// walk::topics::all(), the rest is the serialized payload (encapsulation header included). It goes
// through every path a sample takes here: the generated type support's deserialize() (a typed
// reader), getKey() (Fast DDS, keyed types), re-serialization, the recorder's raw type support, and
// walk_export's / walkctl echo's decoder with the field walker.
// Allowed outcome for bad input: deserialize() returns false. An exception escaping it (Fast DDS
// does not catch one in a reader's take) or any crash is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "walk_interfaces/topics.hpp"
#include "walk_record/node/csv_export.hpp"
#include "walk_record/node/raw_type.hpp"

namespace rtps = eprosima::fastrtps::rtps;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto& info = walk::topics::all()[data[0] % walk::topics::kTopicCount];
  const std::uint8_t* bytes = data + 1;
  const std::size_t length = size - 1;

  auto type = walk_record::node::make_generated_type(info.type_name);
  if (!type) std::abort();
  rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(length));
  if (length > 0) std::memcpy(payload.data, bytes, length);
  payload.length = static_cast<std::uint32_t>(length);
  void* sample = type->createData();
  if (type->deserialize(&payload, sample)) {
    rtps::InstanceHandle_t handle;
    if (type->m_isGetKeyDefined) (void)type->getKey(sample, &handle);
    rtps::SerializedPayload_t out(type->getSerializedSizeProvider(sample)());
    (void)type->serialize(sample, &out);
  }
  type->deleteData(sample);

  // The recorder's raw type: copies the bytes, decodes keys with the generated type.
  auto raw_support = walk_record::node::raw_type_support(info.type_name);
  auto* raw = static_cast<walk_record::node::RawPubSubType*>(raw_support.get());
  void* raw_sample = raw->createData();
  if (raw->deserialize(&payload, raw_sample)) {
    rtps::InstanceHandle_t handle;
    (void)raw->getKey(raw_sample, &handle);
  }
  raw->deleteData(raw_sample);

  walk::fields::FlatRow row;
  (void)walk_record::node::row_decoder_for(std::string(info.type_name))(bytes, length, row);
  return 0;
}
