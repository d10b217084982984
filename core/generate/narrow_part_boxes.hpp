// Boxes of the narrow parts (paper, section 3.2), with loose parts split.
#pragma once
#include <vector>

#include "core/generate/oriented_box.hpp"
#include "core/generate/voxel_grid.hpp"

namespace cagekit {

// Bounds each narrow part by the PCA box of every vertex of every triangle that overlaps one of
// its voxels (and of the loose vertices in them), so every such triangle lies in the box.
// One addition to the paper: a part whose box holds more than `max_box_to_voxels` times the
// volume of its voxels (an L, a fork: several limbs joined by surface voxels) is split in two at
// the median of its voxel centres along the box's longest axis, each half into its 26-connected
// pieces, loosest first, while a piece has at least `min_split_voxels` voxels and the part
// count stays within `max_parts` (each box adds to the union's cost). Each piece keeps the rule
// above. A part with more than `long_triangle_share` of triangles longer than a voxel is split
// only where the pieces' boxes hold at most `max_split_volume` of its box: pieces of a part made
// of large triangles (a CAD model's faces) share those triangles and get nearly the same boxes,
// whose almost coplanar faces make the exact union very slow; a model stretched along one axis
// has longer triangles, but its loose parts still split into much smaller boxes.
// narrow_part: per voxel of `frame`, the part (-1: none), renumbered in place; returns one box
// per part, in part order.
struct NarrowSplitOptions {
  double max_box_to_voxels = 1.0;  // split while box volume > this * voxel volume of the part
  int min_split_voxels = 8;        // smaller parts are never split
  int max_parts = 16;              // no split that would make more parts than this
  double long_triangle_share = 0.1;  // parts with more triangles longer than a voxel ...
  double max_split_volume = 0.8;     // ... split only when their pieces' boxes hold this share
};
std::vector<OrientedBox> narrow_part_boxes(const Mesh& model, const VoxelFrame& frame,
                                           std::vector<int>& narrow_part, int& narrow_parts,
                                           const NarrowSplitOptions& options = {});

}  // namespace cagekit
