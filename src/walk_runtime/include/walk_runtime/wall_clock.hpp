#pragma once
// The wall clock, as the recorder stamps log times with it: nanoseconds since the Unix epoch. Also the
// clock of what a viewer plays back (foxglove::Time stamps), so both are made here once.
#include <chrono>
#include <cstdint>

#include "walk_interfaces/topics.hpp"

namespace walk::runtime {

inline std::uint64_t wall_time_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

inline foxglove::Time foxglove_time(std::uint64_t wall_time_ns) {
  constexpr std::uint64_t kNanosecondsPerSecond = 1000000000ULL;
  foxglove::Time stamp;
  stamp.sec(static_cast<std::uint32_t>(wall_time_ns / kNanosecondsPerSecond));
  stamp.nsec(static_cast<std::uint32_t>(wall_time_ns % kNanosecondsPerSecond));
  return stamp;
}

}  // namespace walk::runtime
