#include "core/generate/decompose.hpp"

#include <numeric>

#include "core/generate/narrow_part_boxes.hpp"
#include "core/generate/voxelize.hpp"

namespace cagekit {
namespace {

// Labels the 26-connected components of voxels for which `member(id)` holds; returns the count.
template <class Member>
int label_components(const VoxelFrame& frame, Member member, std::vector<int>& component) {
  int count = 0;
  std::vector<int64_t> stack;
  for (int64_t seed = 0; seed < frame.count(); ++seed) {
    if (component[seed] >= 0 || !member(seed)) continue;
    component[seed] = count;
    stack.push_back(seed);
    while (!stack.empty()) {
      const Eigen::Vector3i c = frame.cell(stack.back());
      stack.pop_back();
      for (const auto& o : kNeighbourOffsets) {
        const int i = c.x() + o[0], j = c.y() + o[1], k = c.z() + o[2];
        if (!frame.in_grid(i, j, k)) continue;
        const int64_t id = frame.index(i, j, k);
        if (component[id] < 0 && member(id)) {
          component[id] = count;
          stack.push_back(id);
        }
      }
    }
    ++count;
  }
  return count;
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(size_t(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

}  // namespace

Decomposition decompose(const Mesh& model, const VoxelGrid& grid) {
  const VoxelFrame& frame = grid.frame;
  const size_t n = size_t(frame.count());
  Decomposition d;
  d.inner_group.assign(n, -1);
  d.broad_part.assign(n, -1);
  d.narrow_part.assign(n, -1);
  auto is = [&](int64_t id, VoxelClass c) { return grid.label[size_t(id)] == c; };

  d.inner_groups = label_components(frame, [&](int64_t id) { return is(id, VoxelClass::Inner); },
                                    d.inner_group);

  // Dilation: a surface voxel joins every group it touches; groups sharing one are merged.
  UnionFind groups(d.inner_groups);
  std::vector<int> touched(n, -1);  // a group a surface voxel touches
  for (int64_t id = 0; id < frame.count(); ++id) {
    if (!is(id, VoxelClass::Surface)) continue;
    const Eigen::Vector3i c = frame.cell(id);
    for (const auto& o : kNeighbourOffsets) {
      const int i = c.x() + o[0], j = c.y() + o[1], k = c.z() + o[2];
      if (!frame.in_grid(i, j, k)) continue;
      const int g = d.inner_group[size_t(frame.index(i, j, k))];
      if (g < 0) continue;
      if (touched[id] < 0) touched[id] = g;
      else groups.unite(touched[id], g);
    }
  }
  std::vector<int> part_of_root(size_t(d.inner_groups), -1);
  auto broad_id = [&](int group) {
    int& p = part_of_root[size_t(groups.find(group))];
    if (p < 0) p = d.broad_parts++;
    return p;
  };
  for (size_t id = 0; id < n; ++id) {
    if (d.inner_group[id] >= 0) d.broad_part[id] = broad_id(d.inner_group[id]);
    else if (touched[id] >= 0) d.broad_part[id] = broad_id(touched[id]);
  }

  std::vector<int> candidate(n, -1);
  const int candidates = label_components(
      frame, [&](int64_t id) { return is(id, VoxelClass::Surface) && d.broad_part[size_t(id)] < 0; },
      candidate);
  // Shell remnants: candidates whose every voxel touches a broad voxel join a broad part.
  std::vector<int> joins(size_t(candidates), -1);   // broad part a candidate touches first
  std::vector<uint8_t> remnant(size_t(candidates), 1);
  for (int64_t id = 0; id < frame.count(); ++id) {
    const int c = candidate[size_t(id)];
    if (c < 0 || !remnant[size_t(c)]) continue;
    const Eigen::Vector3i cell = frame.cell(id);
    int touched_part = -1;
    for (const auto& o : kNeighbourOffsets) {
      const int i = cell.x() + o[0], j = cell.y() + o[1], k = cell.z() + o[2];
      if (frame.in_grid(i, j, k) && d.broad_part[size_t(frame.index(i, j, k))] >= 0) {
        touched_part = d.broad_part[size_t(frame.index(i, j, k))];
        break;
      }
    }
    if (touched_part < 0) remnant[size_t(c)] = 0;
    else if (joins[size_t(c)] < 0) joins[size_t(c)] = touched_part;
  }
  std::vector<int> narrow_id(size_t(candidates), -1);
  for (int c = 0; c < candidates; ++c) {
    if (remnant[size_t(c)]) ++d.absorbed_parts;
    else narrow_id[size_t(c)] = d.narrow_parts++;
  }
  for (size_t id = 0; id < n; ++id) {
    const int c = candidate[id];
    if (c < 0) continue;
    if (remnant[size_t(c)]) d.broad_part[id] = joins[size_t(c)];
    else d.narrow_part[id] = narrow_id[size_t(c)];
  }

  const std::vector<int> component = d.narrow_part;
  d.narrow_components = d.narrow_parts;
  d.narrow_boxes = narrow_part_boxes(model, frame, d.narrow_part, d.narrow_parts);

  d.vertex_broad_part.resize(size_t(model.V.rows()));
  d.vertex_narrow_part.resize(size_t(model.V.rows()));
  d.vertex_narrow_component.resize(size_t(model.V.rows()));
  d.paper_narrow_parts = candidates;
  d.vertex_paper_narrow_part.resize(size_t(model.V.rows()));
  for (Eigen::Index v = 0; v < model.V.rows(); ++v) {
    const Eigen::Vector3i c = voxel_of_point(frame, vertex(model, int(v)));
    const size_t id = size_t(frame.index(c.x(), c.y(), c.z()));
    d.vertex_broad_part[size_t(v)] = d.broad_part[id];
    d.vertex_narrow_part[size_t(v)] = d.narrow_part[id];
    d.vertex_narrow_component[size_t(v)] = component[id];
    d.vertex_paper_narrow_part[size_t(v)] = candidate[id];
  }
  return d;
}

}  // namespace cagekit
