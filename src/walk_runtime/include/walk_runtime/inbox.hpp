#pragma once
// Fixed-capacity hand-off from a DDS listener thread to the loop thread. When full, the oldest
// message is dropped and counted: the loop always sees the newest data.
#include <array>
#include <cstddef>
#include <mutex>

namespace walk::runtime {

template <class T, std::size_t Capacity = 16>
class Inbox {
 public:
  void push(const T& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (count_ == Capacity) {
      head_ = (head_ + 1) % Capacity;
      --count_;
      ++dropped_;
    }
    slots_[(head_ + count_) % Capacity] = message;
    ++count_;
  }
  // Calls `handle` for each queued message, oldest first, outside of the DDS thread's way: the lock is
  // held only to copy one message out.
  template <class F>
  void drain(F&& handle) {
    for (;;) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (count_ == 0) return;
        scratch_ = slots_[head_];
        head_ = (head_ + 1) % Capacity;
        --count_;
      }
      handle(scratch_);
    }
  }
  std::size_t dropped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
  }

 private:
  mutable std::mutex mutex_;
  std::array<T, Capacity> slots_{};
  T scratch_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace walk::runtime
