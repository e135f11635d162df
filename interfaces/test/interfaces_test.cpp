#include <gtest/gtest.h>

#include <string>

#include "walk_interfaces/idl_text.hpp"
#include "walk_interfaces/topics.hpp"

namespace {

template <class T>
std::string registered_name() {
  typename walk::msg::TypeSupportOf<T>::type support;
  return support.getName();
}

// Each typed row's name leads to the untyped row of the same type and delivery, whose type name is the
// one its type support registers with DDS (the recorder and the player subscribe by that name).
TEST(Interfaces, EveryRowNamesItsRegisteredTypeAndDelivery) {
  std::size_t rows = 0;
// The table's row macro: its arguments are a member name, a type and an enumerator, not expressions.
// NOLINTBEGIN(bugprone-macro-parentheses)
#define WALK_CHECK_ROW(id, topic_name, Type, how)                         \
  {                                                                       \
    const auto* info = walk::topics::find(walk::topics::id.name);         \
    ASSERT_NE(info, nullptr) << topic_name;                               \
    EXPECT_EQ(info->type_name, registered_name<Type>()) << topic_name;    \
    EXPECT_EQ(info->delivery, walk::topics::Delivery::how) << topic_name; \
    ++rows;                                                               \
  }
  // NOLINTEND(bugprone-macro-parentheses)
  WALK_TOPIC_TABLE(WALK_CHECK_ROW)
#undef WALK_CHECK_ROW
  EXPECT_EQ(rows, walk::topics::all().size());
  EXPECT_EQ(walk::topics::find("walk/no/such"), nullptr);
  EXPECT_EQ(walk::topics::kNodeStatus.delivery, walk::topics::Delivery::kState);
  EXPECT_EQ(walk::topics::kRequest.delivery, walk::topics::Delivery::kEvent);
}

TEST(Interfaces, TopicNamesAreUnique) {
  const auto& rows = walk::topics::all();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = i + 1; j < rows.size(); ++j) EXPECT_NE(rows[i].topic, rows[j].topic);
}

TEST(Interfaces, EveryTopicTypeIsInTheEmbeddedIdl) {
  for (const auto& info : walk::topics::all()) {
    const std::string type(info.type_name);
    ASSERT_NE(walk::msg::idl_text_of(type), nullptr) << type;
    const std::string idl = walk::msg::idl_text_of(type);
    const std::string shortname = type.substr(type.rfind(':') + 1);
    EXPECT_NE(idl.find("struct " + shortname + " {"), std::string::npos) << shortname;
  }
}

TEST(Interfaces, ControlLoopTypesArePlainForDataSharing) {
  EXPECT_TRUE(walk::msg::SensorStatePubSubType().is_plain());
  EXPECT_TRUE(walk::msg::GaitReferencePubSubType().is_plain());
  EXPECT_TRUE(walk::msg::JointCommandPubSubType().is_plain());
}

TEST(Interfaces, SerializedRoundTripKeepsValues) {
  walk::msg::SensorState in;
  in.stamp().tick(42);
  in.joint_position()[3] = 0.5;
  in.feet()[1].bump_compression_m()[2] = 0.013;
  walk::msg::SensorStatePubSubType support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(support.m_typeSize);
  ASSERT_TRUE(support.serialize(&in, &payload));
  walk::msg::SensorState out;
  ASSERT_TRUE(support.deserialize(&payload, &out));
  EXPECT_EQ(out.stamp().tick(), 42u);
  EXPECT_DOUBLE_EQ(out.joint_position()[3], 0.5);
  EXPECT_DOUBLE_EQ(out.feet()[1].bump_compression_m()[2], 0.013);
}

// Found by fuzz_cdr_topics: the generated deserialize() threw fastcdr's BadParamException for these,
// which Fast DDS does not catch in a reader's take(); the checked type support refuses them instead.
TEST(Interfaces, MalformedPayloadsAreRefusedNotThrown) {
  walk::msg::Reply in;
  walk::msg::ReplyPubSubType generated;
  walk::msg::TypeSupportOf<walk::msg::Reply>::type checked;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(generated.m_typeSize);
  ASSERT_TRUE(generated.serialize(&in, &payload));
  // The one byte that differs when a boolean is set, set to 2 (neither false nor true).
  in.ok(true);
  eprosima::fastrtps::rtps::SerializedPayload_t with_true(generated.m_typeSize);
  ASSERT_TRUE(generated.serialize(&in, &with_true));
  ASSERT_EQ(payload.length, with_true.length);
  std::uint32_t flag = 0;
  while (flag < payload.length && payload.data[flag] == with_true.data[flag]) ++flag;
  ASSERT_LT(flag, payload.length);
  walk::msg::Reply out;
  payload.data[flag] = 2;
  EXPECT_THROW(generated.deserialize(&payload, &out), eprosima::fastcdr::exception::Exception);
  EXPECT_FALSE(checked.deserialize(&payload, &out));
  payload.data[flag] = 0;
  EXPECT_TRUE(checked.deserialize(&payload, &out));
  payload.data[1] = 0x07;  // encapsulation kind: neither CDR_BE (0) nor CDR_LE (1)
  EXPECT_FALSE(checked.deserialize(&payload, &out));
}

}  // namespace
