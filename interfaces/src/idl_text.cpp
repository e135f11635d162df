#include "walk_interfaces/idl_text.hpp"

namespace walk::msg {

const char* idl_text_of(std::string_view type_name) {
  if (type_name.rfind("walk::msg::", 0) == 0) return walk_msgs_idl_text();
  if (type_name.rfind("foxglove::", 0) == 0) return foxglove_msgs_idl_text();
  return nullptr;
}

}  // namespace walk::msg
