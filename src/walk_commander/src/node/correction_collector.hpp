#pragma once
// Which controllers the commander waits for, and what they sent. A controller is expected from its
// first correction on, until its status says it finished or failed, or its status writer is gone
// (liveliness lost: the process died). Before the first command a controller is also expected from
// its status (expect(): the lockstep roll call, docs/timing.md), so tick 0 mixes every layer of the
// launch whatever the order their first corrections arrive in. One that misses a tick's deadline is dropped: the mixer
// decays its last correction to zero; it rejoins (blending in) as soon as it delivers on time again.
#include <array>
#include <cstdint>
#include <string>

#include "walk_control/correction_mixer.hpp"
#include "walk_interfaces/topics.hpp"

namespace walk_commander {

class CorrectionCollector {
 public:
  explicit CorrectionCollector(const walk_control::MixerConfig& config);

  void on_correction(const walk::msg::Correction& correction);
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

 private:
  struct Source {
    std::string name;
    walk_control::SourceId id;
    walk::msg::Correction latest;
    bool has_latest = false;
    bool gone = false;
    bool dropped = false;
  };
  Source* find(const std::string& name);
  Source* add(const std::string& name);  // nullptr when every slot is taken

  walk_control::CorrectionMixer mixer_;
  std::array<Source, walk_control::CorrectionMixer::kCapacity> sources_{};
  std::size_t count_ = 0;
  unsigned long drops_ = 0;
  unsigned long rejected_ = 0;
};

}  // namespace walk_commander
