// Partial cages: the voxel hull of the broad parts and one box per narrow part (paper, 3.3).
#pragma once
#include <vector>

#include "core/generate/decompose.hpp"
#include "core/generate/voxel_grid.hpp"

namespace cagekit {

struct PartialCages {
  // Every mesh is closed, 2-manifold, outward oriented and in grid coordinates (voxel units,
  // VoxelFrame::to_grid), where hull vertices are exact integers and coplanar faces stay exact.
  Mesh voxel_hull;                // boundary of hull_voxels; empty when there is no broad part
  std::vector<Mesh> boxes;        // narrow-part boxes grown by box_margin voxels
  std::vector<uint8_t> hull_voxels;  // per voxel: 1 if inside the hull (broad voxels, cavities
                                     // filled, voxels added for manifoldness)
  int voxels_added_for_manifold = 0;
  int voxels_added_for_cavities = 0;
};

// Margin added to every narrow box, in voxels: turns contact with the model into containment.
constexpr double kBoxMarginVoxels = 0.02;
// Box corners are rounded to multiples of 1 / kBoxSnap voxel (moving a face by at most 0.00085
// voxel, well inside the margin): short exact coordinates keep the exact union's arithmetic
// cheap where its floating-point filters fail.
constexpr double kBoxSnap = 1024.0;

PartialCages build_partial_cages(const VoxelGrid& grid, const Decomposition& parts);

// The mesh mapped from grid coordinates of `frame` to world coordinates.
Mesh grid_to_world(const VoxelFrame& frame, const Mesh& grid_mesh);
// The mesh mapped from world coordinates to grid coordinates of `frame`.
Mesh world_to_grid(const VoxelFrame& frame, const Mesh& world_mesh);

// Box coordinates: axes^T (p - center) of the model box `box`, the box's own frame. A rotated
// or moved model has the same box coordinates but for rounding.
Mesh world_to_box(const OrientedBox& box, const Mesh& world_mesh);
Mesh box_to_world(const OrientedBox& box, const Mesh& box_mesh);

}  // namespace cagekit
