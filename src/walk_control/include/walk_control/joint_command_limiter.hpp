#pragma once

#include <array>
#include <cstdint>

namespace walk_control {

inline constexpr std::size_t kJointCount = 12;  ///< docs/conventions.md order: right leg 0-5, left 6-11
using JointVector = std::array<double, kJointCount>;

struct JointLimits {
  JointVector position_min_rad{};
  JointVector position_max_rad{};
  JointVector velocity_max_rad_per_s{};
};

enum class LimiterStatus {
  kOk,                 ///< target used (possibly clamped, see the masks)
  kRejectedNonFinite,  ///< a target or dt was NaN/inf: previous command held
  kNotInitialized,     ///< reset() not called yet: no command exists to hold or rate-limit from
};

struct LimiterOutput {
  JointVector command_rad{};
  LimiterStatus status = LimiterStatus::kOk;
  std::uint16_t position_clamped_mask = 0;  ///< bit j: joint j was clamped to its position range
  std::uint16_t rate_limited_mask = 0;      ///< bit j: joint j was slowed to its velocity limit
  int first_bad_joint = -1;                 ///< on kRejectedNonFinite: the first non-finite target (-1: dt)
};

struct LimiterCounters {
  std::uint64_t ticks = 0;
  std::uint64_t rejected_non_finite = 0;
  std::uint64_t position_clamps = 0;  ///< joint-ticks clamped
  std::uint64_t rate_limits = 0;      ///< joint-ticks rate-limited
};

/// Last safety stage of the joint commander: the IK's joint targets are refused whole if any is NaN/inf
/// (the previous command is held: a safe output on a fault), else each joint is clamped to its position
/// range and then moved toward it by at most velocity_max * dt from the previous command.
/// reset() from the measured joint positions on activation, so the first command does not jump.
class JointCommandLimiter {
 public:
  /// Throws std::invalid_argument naming the first bad joint (min > max, non-finite, velocity <= 0).
  explicit JointCommandLimiter(const JointLimits& limits);

  void reset(const JointVector& measured_rad);
  LimiterOutput limit(const JointVector& target_rad, double dt_s);

  const LimiterCounters& counters() const { return counters_; }
  const JointLimits& limits() const { return limits_; }
  bool initialized() const { return initialized_; }

 private:
  JointLimits limits_;
  JointVector previous_rad_{};
  bool initialized_ = false;
  LimiterCounters counters_{};
};

}  // namespace walk_control
