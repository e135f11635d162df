#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "walk_control/correction.hpp"

namespace walk_control {

struct MixerConfig {
  /// Time constant of the decay of a dropped source, and of the blend when it rejoins [s].
  double decay_time_constant_s = 0.2;
  CorrectionLimits source_limits{};  ///< applied to each incoming correction
  CorrectionLimits sum_limits{0.08, 0.35, 0.35, Eigen::Vector3d(0.12, 0.08, 0.05)};  ///< applied to the sum
};

struct SourceId {
  std::size_t index = 0;
};

enum class SourceState {
  kInactive,  ///< nothing received yet, or fully decayed
  kLive,      ///< alive, enabled and delivered this tick: its correction passes through
  kBlending,  ///< live again after a drop: still converging from the decayed value
  kDecaying,  ///< missing, dead or disabled: last contribution decaying to zero
};

enum class SubmitStatus { kAccepted, kUnknownSource, kRejectedNonFinite };

struct MixOutput {
  Correction sum;
  std::uint16_t sum_saturated_mask = 0;  ///< bit k: component k (CorrectionComponents order) hit sum_limits
  std::size_t live_sources = 0;
  bool time_step_rejected = false;  ///< dt not finite or <= 0: nothing decayed this tick
};

/// Sums the corrections of up to kCapacity named sources (feedback layers) for the joint commander.
/// Per source and component, with a = exp(-dt/tau):
///   target = the correction delivered this tick (saturated to source_limits) if the source is alive and
///            enabled, else 0;
///   on a change between live and not live: residual = previous contribution - target (continuity);
///   residual *= a;   contribution = target + residual.
/// So a dropped source decays as exp(-t/tau) from its last value and a rejoining one blends from where
/// the decay had got to, over the same tau (a source joining for the first time blends in from zero); the step per tick
/// at either event is at most (1 - a) * |previous contribution - target| (plus, once, 1e-9 when a residual that small
/// is snapped to zero). The sum is saturated to sum_limits. Sources are registered at configuration time; mix() does
/// not allocate.
class CorrectionMixer {
 public:
  static constexpr std::size_t kCapacity = 8;

  /// Throws std::invalid_argument naming the bad field.
  explicit CorrectionMixer(const MixerConfig& config = MixerConfig{});

  /// Configuration time. Throws std::invalid_argument on an empty, too long or duplicate name, or when full.
  SourceId add_source(std::string_view name);
  std::optional<SourceId> find_source(std::string_view name) const;

  /// From liveliness / status: a dead or disabled source decays even if a correction arrives.
  /// An id not returned by add_source is ignored (here and in the accessors below, which return defaults).
  void set_alive(SourceId id, bool alive);
  void set_enabled(SourceId id, bool enabled);

  /// Delivers this tick's correction (the last one delivered before mix() counts).
  SubmitStatus submit(const Correction& correction);  ///< by correction.source
  SubmitStatus submit(SourceId id, const Correction& correction);

  /// Advances by dt_s and returns the saturated sum; consumes this tick's deliveries.
  MixOutput mix(double dt_s);

  SourceState state(SourceId id) const { return known(id) ? slots_[id.index].state : SourceState::kInactive; }
  Correction contribution(SourceId id) const;
  std::size_t source_count() const { return count_; }
  std::string_view source_name(SourceId id) const { return known(id) ? slots_[id.index].name.view() : ""; }
  std::uint64_t rejected_count() const { return rejected_; }

 private:
  struct Slot {
    SourceName name;
    bool alive = true;
    bool enabled = true;
    bool delivered = false;
    CorrectionComponents delivered_value{};
    bool was_live = false;
    CorrectionComponents residual{};
    CorrectionComponents contribution{};
    SourceState state = SourceState::kInactive;
  };

  bool known(SourceId id) const { return id.index < count_; }
  void advance(Slot& slot, double decay) const;

  MixerConfig config_;
  CorrectionComponents source_limits_{};
  CorrectionComponents sum_limits_{};
  std::array<Slot, kCapacity> slots_{};
  std::size_t count_ = 0;
  std::uint64_t rejected_ = 0;
};

}  // namespace walk_control
