#pragma once
#include <string_view>

namespace walk::msg {
// The OMG IDL texts compiled into this library: the stack's types (interfaces/idl/walk_msgs.idl) and
// the Foxglove types it publishes (interfaces/idl/foxglove_msgs.idl).
const char* walk_msgs_idl_text();
const char* foxglove_msgs_idl_text();
// The stack's types (walk_msgs.idl): what most topics carry.
inline const char* idl_text() { return walk_msgs_idl_text(); }
// The IDL text that defines a type, by its fully qualified name (foxglove::... or walk::msg::...):
// what the recorder writes as the type's MCAP schema. nullptr for a name of neither module.
const char* idl_text_of(std::string_view type_name);
}  // namespace walk::msg
