// The voxel grid laid over the model's PCA box (paper, section 3.1).
#pragma once
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.hpp"
#include "core/generate/oriented_box.hpp"

namespace cagekit {

// Largest grid (padding included) a frame may have: 2^24 voxels, 16 MiB of labels. Finer grids
// throw Error naming the size they would have.
constexpr int64_t kMaxVoxels = int64_t(1) << 24;

// Cubic voxels aligned with the axes of the model's PCA box, centred on the box, with one
// padding layer of voxels on each side that the model never touches.
struct VoxelFrame {
  Vec3 origin = Vec3::Zero();   // world position of the outer corner of voxel (0, 0, 0)
  Mat3 axes = Mat3::Identity(); // columns: grid axes i, j, k (the box axes)
  double voxel_size = 1.0;      // edge length, model units
  Eigen::Vector3i dims{0, 0, 0};// voxels along i, j, k, padding included

  // Grid coordinates in voxel units: voxel (i, j, k) spans [i, i+1] x [j, j+1] x [k, k+1].
  Vec3 to_grid(const Vec3& p) const { return axes.transpose() * (p - origin) / voxel_size; }
  Vec3 to_world(const Vec3& g) const { return origin + axes * (g * voxel_size); }
  int64_t count() const { return int64_t(dims.x()) * dims.y() * dims.z(); }
  int64_t index(int i, int j, int k) const { return i + int64_t(dims.x()) * (j + int64_t(dims.y()) * k); }
  Eigen::Vector3i cell(int64_t index) const;
  bool in_grid(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < dims.x() && j < dims.y() && k < dims.z();
  }
  // Voxels without padding, as the report's `grid`.
  Eigen::Vector3i interior_dims() const { return dims - Eigen::Vector3i::Constant(2); }
};

// A voxel size too small for the model: its grid would exceed kMaxVoxels. `what()` ends with
// advice for any caller; `grid` alone says what is wrong, for callers that name their own option.
struct GridCapError : Error {
  GridCapError(const std::string& grid, const std::string& advice) : Error(grid + "; " + advice), grid(grid) {}
  std::string grid;
};

// Frame of cubic voxels of edge `voxel_size` over `model_box`. Throws Error when voxel_size is
// not a positive finite number, GridCapError when the grid would exceed kMaxVoxels.
VoxelFrame make_voxel_frame(const OrientedBox& model_box, double voxel_size);

// Voxel size giving `resolution` voxels along the longest box axis. Throws Error if resolution < 1
// or the box is a single point.
double voxel_size_for_resolution(const OrientedBox& model_box, int resolution);

enum class VoxelClass : uint8_t { Outer = 0, Surface = 1, Inner = 2 };

struct VoxelGrid {
  VoxelFrame frame;
  std::vector<VoxelClass> label;  // frame.count() entries, indexed by frame.index
  int64_t count(VoxelClass c) const;
  VoxelClass at(int i, int j, int k) const { return label[size_t(frame.index(i, j, k))]; }
};

// The 26 (or, first 6, face) neighbour offsets of a voxel.
extern const int kNeighbourOffsets[26][3];

// The voxels reachable from the grid's border layer by face steps through voxels for which
// passable(id) holds (border voxels included when passable): 1 each, else 0.
template <class Passable>
std::vector<uint8_t> flood_from_border(const VoxelFrame& frame, Passable passable) {
  std::vector<uint8_t> reached(size_t(frame.count()), 0);
  std::vector<int64_t> stack;
  const Eigen::Vector3i d = frame.dims;
  auto push = [&](int i, int j, int k) {
    const int64_t id = frame.index(i, j, k);
    if (!reached[size_t(id)] && passable(id)) {
      reached[size_t(id)] = 1;
      stack.push_back(id);
    }
  };
  for (int k = 0; k < d.z(); ++k)
    for (int j = 0; j < d.y(); ++j)
      for (int i = 0; i < d.x(); ++i)
        if (i == 0 || j == 0 || k == 0 || i == d.x() - 1 || j == d.y() - 1 || k == d.z() - 1) push(i, j, k);
  while (!stack.empty()) {
    const Eigen::Vector3i c = frame.cell(stack.back());
    stack.pop_back();
    for (int n = 0; n < 6; ++n) {
      const int i = c.x() + kNeighbourOffsets[n][0], j = c.y() + kNeighbourOffsets[n][1],
                k = c.z() + kNeighbourOffsets[n][2];
      if (frame.in_grid(i, j, k)) push(i, j, k);
    }
  }
  return reached;
}

}  // namespace cagekit
