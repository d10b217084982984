#include "core/generate/partial_cages.hpp"

#include <unordered_map>

namespace cagekit {
namespace {

// Fills every non-member voxel not reachable from the grid border by face steps.
int fill_cavities(const VoxelFrame& frame, std::vector<uint8_t>& member) {
  const std::vector<uint8_t> reached = flood_from_border(frame, [&](int64_t id) { return !member[size_t(id)]; });
  int added = 0;
  for (size_t id = 0; id < member.size(); ++id)
    if (!member[id] && !reached[id]) {
      member[id] = 1;
      ++added;
    }
  return added;
}

// Face-connected components of the voxels of a 2x2x2 block whose bit in `set` is 1
// (voxel b = x + 2y + 4z; face neighbours differ in one bit). Returns the count and, in comp,
// each voxel's component (or -1).
int block_components(int set, int comp[8]) {
  int count = 0;
  for (int b = 0; b < 8; ++b) comp[b] = -1;
  for (int b = 0; b < 8; ++b) {
    if (!((set >> b) & 1) || comp[b] >= 0) continue;
    int stack[8], top = 0;
    stack[top++] = b;
    comp[b] = count;
    while (top) {
      const int c = stack[--top];
      for (int bit = 1; bit < 8; bit <<= 1) {
        const int nb = c ^ bit;
        if (((set >> nb) & 1) && comp[nb] < 0) {
          comp[nb] = count;
          stack[top++] = nb;
        }
      }
    }
    ++count;
  }
  return count;
}

// Grows `member` until the boundary of the voxel union is a 2-manifold: at every grid vertex,
// both the member voxels and the empty voxels of the surrounding 2x2x2 block must be
// face-connected within the block. An empty set split in pieces has all but its largest piece
// filled; a member set split in pieces (voxels touching only at an edge or a corner) gets the
// whole block filled. Only ever adds voxels, so the hull keeps enclosing what it enclosed.
int make_manifold(const VoxelFrame& frame, std::vector<uint8_t>& member) {
  int added = 0;
  const Eigen::Vector3i d = frame.dims;
  auto at = [&](int i, int j, int k) -> uint8_t {
    return frame.in_grid(i, j, k) ? member[size_t(frame.index(i, j, k))] : 0;
  };
  for (bool changed = true; changed;) {
    changed = false;
    // Grid vertex (i, j, k) is the corner shared by voxels (i-1..i, j-1..j, k-1..k).
    for (int k = 0; k <= d.z(); ++k)
      for (int j = 0; j <= d.y(); ++j)
        for (int i = 0; i <= d.x(); ++i) {
          int set = 0;
          for (int b = 0; b < 8; ++b)
            if (at(i - 1 + (b & 1), j - 1 + ((b >> 1) & 1), k - 1 + ((b >> 2) & 1))) set |= 1 << b;
          if (set == 0 || set == 255) continue;
          int comp_full[8], comp_empty[8];
          const int full = block_components(set, comp_full);
          const int empty = block_components(~set & 255, comp_empty);
          if (full <= 1 && empty <= 1) continue;
          int fill = 0;  // bits of the block to add
          if (empty > 1) {
            int size[8] = {0};
            for (int b = 0; b < 8; ++b)
              if (comp_empty[b] >= 0) ++size[comp_empty[b]];
            int keep = 0;
            for (int c = 1; c < empty; ++c)
              if (size[c] > size[keep]) keep = c;
            for (int b = 0; b < 8; ++b)
              if (comp_empty[b] >= 0 && comp_empty[b] != keep) fill |= 1 << b;
          } else {
            fill = ~set & 255;
          }
          for (int b = 0; b < 8; ++b) {
            if (!((fill >> b) & 1)) continue;
            const int vi = i - 1 + (b & 1), vj = j - 1 + ((b >> 1) & 1), vk = k - 1 + ((b >> 2) & 1);
            if (!frame.in_grid(vi, vj, vk)) continue;  // cannot happen: padding stays empty
            member[size_t(frame.index(vi, vj, vk))] = 1;
            ++added;
            changed = true;
          }
        }
  }
  return added;
}

// Outward quads between member and non-member voxels, two triangles each, shared corners.
Mesh voxel_boundary(const VoxelFrame& frame, const std::vector<uint8_t>& member) {
  Mesh hull;
  std::unordered_map<int64_t, int> corner_id;
  std::vector<Vec3> verts;
  std::vector<Eigen::Vector3i> tris;
  const int64_t cx = frame.dims.x() + 1, cy = frame.dims.y() + 1;
  auto corner = [&](const Eigen::Vector3i& c) {
    const int64_t key = c.x() + cx * (c.y() + cy * int64_t(c.z()));
    auto [it, inserted] = corner_id.emplace(key, int(verts.size()));
    if (inserted) verts.emplace_back(c.cast<double>());
    return it->second;
  };
  for (int64_t id = 0; id < frame.count(); ++id) {
    if (!member[size_t(id)]) continue;
    const Eigen::Vector3i c = frame.cell(id);
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        Eigen::Vector3i nb = c;
        nb[axis] += side ? 1 : -1;
        if (frame.in_grid(nb.x(), nb.y(), nb.z()) && member[size_t(frame.index(nb.x(), nb.y(), nb.z()))])
          continue;
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        Eigen::Vector3i base = c;
        base[axis] += side;
        Eigen::Vector3i q[4] = {base, base, base, base};
        q[1][u] += 1;
        q[2][u] += 1;
        q[2][v] += 1;
        q[3][v] += 1;
        int ids[4];
        for (int t = 0; t < 4; ++t) ids[t] = corner(q[t]);
        if (side) {  // +axis: (u, v) order is counter-clockwise seen from outside
          tris.emplace_back(ids[0], ids[1], ids[2]);
          tris.emplace_back(ids[0], ids[2], ids[3]);
        } else {
          tris.emplace_back(ids[0], ids[2], ids[1]);
          tris.emplace_back(ids[0], ids[3], ids[2]);
        }
      }
  }
  hull.V.resize(Eigen::Index(verts.size()), 3);
  for (size_t i = 0; i < verts.size(); ++i) hull.V.row(Eigen::Index(i)) = verts[i].transpose();
  hull.F.resize(Eigen::Index(tris.size()), 3);
  for (size_t i = 0; i < tris.size(); ++i) hull.F.row(Eigen::Index(i)) = tris[i].transpose();
  return hull;
}

Mesh transformed(const Mesh& m, const std::function<Vec3(const Vec3&)>& map) {
  Mesh out = m;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) out.V.row(i) = map(vertex(m, int(i))).transpose();
  return out;
}

}  // namespace

