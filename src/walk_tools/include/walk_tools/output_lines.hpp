#pragma once
// A child process's output as lines, for the launcher's log channel (walk/log, foxglove::Log).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace walk::tools {

// Bytes in, whole lines out (without the newline). A line longer than kMaxLine is cut there, so a
// child that never prints a newline cannot grow the buffer without bound; finish() hands out the rest.
class LineSplitter {
 public:
  static constexpr std::size_t kMaxLine = 4096;
  using OnLine = std::function<void(const std::string&)>;

  void feed(const char* data, std::size_t size, const OnLine& on_line);
  void finish(const OnLine& on_line);

 private:
  std::string pending_;
};

// foxglove::LogLevel values (interfaces/idl/foxglove_msgs.idl).
enum class LogLevel : std::uint32_t { kUnknown = 0, kDebug = 1, kInfo = 2, kWarning = 3, kError = 4, kFatal = 5 };

// The stack's processes print plain lines; their words say how bad a line is ("error", "cannot",
// "refused", "failed", "expected", an exit code other than 0 -> error; "warning", "ignored", "lost",
// "dropped" -> warning, but not as a zero count such as "0 dropped"; else info).
LogLevel log_level_of(std::string_view line);

}  // namespace walk::tools
