#include "transform_message.hpp"

namespace walk_viz {

void to_message(const std::vector<LinkTransform>& transforms, std::uint64_t wall_time_ns,
                foxglove::FrameTransforms& out) {
  constexpr std::uint64_t kNanosecondsPerSecond = 1000000000ULL;
  foxglove::Time stamp;
  stamp.sec(static_cast<std::uint32_t>(wall_time_ns / kNanosecondsPerSecond));
  stamp.nsec(static_cast<std::uint32_t>(wall_time_ns % kNanosecondsPerSecond));
  out.transforms().resize(transforms.size());
  for (std::size_t i = 0; i < transforms.size(); ++i) {
    const LinkTransform& in = transforms[i];
    foxglove::FrameTransform& t = out.transforms()[i];
    t.timestamp(stamp);
    t.parent_frame_id(in.parent_frame);
    t.child_frame_id(in.child_frame);
    const Eigen::Vector3d p = in.parent_T_child.translation();
    t.translation().x(p.x());
    t.translation().y(p.y());
    t.translation().z(p.z());
    const Eigen::Quaterniond q(in.parent_T_child.rotation());
    t.rotation().x(q.x());
    t.rotation().y(q.y());
    t.rotation().z(q.z());
    t.rotation().w(q.w());
  }
}

}  // namespace walk_viz
