#pragma once
// Helpers for the recorder/player tests: serialize with the generated type, wait for a condition.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "walk_interfaces/topics.hpp"
#include "walk_runtime/poll.hpp"

namespace walk_record::node::test {

// The bytes a typed DataWriter puts on the wire for `sample` (encapsulation header included).
template <class T>
std::vector<std::uint8_t> serialized(const T& sample) {
  typename walk::msg::TypeSupportOf<T>::type support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(support.m_typeSize);
  if (!support.serialize(const_cast<T*>(&sample), &payload)) throw std::runtime_error("serialize failed");
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

template <class T>
T deserialized(const std::uint8_t* data, std::size_t size) {
  typename walk::msg::TypeSupportOf<T>::type support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
  std::copy(data, data + size, payload.data);
  payload.length = static_cast<uint32_t>(size);
  T sample;
  if (!support.deserialize(&payload, &sample)) throw std::runtime_error("deserialize failed");
  return sample;
}

template <class Pred>
bool eventually(const Pred& pred, double timeout_s = 10.0) {
  return walk::runtime::poll_until(pred, timeout_s);
}

std::string temp_dir(const std::string& name);

}  // namespace walk_record::node::test
