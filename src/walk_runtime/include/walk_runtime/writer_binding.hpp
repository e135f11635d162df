#pragma once
// Which writer a reader listens to, per instance (key) of a topic. The first writer heard from for an
// instance is bound to it; samples of that instance from any other writer are refused (a second sensor
// driver, a stray commander, a process posing as a layer under its name), so a receiver acts on one
// source per stream. A bound writer whose liveliness is lost or that unmatched is released: a restarted
// process (a new writer) takes over with its first sample. Plain: DDS handles come in as bytes.
#include <array>
#include <cstddef>
#include <cstdint>

namespace walk::runtime {

using EndpointKey = std::array<std::uint8_t, 16>;  // a DDS instance handle or writer GUID, as bytes

template <std::size_t Capacity = 16>
class WriterBinding {
 public:
  // True when `writer` may deliver `instance`: it is bound to it, or the instance is free and binds
  // now. False for another writer's instance and, when every slot is taken, for a new instance.
  bool accept(const EndpointKey& instance, const EndpointKey& writer) {
    for (std::size_t i = 0; i < count_; ++i) {
      if (slots_[i].instance == instance) return slots_[i].writer == writer;
    }
    if (count_ == Capacity) return false;
    slots_[count_++] = {instance, writer};
    return true;
  }
  // The writer is gone (liveliness lost, unmatched): its instances are free again.
  void release(const EndpointKey& writer) {
    for (std::size_t i = 0; i < count_;) {
      if (slots_[i].writer == writer) {
        slots_[i] = slots_[--count_];
      } else {
        ++i;
      }
    }
  }
  std::size_t bound_instances() const { return count_; }

 private:
  struct Slot {
    EndpointKey instance{};
    EndpointKey writer{};
  };
  std::array<Slot, Capacity> slots_{};
  std::size_t count_ = 0;
};

}  // namespace walk::runtime
