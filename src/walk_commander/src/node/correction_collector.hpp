#pragma once
// Which controllers the commander waits for, and what they sent. A controller is expected from its
// first correction on, until its status says it finished or failed, or its status writer is gone
// (liveliness lost: the process died). Before the first command a controller is also expected from
// its status (expect(): the lockstep roll call, docs/timing.md), so tick 0 mixes every layer of the
// launch whatever the order their first corrections arrive in. One that misses a tick's deadline is dropped: the mixer
// decays its last correction to zero; it rejoins (blending in) as soon as it delivers on time again.
//
// What is taken (docs/topics.md, "Receivers"): corrections only from a controller node (its status says
// role controller, running); the first correction of a source for a tick answers that tick (an
// identical re-send is ignored; any other one for a tick already answered, or an older one, is a flood:
// dropped); an answer that is not finite or beyond a plausible size is rejected and answers the tick
// with nothing (not waited for; the source decays as if it had missed it). Which writer may speak for a
// source is settled before, by the reader's writer binding.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "walk_control/correction_mixer.hpp"
#include "walk_interfaces/topics.hpp"

namespace walk_commander {

/// What became of one received correction.
enum class Receipt {
  kTaken,
  kResent,    ///< identical to the source's latest: a re-send for a repeated sensor tick, not counted
  kRejected,  ///< not finite or out of range, or no mixer slot left
  kDropped,   ///< from a source that is not a running controller, or a second one for a tick (a flood)
};

class CorrectionCollector {
 public:
  explicit CorrectionCollector(const walk_control::MixerConfig& config);

  Receipt on_correction(const walk::msg::Correction& correction);
  void on_status(const walk::msg::NodeStatus& status);
  void on_gone(const std::string& name);
  // Expect `name` (a controller whose status says it runs) before it has sent anything.
  void expect(const std::string& name);

  // Every expected controller has delivered tick k.
  bool complete(std::uint64_t tick) const;
  // Feeds the mixer for tick k (dropping whoever has not delivered) and returns the summed correction.
  walk_control::MixOutput mix(std::uint64_t tick, double dt_s);

  std::size_t expected_count() const;
  unsigned long drops() const { return drops_; }
  unsigned long rejected() const { return rejected_; }
  unsigned long dropped() const { return dropped_; }

 private:
  struct Source {
    std::string name;
    walk_control::SourceId id;
    walk::msg::Correction latest;  // the last one taken
    bool has_latest = false;
    std::uint64_t answered_tick = 0;  // the newest tick the source answered (taken or rejected)
    bool answered = false;
    bool gone = false;
    bool dropped = false;
  };
  Source* find(const std::string& name);
  Source* add(const std::string& name);  // nullptr when every slot is taken
  bool is_controller(const std::string& name) const;
  Receipt take(const walk::msg::Correction& correction);

  walk_control::CorrectionMixer mixer_;
  std::array<Source, walk_control::CorrectionMixer::kCapacity> sources_{};
  std::size_t count_ = 0;
  unsigned long drops_ = 0;
  unsigned long rejected_ = 0;
  unsigned long dropped_ = 0;
  std::vector<std::string> controllers_;  // running controllers by status (allocates only on a new one)
};

}  // namespace walk_commander
