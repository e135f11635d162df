#include "transform_message.hpp"

#include "walk_runtime/wall_clock.hpp"

namespace walk_viz {

void to_message(const std::vector<LinkTransform>& transforms, std::uint64_t wall_time_ns,
                foxglove::FrameTransforms& out) {
  const foxglove::Time stamp = walk::runtime::foxglove_time(wall_time_ns);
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
