#pragma once
// Waiting for what another thread makes true (a DDS match, a delivered sample): the condition is checked at
// once, then again every `period`, until it holds or `timeout_s` of the steady clock has passed.
#include <chrono>
#include <thread>

namespace walk::runtime {

/// true as soon as `condition()` holds; false when it still does not once `timeout_s` passed.
template <class Condition>
bool poll_until(const Condition& condition, double timeout_s,
                std::chrono::milliseconds period = std::chrono::milliseconds(5)) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(period);
  }
  return true;
}

}  // namespace walk::runtime
