#include "core/generate/voxel_grid.hpp"

#include <cmath>
#include <sstream>

namespace cagekit {

const int kNeighbourOffsets[26][3] = {
    {-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1},
    {-1, -1, 0}, {-1, 1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 0, -1}, {-1, 0, 1},
    {1, 0, -1}, {1, 0, 1}, {0, -1, -1}, {0, -1, 1}, {0, 1, -1}, {0, 1, 1},
    {-1, -1, -1}, {-1, -1, 1}, {-1, 1, -1}, {-1, 1, 1}, {1, -1, -1}, {1, -1, 1},
    {1, 1, -1}, {1, 1, 1}};

Eigen::Vector3i VoxelFrame::cell(int64_t index) const {
  const int i = int(index % dims.x());
  const int64_t rest = index / dims.x();
  return {i, int(rest % dims.y()), int(rest / dims.y())};
}

VoxelFrame make_voxel_frame(const OrientedBox& box, double voxel_size) {
  if (!(voxel_size > 0.0) || !std::isfinite(voxel_size)) {
    std::ostringstream msg;
    msg << "voxel size must be a positive number (got " << voxel_size << ")";
    throw Error(msg.str());
  }
  VoxelFrame frame;
  frame.axes = box.axes;
  frame.voxel_size = voxel_size;
  Vec3 interior;
  for (int k = 0; k < 3; ++k) {
    // The interior strictly exceeds the box (by at least 0.5% of a voxel on each side).
    const double n = std::ceil(2.0 * box.half_extents[k] / voxel_size + 0.01);
    if (n > double(kMaxVoxels)) interior[k] = double(kMaxVoxels);
    else interior[k] = std::max(1.0, n);
  }
  const double total = (interior.array() + 2.0).prod();
  if (total > double(kMaxVoxels)) {
    std::ostringstream msg;
    msg << "voxel size " << voxel_size << " would need a " << interior[0] << " x " << interior[1]
        << " x " << interior[2] << " grid (" << total << " voxels, more than the cap of "
        << kMaxVoxels << ")";
    throw GridCapError(msg.str(), "choose a larger voxel size or a lower resolution");
  }
  for (int k = 0; k < 3; ++k) frame.dims[k] = int(interior[k]) + 2;
  frame.origin = box.center - box.axes * (0.5 * voxel_size * (interior.array() + 2.0)).matrix();
  return frame;
}

double voxel_size_for_resolution(const OrientedBox& box, int resolution) {
  if (resolution < 1)
    throw Error("resolution must be at least 1 voxel along the longest axis (got " +
                std::to_string(resolution) + ")");
  const double longest = 2.0 * box.half_extents.maxCoeff();
  if (!(longest > 0.0)) throw Error("the model is a single point: it has no extent to voxelize");
  // Not longest / resolution: the interior strictly exceeds the box (make_voxel_frame), so that
  // size gave resolution + 1 voxels. A voxel 2% of itself larger leaves room for the margin.
  return longest / (resolution - 0.02);
}

int64_t VoxelGrid::count(VoxelClass c) const {
  int64_t n = 0;
  for (VoxelClass l : label) n += (l == c);
  return n;
}

}  // namespace cagekit
