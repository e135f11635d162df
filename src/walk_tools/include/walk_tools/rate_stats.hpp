#pragma once
// What `walkctl hz` reports about a topic, as `ros2 topic hz` does: from the arrival times of the
// messages in a window, the average rate and the spread of the periods between them.
#include <cstddef>
#include <vector>

namespace walk::tools {

struct RateStats {
  std::size_t messages = 0;
  double rate_hz = 0.0;  ///< (messages - 1) / (last - first arrival); 0 with fewer than two
  double min_period_s = 0.0;
  double max_period_s = 0.0;
  double std_dev_period_s = 0.0;  ///< population standard deviation of the periods
};

/// `arrival_s`: arrival times in seconds, in order.
RateStats rate_stats(const std::vector<double>& arrival_s);

}  // namespace walk::tools
