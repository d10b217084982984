#include "core/generate/voxelize.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace cagekit {
namespace {

// Projections of the triangle and of the box onto `axis` must overlap.
inline bool overlap_on_axis(const Vec3& axis, const Vec3& v0, const Vec3& v1, const Vec3& v2,
                            const Vec3& half) {
  const double p0 = axis.dot(v0), p1 = axis.dot(v1), p2 = axis.dot(v2);
  const double r = half.x() * std::abs(axis.x()) + half.y() * std::abs(axis.y()) +
                   half.z() * std::abs(axis.z());
  const double lo = std::min({p0, p1, p2}), hi = std::max({p0, p1, p2});
  return !(lo > r || hi < -r);
}

}  // namespace

bool triangle_overlaps_box(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& center,
                           const Vec3& half) {
  const Vec3 v0 = a - center, v1 = b - center, v2 = c - center;
  // 1. The box's face normals.
  for (int k = 0; k < 3; ++k) {
    const double lo = std::min({v0[k], v1[k], v2[k]}), hi = std::max({v0[k], v1[k], v2[k]});
    if (lo > half[k] || hi < -half[k]) return false;
  }
  const Vec3 e0 = v1 - v0, e1 = v2 - v1, e2 = v0 - v2;
  // 2. The triangle's normal.
  const Vec3 n = e0.cross(e1);
  if (n.squaredNorm() > 0 && !overlap_on_axis(n, v0, v1, v2, half)) return false;
  // 3. Cross products of the edges with the box axes.
  const std::array<Vec3, 3> edges{e0, e1, e2};
  for (const Vec3& e : edges)
    for (int k = 0; k < 3; ++k) {
      const Vec3 axis = e.cross(Vec3::Unit(k));
      if (axis.squaredNorm() > 1e-30 && !overlap_on_axis(axis, v0, v1, v2, half)) return false;
    }
  return true;
}

Points grid_coordinates(const VoxelFrame& frame, const Points& world) {
  Points grid(world.rows(), 3);
#pragma omp parallel for schedule(static)
  for (Eigen::Index v = 0; v < world.rows(); ++v) grid.row(v) = frame.to_grid(world.row(v).transpose()).transpose();
  return grid;
}

Eigen::Vector3i voxel_of_point(const VoxelFrame& frame, const Vec3& p) {
  const Vec3 g = frame.to_grid(p);
  Eigen::Vector3i v;
  for (int k = 0; k < 3; ++k) v[k] = std::clamp(int(std::floor(g[k])), 0, frame.dims[k] - 1);
  return v;
}

VoxelGrid voxelize(const Mesh& model, const VoxelFrame& frame) {
  VoxelGrid grid;
  grid.frame = frame;
  grid.label.assign(size_t(frame.count()), VoxelClass::Outer);
  auto* label = reinterpret_cast<uint8_t*>(grid.label.data());
  const uint8_t surface = uint8_t(VoxelClass::Surface);

  if (model.F.rows() > 0) {
    const Eigen::Index nf = model.F.rows();
    const Points g = grid_coordinates(frame, model.V);
    auto at = [&](Eigen::Index f, int k) -> Vec3 { return g.row(model.F(f, k)).transpose(); };
#pragma omp parallel for schedule(dynamic, 4096)
    for (Eigen::Index f = 0; f < nf; ++f) {
      for_each_overlapped_voxel_in_grid(
          frame, at(f, 0), at(f, 1), at(f, 2),
          [&](int i, int j, int k) {
            const int64_t id = frame.index(i, j, k);
#pragma omp atomic write
            label[id] = surface;
          },
          [](int, int, int) { return true; });
    }
  }
  // Loose points (a point cloud, or stray vertices): the voxel holding each point, and its
  // neighbours when the point lies on their shared boundary (within the overlap tolerance).
  for (int v : loose_vertices(model)) {
    const Vec3 p = vertex(model, v);
    for_each_overlapped_voxel(frame, p, p, p, [&](int i, int j, int k) { label[frame.index(i, j, k)] = surface; });
  }

  // Flood the outside from the padding layer, 6-neighbourhood, through non-surface voxels.
  const std::vector<uint8_t> reached = flood_from_border(frame, [&](int64_t id) { return label[size_t(id)] != surface; });
  for (size_t id = 0; id < grid.label.size(); ++id)
    if (label[id] != surface && !reached[id]) grid.label[id] = VoxelClass::Inner;
  return grid;
}

}  // namespace cagekit
