#include "walk_control/correction.hpp"

#include <algorithm>
#include <cmath>

namespace walk_control {

SourceName::SourceName(std::string_view name) : length_(std::min(name.size(), kMaxLength)) {
  std::copy_n(name.data(), length_, chars_.data());
  chars_[length_] = '\0';
}

CorrectionComponents to_components(const Correction& c) {
  const FootCorrection& r = c.foot[index(Foot::kRight)];
  const FootCorrection& l = c.foot[index(Foot::kLeft)];
  return {r.ankle_dz_m, r.d_pitch_rad,      r.d_roll_rad,       l.ankle_dz_m,       l.d_pitch_rad,
          l.d_roll_rad, c.com_offset_m.x(), c.com_offset_m.y(), c.com_offset_m.z(), r.ankle_dx_m,
          r.ankle_dy_m, l.ankle_dx_m,       l.ankle_dy_m};
}

Correction from_components(const CorrectionComponents& k) {
  Correction c;
  c.foot[index(Foot::kRight)] = {k[0], k[1], k[2], k[9], k[10]};
  c.foot[index(Foot::kLeft)] = {k[3], k[4], k[5], k[11], k[12]};
  c.com_offset_m = Eigen::Vector3d(k[6], k[7], k[8]);
  return c;
}

bool all_finite(const Correction& correction) {
  const CorrectionComponents k = to_components(correction);
  return std::all_of(k.begin(), k.end(), [](double v) { return std::isfinite(v); });
}

CorrectionComponents CorrectionLimits::as_components() const {
  return {ankle_dz_m,       d_pitch_rad,      d_roll_rad,  ankle_dz_m,  d_pitch_rad, d_roll_rad, com_offset_m.x(),
          com_offset_m.y(), com_offset_m.z(), ankle_dxy_m, ankle_dxy_m, ankle_dxy_m, ankle_dxy_m};
}

}  // namespace walk_control
