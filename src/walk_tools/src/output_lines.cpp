#include "walk_tools/output_lines.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace walk::tools {

void LineSplitter::feed(const char* data, std::size_t size, const OnLine& on_line) {
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      on_line(pending_);
      pending_.clear();
      continue;
    }
    pending_ += data[i];
    if (pending_.size() == kMaxLine) {
      on_line(pending_);
      pending_.clear();
    }
  }
}

void LineSplitter::finish(const OnLine& on_line) {
  if (!pending_.empty()) on_line(pending_);
  pending_.clear();
}

namespace {

// The word somewhere not as a zero count ("0 dropped", "0 lost" are good news).
bool contains_word(const std::string& lower, std::string_view word) {
  for (auto at = lower.find(word); at != std::string::npos; at = lower.find(word, at + 1)) {
    const bool zero_count = at >= 2 && lower.compare(at - 2, 2, "0 ") == 0 && (at == 2 || lower[at - 3] == ' ');
    if (!zero_count) return true;
  }
  return false;
}

// "[launch] NAME exited with code N" with N != 0.
bool failed_exit(const std::string& lower) {
  constexpr std::string_view kExited = "exited with code ";
  const auto at = lower.find(kExited);
  return at != std::string::npos && lower.compare(at + kExited.size(), 1, "0") != 0;
}

}  // namespace

LogLevel log_level_of(std::string_view line) {
  std::string lower(line);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  constexpr std::array<std::string_view, 7> kErrorWords = {"error", "cannot", "refused", "failed",
                                                           "fatal", "abort",  "expected"};
  constexpr std::array<std::string_view, 5> kWarningWords = {"warn", "ignored", "lost", "dropped", "missed"};
  if (failed_exit(lower)) return LogLevel::kError;
  for (const auto word : kErrorWords)
    if (contains_word(lower, word)) return LogLevel::kError;
  for (const auto word : kWarningWords)
    if (contains_word(lower, word)) return LogLevel::kWarning;
  return LogLevel::kInfo;
}

}  // namespace walk::tools