Mesh grid_to_world(const VoxelFrame& frame, const Mesh& grid_mesh) {
  return transformed(grid_mesh, [&](const Vec3& g) { return frame.to_world(g); });
}

Mesh world_to_grid(const VoxelFrame& frame, const Mesh& world_mesh) {
  return transformed(world_mesh, [&](const Vec3& p) { return frame.to_grid(p); });
}

Mesh world_to_box(const OrientedBox& box, const Mesh& world_mesh) {
  return transformed(world_mesh, [&](const Vec3& p) { return Vec3(box.axes.transpose() * (p - box.center)); });
}

Mesh box_to_world(const OrientedBox& box, const Mesh& box_mesh) {
  return transformed(box_mesh, [&](const Vec3& b) { return Vec3(box.center + box.axes * b); });
}

PartialCages build_partial_cages(const VoxelGrid& grid, const Decomposition& parts) {
  const VoxelFrame& frame = grid.frame;
  PartialCages cages;
  cages.hull_voxels.assign(size_t(frame.count()), 0);
  bool any = false;
  for (size_t id = 0; id < cages.hull_voxels.size(); ++id)
    if (parts.broad_part[id] >= 0) cages.hull_voxels[id] = 1, any = true;
  if (any) {
    cages.voxels_added_for_cavities = fill_cavities(frame, cages.hull_voxels);
    cages.voxels_added_for_manifold = make_manifold(frame, cages.hull_voxels);
    // Filling for manifoldness can close new cavities; fill them (never breaks manifoldness
    // because a filled cavity is enclosed by member voxels on all sides).
    cages.voxels_added_for_cavities += fill_cavities(frame, cages.hull_voxels);
    cages.voxel_hull = voxel_boundary(frame, cages.hull_voxels);
  }
  for (const OrientedBox& box : parts.narrow_boxes) {
    OrientedBox local;
    local.center = frame.to_grid(box.center);
    local.axes = frame.axes.transpose() * box.axes;
    local.half_extents = box.half_extents / frame.voxel_size;
    Mesh m = box_mesh(local, kBoxMarginVoxels);
    m.V = (m.V.array() * kBoxSnap).round() / kBoxSnap;
    cages.boxes.push_back(std::move(m));
  }
  return cages;
}

}  // namespace cagekit
