#include "walk_control/correction_mixer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace walk_control {
namespace {

// Below this a decaying contribution is zero (1 nm / 1 nrad): snapping it is not a visible step.
constexpr double kNegligible = 1e-9;

double max_abs(const CorrectionComponents& k) {
  double m = 0.0;
  for (double v : k) m = std::max(m, std::abs(v));
  return m;
}

void check_limits(const char* which, const CorrectionComponents& limits) {
  for (double v : limits) {
    if (!(std::isfinite(v) && v >= 0.0)) {
      throw std::invalid_argument(std::string("correction mixer: ") + which + " must be finite and >= 0");
    }
  }
}

}  // namespace

CorrectionMixer::CorrectionMixer(const MixerConfig& config)
    : config_(config),
      source_limits_(config.source_limits.as_components()),
      sum_limits_(config.sum_limits.as_components()) {
  if (!(std::isfinite(config.decay_time_constant_s) && config.decay_time_constant_s > 0.0 &&
        config.decay_time_constant_s <= 10.0)) {
    throw std::invalid_argument("correction mixer: decay_time_constant_s must be in (0, 10] s, got " +
                                std::to_string(config.decay_time_constant_s));
  }
  check_limits("source_limits", source_limits_);
  check_limits("sum_limits", sum_limits_);
}

SourceId CorrectionMixer::add_source(std::string_view name) {
  const std::string quoted = "'" + std::string(name) + "'";
  if (name.empty() || name.size() > SourceName::kMaxLength) {
    throw std::invalid_argument("correction mixer: source name " + quoted + " must be 1.." +
                                std::to_string(SourceName::kMaxLength) + " characters");
  }
  if (find_source(name)) throw std::invalid_argument("correction mixer: source " + quoted + " already added");
  if (count_ == kCapacity) {
    throw std::invalid_argument("correction mixer: cannot add " + quoted + ", all " + std::to_string(kCapacity) +
                                " slots are used");
  }
  slots_[count_].name = SourceName(name);
  return SourceId{count_++};
}

std::optional<SourceId> CorrectionMixer::find_source(std::string_view name) const {
  for (std::size_t i = 0; i < count_; ++i) {
    if (slots_[i].name == name) return SourceId{i};
  }
  return std::nullopt;
}

void CorrectionMixer::set_alive(SourceId id, bool alive) {
  if (known(id)) slots_[id.index].alive = alive;
}

void CorrectionMixer::set_enabled(SourceId id, bool enabled) {
  if (known(id)) slots_[id.index].enabled = enabled;
}

SubmitStatus CorrectionMixer::submit(const Correction& correction) {
  const auto id = find_source(correction.source.view());
  if (!id) {
    ++rejected_;
    return SubmitStatus::kUnknownSource;
  }
  return submit(*id, correction);
}

SubmitStatus CorrectionMixer::submit(SourceId id, const Correction& correction) {
  if (!known(id)) {
    ++rejected_;
    return SubmitStatus::kUnknownSource;
  }
  if (!all_finite(correction)) {
    ++rejected_;
    return SubmitStatus::kRejectedNonFinite;
  }
  Slot& slot = slots_[id.index];
  slot.delivered_value = to_components(correction);
  for (std::size_t k = 0; k < kCorrectionComponents; ++k) {
    slot.delivered_value[k] = std::clamp(slot.delivered_value[k], -source_limits_[k], source_limits_[k]);
  }
  slot.delivered = true;
  return SubmitStatus::kAccepted;
}

void CorrectionMixer::advance(Slot& slot, double decay) const {
  const bool live = slot.delivered && slot.alive && slot.enabled;
  CorrectionComponents target{};
  if (live) target = slot.delivered_value;
  for (std::size_t k = 0; k < kCorrectionComponents; ++k) {
    if (live != slot.was_live) slot.residual[k] = slot.contribution[k] - target[k];
    slot.residual[k] *= decay;
    slot.contribution[k] = target[k] + slot.residual[k];
  }
  const bool settled = max_abs(slot.residual) < kNegligible;
  if (settled) slot.residual.fill(0.0);
  if (live) {
    slot.state = settled ? SourceState::kLive : SourceState::kBlending;
  } else {
    if (settled) slot.contribution.fill(0.0);
    slot.state = settled ? SourceState::kInactive : SourceState::kDecaying;
  }
  slot.was_live = live;
  slot.delivered = false;
}

MixOutput CorrectionMixer::mix(double dt_s) {
  MixOutput out;
  out.time_step_rejected = !(std::isfinite(dt_s) && dt_s > 0.0);
  const double decay = out.time_step_rejected ? 1.0 : std::exp(-dt_s / config_.decay_time_constant_s);
  CorrectionComponents sum{};
  for (std::size_t i = 0; i < count_; ++i) {
    advance(slots_[i], decay);
    if (slots_[i].was_live) ++out.live_sources;
    for (std::size_t k = 0; k < kCorrectionComponents; ++k) sum[k] += slots_[i].contribution[k];
  }
  for (std::size_t k = 0; k < kCorrectionComponents; ++k) {
    const double clamped = std::clamp(sum[k], -sum_limits_[k], sum_limits_[k]);
    if (clamped != sum[k]) out.sum_saturated_mask |= static_cast<std::uint16_t>(1u << k);
    sum[k] = clamped;
  }
  out.sum = from_components(sum);
  out.sum.source = SourceName("mixer");
  return out;
}

Correction CorrectionMixer::contribution(SourceId id) const {
  if (!known(id)) return Correction{};
  Correction c = from_components(slots_[id.index].contribution);
  c.source = slots_[id.index].name;
  return c;
}

}  // namespace walk_control
