#pragma once
// FrameTree -> foxglove::FrameTransforms (walk/tf/*), stamped with the wall clock like the recorder's
// log times, so that Foxglove's 3D panel finds each transform at its place in the playback.
#include <vector>

#include "walk_interfaces/topics.hpp"
#include "walk_viz/frame_tree.hpp"

namespace walk_viz {

// Fills `out` (its sequence keeps its capacity from call to call).
void to_message(const std::vector<LinkTransform>& transforms, std::uint64_t wall_time_ns,
                foxglove::FrameTransforms& out);

}  // namespace walk_viz
