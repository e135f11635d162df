#include "walk_fields/field_selection.hpp"

#include <algorithm>
#include <cctype>

namespace walk::fields {
namespace {

bool all_digits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

bool selects_any(const FlatRow& row, const std::string& selector) {
  return std::any_of(row.cells.begin(), row.cells.end(),
                     [&](const auto& cell) { return selects(selector, cell.first); });
}

// The path of the field that holds `cell_path` one level below `parent` ("" for the top level).
std::string child_of(const std::string& parent, const std::string& cell_path) {
  const std::size_t from = parent.empty() ? 0 : parent.size() + 1;
  return cell_path.substr(0, cell_path.find_first_of(".[", from));
}

}  // namespace

std::string canonical_path(const std::string& path) {
  std::string text = path;
  while (!text.empty() && (text.front() == '.' || text.front() == '/')) text.erase(0, 1);
  std::string canonical;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('.', start), text.size());
    const std::string part = text.substr(start, end - start);
    if (all_digits(part) && !canonical.empty()) {
      canonical += "[" + part + "]";
    } else {
      canonical += (canonical.empty() ? "" : ".") + part;
    }
    start = end + 1;
  }
  return canonical;
}

bool selects(const std::string& selector, const std::string& cell_path) {
  if (selector.empty()) return true;
  if (cell_path.compare(0, selector.size(), selector) != 0) return false;
  return cell_path.size() == selector.size() || cell_path[selector.size()] == '.' || cell_path[selector.size()] == '[';
}

FlatRow select_fields(const FlatRow& row, const std::string& path) {
  const std::string selector = canonical_path(path);
  FlatRow selected;
  for (const auto& cell : row.cells) {
    if (selects(selector, cell.first)) selected.cells.push_back(cell);
  }
  return selected;
}

std::vector<std::string> nearby_fields(const FlatRow& row, const std::string& path, std::size_t limit) {
  const std::string selector = canonical_path(path);
  // The longest part of the path, cut at a '.' or '[', that still names fields ("" always does).
  std::string parent;
  for (std::size_t cut = selector.find_last_of(".["); cut != std::string::npos && cut > 0;
       cut = selector.find_last_of(".[", cut - 1)) {
    if (selects_any(row, selector.substr(0, cut))) {
      parent = selector.substr(0, cut);
      break;
    }
  }
  std::vector<std::string> fields;
  for (const auto& cell : row.cells) {
    if (fields.size() >= limit) break;
    if (!selects(parent, cell.first)) continue;
    const std::string child = child_of(parent, cell.first);
    if (std::find(fields.begin(), fields.end(), child) == fields.end()) fields.push_back(child);
  }
  return fields;
}

}  // namespace walk::fields
