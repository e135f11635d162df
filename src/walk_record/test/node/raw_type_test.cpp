// The raw type support moves the generated type's bytes untouched and keys samples as it does.
#include <gtest/gtest.h>

#include "../../bench/bench_samples.hpp"
#include "node_test_support.hpp"
#include "walk_record/node/raw_type.hpp"

using namespace walk_record::node;
using walk_record::node::test::deserialized;
using walk_record::node::test::serialized;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

rtps::SerializedPayload_t payload_of(const std::vector<std::uint8_t>& bytes) {
  rtps::SerializedPayload_t payload(static_cast<uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<uint32_t>(bytes.size());
  return payload;
}

}  // namespace

TEST(RawType, TakesNameSizeAndKeyFromTheGeneratedType) {
  for (const auto& topic : walk::topics::all()) {
    auto generated = make_generated_type(topic.type_name);
    ASSERT_NE(generated, nullptr) << topic.type_name;
    RawPubSubType raw(make_generated_type(topic.type_name));
    EXPECT_EQ(std::string(raw.getName()), std::string(topic.type_name));
    EXPECT_EQ(raw.m_typeSize, generated->m_typeSize) << topic.type_name;
    EXPECT_EQ(raw.m_isGetKeyDefined, generated->m_isGetKeyDefined) << topic.type_name;
    EXPECT_FALSE(raw.is_bounded());
    EXPECT_FALSE(raw.is_plain());
  }
  EXPECT_EQ(make_generated_type("walk::msg::Nope"), nullptr);
  EXPECT_THROW(raw_type_support("walk::msg::Nope"), std::invalid_argument);
}

TEST(RawType, DeserializeKeepsTheWireBytesWithTheirHeader) {
  const auto bytes = serialized(walk_record::bench::sensor_state(42));
  ASSERT_GE(bytes.size(), 4u);
  EXPECT_EQ(bytes[0], 0x00);  // CDR little-endian encapsulation, XCDR1
  EXPECT_EQ(bytes[1], 0x01);
  RawPubSubType raw(make_generated_type("walk::msg::SensorState"));
  auto payload = payload_of(bytes);
  RawSample sample;
  ASSERT_TRUE(raw.deserialize(&payload, &sample));
  EXPECT_EQ(sample.bytes, bytes);
}

TEST(RawType, SerializeWritesBytesTheGeneratedTypeReads) {
  const auto original = walk_record::bench::node_status(7, 3);
  RawPubSubType raw(make_generated_type("walk::msg::NodeStatus"));
  RawSample sample{serialized(original)};
  EXPECT_EQ(raw.getSerializedSizeProvider(&sample)(), sample.bytes.size());
  rtps::SerializedPayload_t payload(raw.m_typeSize);
  ASSERT_TRUE(raw.serialize(&sample, &payload));
  EXPECT_EQ(payload.encapsulation, CDR_LE);
  const auto back = deserialized<walk::msg::NodeStatus>(payload.data, payload.length);
  EXPECT_EQ(back, original);
}

TEST(RawType, SerializeRefusesBytesBiggerThanThePayload) {
  RawPubSubType raw(make_generated_type("walk::msg::Reply"));
  RawSample sample{std::vector<std::uint8_t>(64, 0)};
  rtps::SerializedPayload_t small(16);
  EXPECT_FALSE(raw.serialize(&sample, &small));
}

TEST(RawType, KeyIsTheGeneratedTypesKey) {
  RawPubSubType raw(make_generated_type("walk::msg::Correction"));
  walk::msg::CorrectionPubSubType generated;
  rtps::InstanceHandle_t previous;
  for (int source = 0; source < 3; ++source) {
    auto correction = walk_record::bench::correction(100 + source, source);
    RawSample sample{serialized(correction)};
    rtps::InstanceHandle_t from_raw, from_generated;
    ASSERT_TRUE(raw.getKey(&sample, &from_raw));
    ASSERT_TRUE(generated.getKey(&correction, &from_generated));
    EXPECT_EQ(from_raw, from_generated) << "source " << source;
    EXPECT_NE(from_raw, previous) << "sources must be different instances";
    previous = from_raw;
  }
  RawSample garbage{{0x00, 0x01, 0x00, 0x00, 0xff}};
  rtps::InstanceHandle_t handle;
  EXPECT_FALSE(raw.getKey(&garbage, &handle));
}

TEST(RawType, UnkeyedTypeHasNoKey) {
  RawPubSubType raw(make_generated_type("walk::msg::SensorState"));
  RawSample sample{serialized(walk_record::bench::sensor_state(1))};
  rtps::InstanceHandle_t handle;
  EXPECT_FALSE(raw.getKey(&sample, &handle));
}
