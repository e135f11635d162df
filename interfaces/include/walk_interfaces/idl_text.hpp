#pragma once
namespace walk::msg {
// The OMG IDL of every type (interfaces/idl/walk_msgs.idl), as compiled into this library.
const char* idl_text();
}  // namespace walk::msg
