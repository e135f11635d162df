#pragma once
// The unit of work between the feedback layers and the joint commander: what one source (one controller
// process) adds to the planned ankle poses and CoM this tick.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string_view>

#include "walk_control/foot.hpp"

namespace walk_control {

/// Fixed-capacity source name (no allocation when copied in the loop). Longer names are truncated; the
/// mixer refuses to register names that would be.
class SourceName {
 public:
  static constexpr std::size_t kMaxLength = 31;

  SourceName() = default;
  SourceName(std::string_view name);  // NOLINT(google-explicit-constructor): names read like strings
  SourceName(const char* name) : SourceName(std::string_view(name)) {}  // NOLINT(google-explicit-constructor)

  std::string_view view() const { return std::string_view(chars_.data(), length_); }
  bool operator==(std::string_view other) const { return view() == other; }

 private:
  std::array<char, kMaxLength + 1> chars_{};
  std::size_t length_ = 0;
};

struct FootCorrection {
  double ankle_dz_m = 0.0;   ///< added to the planned ankle height (world z)
  double d_pitch_rad = 0.0;  ///< added to the planned ankle pitch
  double d_roll_rad = 0.0;   ///< added to the planned ankle roll
  double ankle_dx_m = 0.0;   ///< added to the planned ankle position (world x): a foothold moved
  double ankle_dy_m = 0.0;   ///< added to the planned ankle position (world y)
};

struct Correction {
  PerFoot<FootCorrection> foot{};
  Eigen::Vector3d com_offset_m{Eigen::Vector3d::Zero()};  ///< added to the planned CoM (world)
  SourceName source;
};

/// The thirteen numbers of a Correction, flat, for component-wise arithmetic
/// (right dz, pitch, roll, left dz, pitch, roll, CoM x, y, z, right dx, dy, left dx, dy).
inline constexpr std::size_t kCorrectionComponents = 13;
using CorrectionComponents = std::array<double, kCorrectionComponents>;

CorrectionComponents to_components(const Correction& correction);
/// The source name is left empty.
Correction from_components(const CorrectionComponents& components);
bool all_finite(const Correction& correction);

/// Symmetric per-component magnitude limits [m, rad].
struct CorrectionLimits {
  double ankle_dz_m = 0.05;
  double d_pitch_rad = 0.3;
  double d_roll_rad = 0.3;
  Eigen::Vector3d com_offset_m{0.1, 0.06, 0.05};
  double ankle_dxy_m = 0.1;  ///< per axis

  CorrectionComponents as_components() const;
};

}  // namespace walk_control
