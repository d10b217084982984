// Voxel classification: surface, outer, inner (paper, section 3.1).
#pragma once
#include <algorithm>
#include <cmath>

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
// by triangle_overlaps_box with kOverlapTolerance, and that wanted(i, j, k) accepts (the others
// are not tested). A template: it runs for every triangle of a model at every candidate size.
// The same with the corners given in grid coordinates (frame.to_grid of the world corners).
template <class Visit, class Wanted>
void for_each_overlapped_voxel_in_grid(const VoxelFrame& frame, const Vec3& ga, const Vec3& gb, const Vec3& gc,
                                       const Visit& visit, const Wanted& wanted) {
  const Vec3 lo = ga.cwiseMin(gb).cwiseMin(gc), hi = ga.cwiseMax(gb).cwiseMax(gc);
  int i0[3], i1[3];
  for (int k = 0; k < 3; ++k) {
    i0[k] = std::max(0, int(std::floor(lo[k] - kOverlapTolerance)));
    i1[k] = std::min(frame.dims[k] - 1, int(std::floor(hi[k] + kOverlapTolerance)));
  }
  const bool single = i0[0] == i1[0] && i0[1] == i1[1] && i0[2] == i1[2];
  const Vec3 half = Vec3::Constant(0.5 + kOverlapTolerance);
  for (int k = i0[2]; k <= i1[2]; ++k)
    for (int j = i0[1]; j <= i1[1]; ++j)
      for (int i = i0[0]; i <= i1[0]; ++i)
        if (wanted(i, j, k) && (single || triangle_overlaps_box(ga, gb, gc, Vec3(i + 0.5, j + 0.5, k + 0.5), half)))
          visit(i, j, k);
}
template <class Visit, class Wanted>
void for_each_overlapped_voxel(const VoxelFrame& frame, const Vec3& a, const Vec3& b, const Vec3& c,
                               const Visit& visit, const Wanted& wanted) {
  for_each_overlapped_voxel_in_grid(frame, frame.to_grid(a), frame.to_grid(b), frame.to_grid(c), visit, wanted);
}
template <class Visit>
void for_each_overlapped_voxel(const VoxelFrame& frame, const Vec3& a, const Vec3& b, const Vec3& c, const Visit& visit) {
  for_each_overlapped_voxel(frame, a, b, c, visit, [](int, int, int) { return true; });
}

// frame.to_grid of every row (parallel): corners shared by several triangles transformed once.
Points grid_coordinates(const VoxelFrame& frame, const Points& world);

// Voxel of `frame` containing the world point p (clamped into the grid).
Eigen::Vector3i voxel_of_point(const VoxelFrame& frame, const Vec3& p);

// Surface voxels are all voxels a triangle overlaps, and those holding a loose vertex (a point
// cloud, or vertices no face uses); outer voxels are reached from the padding layer through non-surface voxels by
// face-adjacent (6-neighbourhood) steps; the rest are inner. Needs no watertight input: holes
// smaller than a voxel do not leak. Parallel over triangles (OpenMP).
VoxelGrid voxelize(const Mesh& model, const VoxelFrame& frame);

}  // namespace cagekit
