// Voxel classification: surface, outer, inner (paper, section 3.1).
#pragma once
#include <functional>

#include "core/generate/voxel_grid.hpp"

namespace cagekit {

// Tolerance of the overlap test in voxel units: boxes are closed and grown by this much, so a
// triangle touching a voxel's face, edge or corner marks both voxels that share it.
constexpr double kOverlapTolerance = 1e-6;

// Conservative triangle / axis-aligned box overlap (separating axis test, Akenine-Moeller).
// All in grid coordinates; `half` is the box half size per axis.
bool triangle_overlaps_box(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& center,
                           const Vec3& half);

// Calls visit(i, j, k) for every voxel of `frame` that the triangle (world coordinates) overlaps
// by triangle_overlaps_box with kOverlapTolerance; with `wanted`, only for voxels it accepts
// (the others are not tested).
void for_each_overlapped_voxel(const VoxelFrame& frame, const Vec3& a, const Vec3& b, const Vec3& c,
                               const std::function<void(int, int, int)>& visit,
                               const std::function<bool(int, int, int)>& wanted = nullptr);

// Voxel of `frame` containing the world point p (clamped into the grid).
Eigen::Vector3i voxel_of_point(const VoxelFrame& frame, const Vec3& p);

// Surface voxels are all voxels a triangle overlaps, and those holding a loose vertex (a point
// cloud, or vertices no face uses); outer voxels are reached from the padding layer through non-surface voxels by
// face-adjacent (6-neighbourhood) steps; the rest are inner. Needs no watertight input: holes
// smaller than a voxel do not leak. Parallel over triangles (OpenMP).
VoxelGrid voxelize(const Mesh& model, const VoxelFrame& frame);

}  // namespace cagekit
