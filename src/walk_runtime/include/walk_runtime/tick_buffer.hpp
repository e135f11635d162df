#pragma once
// The last N messages of one stream, found by the sensor tick they belong to. Processes compute tick k
// once every input for tick k is in (tick-synchronised inputs).
#include <array>
#include <cstddef>
#include <cstdint>

namespace walk::runtime {

template <class T, std::size_t N = 8>
class TickBuffer {
 public:
  void put(std::uint64_t tick, const T& message) {
    Slot& slot = slots_[tick % N];
    slot.tick = tick;
    slot.message = message;
    slot.used = true;
    if (!any_ || tick > latest_) latest_ = tick;
    any_ = true;
  }
  const T* find(std::uint64_t tick) const {
    const Slot& slot = slots_[tick % N];
    return slot.used && slot.tick == tick ? &slot.message : nullptr;
  }
  bool empty() const { return !any_; }
  std::uint64_t latest_tick() const { return latest_; }
  void clear() {
    for (auto& slot : slots_) slot.used = false;
    any_ = false;
    latest_ = 0;
  }

 private:
  struct Slot {
    std::uint64_t tick = 0;
    T message{};
    bool used = false;
  };
  std::array<Slot, N> slots_{};
  std::uint64_t latest_ = 0;
  bool any_ = false;
};

}  // namespace walk::runtime
