#include "walk_record/node/topic_selection.hpp"

#include <algorithm>

namespace walk_record::node {

bool wildcard_match(std::string_view pattern, std::string_view text) {
  // Greedy match with one backtrack point: the position after the last '*' seen.
  std::size_t p = 0, t = 0, star = std::string_view::npos, resume = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p;
      ++t;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      t = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

TopicSelection::TopicSelection(std::vector<std::string> allow, std::vector<std::string> block)
    : allow_(std::move(allow)), block_(std::move(block)) {}

bool TopicSelection::selected(std::string_view topic) const {
  const auto matches = [&](const std::string& pattern) { return wildcard_match(pattern, topic); };
  const bool allowed = allow_.empty() || std::any_of(allow_.begin(), allow_.end(), matches);
  return allowed && std::none_of(block_.begin(), block_.end(), matches);
}

std::vector<walk::topics::TopicInfo> TopicSelection::of_system() const {
  std::vector<walk::topics::TopicInfo> out;
  for (const auto& info : walk::topics::all()) {
    if (selected(info.topic)) out.push_back(info);
  }
  return out;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    if (comma > start) out.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

}  // namespace walk_record::node
