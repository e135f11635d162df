#include "walk_control/bump_corner_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace walk_control {

using bump_layout::kCornerCount;
using bump_layout::PerCorner;

namespace {
// One jump (a corner leaving the ground in a tick) adds at most this to the jitter average: noise is
// many moderate jumps, not one large one.
constexpr double kMaxCurvatureM = 0.003;
}  // namespace

const char* to_string(CornerFault fault) {
  switch (fault) {
    case CornerFault::kFrozen: return "frozen";
    case CornerFault::kNoisy: return "noisy";
    case CornerFault::kDropping: return "dropping out";
    case CornerFault::kNone: break;
  }
  return "ok";
}

CornerScreen BumpCornerMonitor::screen(const BumpReading& raw, double dt_s) {
  PerCorner<bool> usable{};
  for (std::size_t c = 0; c < kCornerCount; ++c) usable[c] = raw.valid[c] && std::isfinite(raw.compression_m[c]);
  if (!started_) {
    for (std::size_t c = 0; c < kCornerCount; ++c) last_m_[c] = anchor_m_[c] = usable[c] ? raw.compression_m[c] : 0.0;
    started_ = true;
  }
  const double dt = std::isfinite(dt_s) && dt_s > 0.0 ? dt_s : 0.0;
  for (std::size_t c = 0; c < kCornerCount; ++c) {
    // The second difference: a corner moving steadily (a landing) has little, noise has much.
    const double step = usable[c] ? raw.compression_m[c] - last_m_[c] : 0.0;
    curvature_m_[c] = usable[c] && last_usable_[c] ? std::abs(step - last_step_m_[c]) : 0.0;
    step_m_[c] = std::abs(step);
    last_step_m_[c] = step;
  }
  track_moves(raw, usable);
  CornerScreen out;
  out.reading = raw;
  out.trusted = 0;
  for (std::size_t c = 0; c < kCornerCount; ++c) {
    fault_[c] = judge(c, raw, usable, dt);
    out.fault[c] = fault_[c];
    if (fault_[c] == CornerFault::kNone) {
      ++out.trusted;
    } else {
      out.reading.valid[c] = false;
    }
  }
  for (std::size_t c = 0; c < kCornerCount; ++c) {
    if (usable[c]) last_m_[c] = raw.compression_m[c];
    last_usable_[c] = usable[c];
  }
  out.usable = out.trusted >= config_.min_trusted;
  return out;
}

void BumpCornerMonitor::track_moves(const BumpReading& raw, const PerCorner<bool>& usable) {
  for (std::size_t c = 0; c < kCornerCount; ++c) {
    if (!usable[c]) continue;
    if (std::abs(raw.compression_m[c] - anchor_m_[c]) >= config_.move_m) {
      anchor_m_[c] = raw.compression_m[c];
      ++moves_[c];
    }
    if (raw.compression_m[c] != last_m_[c]) moves_at_change_[c] = moves_;  // any change: not frozen
  }
}

bool BumpCornerMonitor::others_disagree_since_change(std::size_t corner, const BumpReading& raw,
                                                     const PerCorner<bool>& usable) const {
  int witnesses = 0;
  for (std::size_t o = 0; o < kCornerCount; ++o) {
    if (o == corner || fault_[o] != CornerFault::kNone) continue;  // only trusted corners testify
    const bool disagrees = usable[o] && std::abs(raw.compression_m[o] - raw.compression_m[corner]) >= config_.move_m;
    if (!disagrees || moves_[o] <= moves_at_change_[corner][o]) return false;
    ++witnesses;
  }
  return witnesses >= 2;
}

CornerFault BumpCornerMonitor::judge(std::size_t c, const BumpReading& raw, const PerCorner<bool>& usable,
                                     double dt_s) {
  const double a_drop = std::min(1.0, dt_s / config_.dropout_tau_s);
  invalid_share_[c] += a_drop * ((usable[c] ? 0.0 : 1.0) - invalid_share_[c]);
  bool others_still = true;
  for (std::size_t o = 0; o < kCornerCount; ++o) {
    const bool trusted = fault_[o] == CornerFault::kNone;
    if (o != c && trusted && (!usable[o] || step_m_[o] > config_.still_m)) others_still = false;
  }
  if (usable[c] && last_usable_[c] && others_still)
    jitter_m_[c] +=
        std::min(1.0, dt_s / config_.jitter_tau_s) * (std::min(curvature_m_[c], kMaxCurvatureM) - jitter_m_[c]);
  const bool unchanged = !usable[c] || raw.compression_m[c] == last_m_[c];  // a dropped tick proves nothing
  if (unchanged && usable[c] && others_disagree_since_change(c, raw, usable)) {
    confirm_s_[c] += dt_s;
  } else if (!unchanged || confirm_s_[c] < config_.frozen_confirm_s) {
    confirm_s_[c] = 0.0;  // once confirmed, a verdict stands until the corner itself changes
  }

  const CornerFault was = fault_[c];
  const double drop_limit = was == CornerFault::kDropping ? config_.dropping_clear : config_.dropping_above;
  if (invalid_share_[c] > drop_limit) return CornerFault::kDropping;
  const double jitter_limit = was == CornerFault::kNoisy ? config_.noisy_clear_m : config_.noisy_above_m;
  if (jitter_m_[c] > jitter_limit) return CornerFault::kNoisy;
  if (confirm_s_[c] >= config_.frozen_confirm_s) return CornerFault::kFrozen;
  return CornerFault::kNone;
}

BumpEstimate screened_estimate(const BumpGeometry& geometry, const CornerScreen& screen) {
  BumpEstimate estimate = geometry.estimate(screen.reading);
  if (!screen.usable) {
    estimate.height_valid = false;
    estimate.plane_valid = false;
    estimate.plane_is_bound = false;
  }
  return estimate;
}

}  // namespace walk_control
