#include "walk_tools/rate_stats.hpp"

#include <algorithm>
#include <cmath>

namespace walk::tools {

RateStats rate_stats(const std::vector<double>& arrival_s) {
  RateStats out;
  out.messages = arrival_s.size();
  if (arrival_s.size() < 2) return out;
  std::vector<double> periods;
  periods.reserve(arrival_s.size() - 1);
  for (std::size_t i = 1; i < arrival_s.size(); ++i) periods.push_back(arrival_s[i] - arrival_s[i - 1]);
  const double span = arrival_s.back() - arrival_s.front();
  const double mean = span / static_cast<double>(periods.size());
  double squares = 0.0;
  for (const double p : periods) squares += (p - mean) * (p - mean);
  out.rate_hz = span > 0.0 ? static_cast<double>(periods.size()) / span : 0.0;
  out.min_period_s = *std::min_element(periods.begin(), periods.end());
  out.max_period_s = *std::max_element(periods.begin(), periods.end());
  out.std_dev_period_s = std::sqrt(squares / static_cast<double>(periods.size()));
  return out;
}

}  // namespace walk::tools
