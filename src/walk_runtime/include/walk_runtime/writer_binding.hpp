#pragma once
// Which writer a reader listens to, per instance (key) of a topic. The first writer heard from for an
// instance is bound to it; samples of that instance from any other writer are refused (a second sensor
// driver, a stray commander, a process posing as a layer under its name), so a receiver acts on one
// source per stream. A bound writer whose liveliness is lost or that unmatched is released: a restarted
// process (a new writer) takes over with its first sample. So does a new writer when the bound one has
// been silent for `silence` (0.5 s: a hundred control ticks): a SIGKILLed process's writer is declared
// lost only when its participant's lease ends (20 s here), and a restarted commander must not wait
// that long with the robot held. A writer that was refused and then heard beside the bound one (both
// talking: a rogue, a second driver) never takes over, even when the receiver stalls for longer than
// `silence` (its clock is the one that counts). Plain: DDS handles come in as bytes, time as an argument.
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>

namespace walk::runtime {

using EndpointKey = std::array<std::uint8_t, 16>;  // a DDS instance handle or writer GUID, as bytes

template <std::size_t Capacity = 16>
class WriterBinding {
 public:
  using Clock = std::chrono::steady_clock;

  explicit WriterBinding(Clock::duration silence = std::chrono::milliseconds(500)) : silence_(silence) {}

  // True when `writer` may deliver `instance`: it is bound to it, or the instance is free (or its
  // writer silent for longer than `silence`) and binds now. False for another writer's instance and,
  // when every slot is taken, for a new instance.
  bool accept(const EndpointKey& instance, const EndpointKey& writer, Clock::time_point now = Clock::now()) {
    for (std::size_t i = 0; i < count_; ++i) {
      Slot& slot = slots_[i];
      if (slot.instance != instance) continue;
      if (slot.writer == writer) {
        if (slot.has_rival) slot.rival_beside = true;  // the bound writer spoke after refusing the rival
        slot.last_accepted = now;
        return true;
      }
      const bool known_rival = slot.has_rival && slot.rival_beside && slot.rival == writer;
      if (known_rival || now - slot.last_accepted <= silence_) {
        if (!slot.rival_beside) slot.rival = writer, slot.has_rival = true;
        return false;
      }
      slot = {instance, writer, now};
      ++takeovers_;
      return true;
    }
    if (count_ == Capacity) return false;
    slots_[count_++] = {instance, writer, now};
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
  unsigned long takeovers() const { return takeovers_; }  ///< instances taken from a silent writer

 private:
  struct Slot {
    EndpointKey instance{};
    EndpointKey writer{};
    Clock::time_point last_accepted{};
    EndpointKey rival{};  // the last writer refused for this instance
    bool has_rival = false;
    bool rival_beside = false;  // the bound writer spoke after the rival was refused
  };
  Clock::duration silence_;
  std::array<Slot, Capacity> slots_{};
  std::size_t count_ = 0;
  unsigned long takeovers_ = 0;
};

}  // namespace walk::runtime
