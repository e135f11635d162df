#include "walk_planner/force_split.hpp"

#include <algorithm>

namespace walk_planner {

VerticalForces ForceSplit::split(const Eigen::Vector2d& zmp_xy, const Eigen::Vector2d& left_ankle_xy,
                                 const Eigen::Vector2d& right_ankle_xy, Support support) const {
  double share = 0.5;
  if (support == Support::kLeftFoot) {
    share = 1.0;
  } else if (support == Support::kRightFoot) {
    share = 0.0;
  } else {
    const Eigen::Vector2d right_to_left = left_ankle_xy - right_ankle_xy;
    const double length_sq = right_to_left.squaredNorm();
    // Coincident ankles cannot happen with a valid plan (width >= the sole width); keep an even split then.
    if (length_sq > 1e-12) {
      share = std::clamp((zmp_xy - right_ankle_xy).dot(right_to_left) / length_sq, 0.0, 1.0);
    }
  }
  VerticalForces forces;
  forces.left_share = share;
  forces.left_n = share * weight_n_;
  forces.right_n = (1.0 - share) * weight_n_;
  return forces;
}

}  // namespace walk_planner
