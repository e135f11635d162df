#pragma once
// A node's status and parameters as text (walkctl get, params, param dump), and a dispatch from a topic
// name to its type, so tools can subscribe to any topic of the system by name. Messages themselves are
// printed field by field by the field walker (walk_fields), for every type alike.
#include <string>

#include "walk_interfaces/topics.hpp"

namespace walk::tools {

// One line of state and counters, then one line per parameter.
std::string to_text(const msg::NodeStatus& m);
const char* state_text(msg::NodeState state);
// A node's parameters: a table (name, value, unit, range, live, description; walkctl params), and YAML
// "name: value  # unit, range; description" (walkctl param dump; a layer loads it as its --config).
std::string parameter_table(const msg::NodeStatus& m);
std::string parameter_yaml(const msg::NodeStatus& m);

template <class T>
struct TypeTag {
  using type = T;
};

// Calls f(TypeTag<T>{}) with the type of `topic` (a row of the topic table); false when the topic is
// not one of the system's.
template <class F>
bool with_topic_type(const std::string& topic, F&& f) {
#define WALK_DISPATCH_ROW(id, topic_name, Type, how) \
  if (topic == (topic_name)) return f(TypeTag<Type>{}), true;
  WALK_TOPIC_TABLE(WALK_DISPATCH_ROW)
#undef WALK_DISPATCH_ROW
  return false;
}

}  // namespace walk::tools
