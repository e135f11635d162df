#pragma once
// Picking fields of a flattened message by path (walkctl echo --field PATH): PATH selects the cell
// named PATH and every cell below it (PATH.x, PATH[i]), so `imu.orientation` gives its four
// components and `joint_position` the whole array. An item index may also be written dotted, as
// other tools do: `joint_position.3` is `joint_position[3]`, `feet.0.ankle_dz` is `feet[0].ankle_dz`.
#include <cstddef>
#include <string>
#include <vector>

#include "walk_fields/field_walker.hpp"

namespace walk::fields {

// The walker's spelling of `path`: a dotted index becomes [i]; a leading '.' or '/' is dropped.
std::string canonical_path(const std::string& path);
// Whether `selector` (canonical) selects the cell at `cell_path`.
bool selects(const std::string& selector, const std::string& cell_path);
// The cells of `row` that `path` selects, in order; none when the path names no field of the row.
FlatRow select_fields(const FlatRow& row, const std::string& path);
// What to offer instead of a path that selects nothing: the fields one level below the longest part
// of it that does name fields (the top-level fields when no part does), at most `limit` of them.
std::vector<std::string> nearby_fields(const FlatRow& row, const std::string& path, std::size_t limit = 8);

}  // namespace walk::fields
