#pragma once
// Which topics the recorder or player takes, and with which QoS profile.
#include <string>
#include <string_view>
#include <vector>

#include "walk_interfaces/topics.hpp"
#include "walk_runtime/qos.hpp"

namespace walk_record::node {

// Shell-style match where '*' stands for any run of characters (also '/'); nothing else is special.
bool wildcard_match(std::string_view pattern, std::string_view text);

// A topic is selected when it matches an allow pattern (no allow list: every topic) and no block pattern.
class TopicSelection {
 public:
  TopicSelection() = default;
  TopicSelection(std::vector<std::string> allow, std::vector<std::string> block);
  bool selected(std::string_view topic) const;
  // The topics of topics::all() that are selected, in table order.
  std::vector<walk::topics::TopicInfo> of_system() const;

 private:
  std::vector<std::string> allow_;
  std::vector<std::string> block_;
};

// The profile each topic's writers use (shared with walkctl).

// Splits "a,b,c" (empty items dropped).
std::vector<std::string> split_list(const std::string& text);

}  // namespace walk_record::node
