#include "walk_runtime/fault_report.hpp"

#include <algorithm>

namespace walk::runtime {

std::vector<std::string> fault_items(const std::string& faults) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  while (begin < faults.size()) {
    const std::size_t end = std::min(faults.find(", ", begin), faults.find("; ", begin));
    const std::string item = faults.substr(begin, end - begin);
    if (!item.empty()) items.push_back(item);
    if (end == std::string::npos) break;
    begin = end + 2;
  }
  return items;
}

unsigned new_fault_count(const std::string& before, const std::string& now) {
  const auto old_items = fault_items(before);
  unsigned count = 0;
  for (const auto& item : fault_items(now)) {
    if (std::find(old_items.begin(), old_items.end(), item) == old_items.end()) ++count;
  }
  return count;
}

}  // namespace walk::runtime
