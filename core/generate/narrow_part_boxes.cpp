#include "core/generate/narrow_part_boxes.hpp"

#include <algorithm>
#include <cmath>

#include "core/generate/voxelize.hpp"

namespace cagekit {

std::vector<OrientedBox> narrow_part_boxes(const Mesh& model, const VoxelFrame& frame,
                                           std::vector<int>& narrow_part, int& narrow_parts,
                                           const NarrowSplitOptions& opt) {
  if (narrow_parts == 0) return {};
  // The narrow voxels, numbered 0..K-1, and per narrow voxel the triangles overlapping it and
  // the loose vertices in it (CSR lists).
  std::vector<int> local(narrow_part.size(), -1);
  std::vector<int64_t> voxel_ids;
  for (size_t id = 0; id < narrow_part.size(); ++id)
    if (narrow_part[id] >= 0) local[id] = int(voxel_ids.size()), voxel_ids.push_back(int64_t(id));
  const int K = int(voxel_ids.size());
  std::vector<std::pair<int, int>> hits;  // (narrow voxel, triangle or -1 - loose vertex)
  auto narrow = [&](int i, int j, int k) { return local[size_t(frame.index(i, j, k))] >= 0; };
  const Eigen::Index nf = model.F.rows();
  const Points g = grid_coordinates(frame, model.V);
  auto at = [&](Eigen::Index f, int k) -> Vec3 { return g.row(model.F(f, k)).transpose(); };
#pragma omp parallel
  {
    std::vector<std::pair<int, int>> mine;  // this thread's; the order does not matter (sorted below)
#pragma omp for schedule(dynamic, 4096) nowait
    for (Eigen::Index f = 0; f < nf; ++f)
      for_each_overlapped_voxel_in_grid(
          frame, at(f, 0), at(f, 1), at(f, 2),
          [&](int i, int j, int k) { mine.push_back({local[size_t(frame.index(i, j, k))], int(f)}); }, narrow);
#pragma omp critical(cagekit_narrow_hits)
    hits.insert(hits.end(), mine.begin(), mine.end());
  }
  for (int v : loose_vertices(model)) {
    const Vec3 p = vertex(model, v);
    for_each_overlapped_voxel(
        frame, p, p, p, [&](int i, int j, int k) { hits.push_back({local[size_t(frame.index(i, j, k))], -1 - v}); },
        narrow);
  }
  // In (voxel, triangle) order: bucketed by voxel, each bucket sorted (a sort of all the hits
  // took a tenth of the stage on a million triangles).
  std::vector<int> first(size_t(K) + 1, 0);
  for (const auto& h : hits) ++first[size_t(h.first) + 1];
  for (int l = 0; l < K; ++l) first[size_t(l) + 1] += first[size_t(l)];
  {
    std::vector<std::pair<int, int>> bucketed(hits.size());
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (const auto& h : hits) bucketed[size_t(fill[size_t(h.first)]++)] = h;
    for (int l = 0; l < K; ++l) std::sort(bucketed.begin() + first[size_t(l)], bucketed.begin() + first[size_t(l) + 1]);
    hits = std::move(bucketed);
  }

  // The box of a set of voxels: every vertex of their triangles, and their loose vertices.
  std::vector<int> stamp(size_t(model.F.rows()), -1);
  int stamp_id = 0;
  std::vector<Vec3> points;
  auto box_of = [&](const std::vector<int>& voxels) {
    points.clear();
    ++stamp_id;
    for (int l : voxels)
      for (int h = first[size_t(l)]; h < first[size_t(l) + 1]; ++h) {
        const int t = hits[size_t(h)].second;
        if (t < 0) {
          points.push_back(vertex(model, -1 - t));
        } else if (stamp[size_t(t)] != stamp_id) {
          stamp[size_t(t)] = stamp_id;
          for (int c = 0; c < 3; ++c) points.push_back(vertex(model, model.F(t, c)));
        }
      }
    return pca_oriented_box(points);
  };
  // Whether at most `long_triangle_share` of the triangles of a set of voxels have an edge
  // longer than a voxel's.
  auto fine_triangles = [&](const std::vector<int>& voxels) {
    int64_t all = 0, long_ones = 0;
    for (int l : voxels)
      for (int h = first[size_t(l)]; h < first[size_t(l) + 1]; ++h) {
        const int t = hits[size_t(h)].second;
        if (t < 0) continue;
        ++all;
        for (int c = 0; c < 3; ++c)
          if ((vertex(model, model.F(t, c)) - vertex(model, model.F(t, (c + 1) % 3))).norm() > frame.voxel_size) {
            ++long_ones;
            break;
          }
      }
    return double(long_ones) <= opt.long_triangle_share * double(all);
  };
  auto centre = [&](int l) {
    const Eigen::Vector3i c = frame.cell(voxel_ids[size_t(l)]);
    return frame.to_world(c.cast<double>() + Vec3::Constant(0.5));
  };
  // The 26-connected pieces of a set of narrow voxels (local numbers); `mark` labels visits.
  std::vector<int> mark(size_t(K), -1);
  int mark_id = 0;
  auto pieces_of = [&](const std::vector<int>& voxels) {
    const int base = mark_id++;
    for (int l : voxels) mark[size_t(l)] = base;
    std::vector<std::vector<int>> pieces;
    std::vector<int> stack;
    for (int seed : voxels) {
      if (mark[size_t(seed)] != base) continue;
      const int piece = mark_id++;
      pieces.emplace_back();
      mark[size_t(seed)] = piece;
      stack.assign(1, seed);
      while (!stack.empty()) {
        const int l = stack.back();
        stack.pop_back();
        pieces.back().push_back(l);
        const Eigen::Vector3i c = frame.cell(voxel_ids[size_t(l)]);
        for (const auto& o : kNeighbourOffsets) {
          const int i = c.x() + o[0], j = c.y() + o[1], k = c.z() + o[2];
          if (!frame.in_grid(i, j, k)) continue;
          const int n = local[size_t(frame.index(i, j, k))];
          if (n >= 0 && mark[size_t(n)] == base) mark[size_t(n)] = piece, stack.push_back(n);
        }
      }
    }
    return pieces;
  };

  struct Piece {
    std::vector<int> voxels;
    OrientedBox box;
    double excess;  // box volume beyond max_box_to_voxels times the voxels' volume
    bool final;
    bool fine_triangles;  // inherited by the pieces of a split
  };
  const double voxel_volume = std::pow(frame.voxel_size, 3);
  std::vector<Piece> pieces;
  auto add_piece = [&](std::vector<int> voxels) {
    Piece p{std::move(voxels), {}, 0.0, false, true};
    p.box = box_of(p.voxels);
    p.excess = 8.0 * p.box.half_extents.prod() - opt.max_box_to_voxels * double(p.voxels.size()) * voxel_volume;
    p.final = int(p.voxels.size()) < opt.min_split_voxels || p.excess <= 0.0;
    pieces.push_back(std::move(p));
  };
  {
    std::vector<std::vector<int>> components(static_cast<size_t>(narrow_parts));
    for (int l = 0; l < K; ++l) components[size_t(narrow_part[size_t(voxel_ids[size_t(l)])])].push_back(l);
    for (auto& c : components) {
      const bool fine = fine_triangles(c);
      add_piece(std::move(c));
      pieces.back().fine_triangles = fine;
    }
  }
  // The loosest piece first, while the part count stays within the cap.
  while (true) {
    int worst = -1;
    for (size_t i = 0; i < pieces.size(); ++i)
      if (!pieces[i].final && (worst < 0 || pieces[i].excess > pieces[size_t(worst)].excess)) worst = int(i);
    if (worst < 0) break;
    Piece& p = pieces[size_t(worst)];
    p.final = true;
    const Vec3 axis = p.box.axes.col(0);
    std::vector<double> along(p.voxels.size());
    for (size_t i = 0; i < p.voxels.size(); ++i) along[i] = axis.dot(centre(p.voxels[i]));
    std::vector<double> sorted = along;
    std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    std::vector<int> low, high;
    for (size_t i = 0; i < p.voxels.size(); ++i) (along[i] < median ? low : high).push_back(p.voxels[i]);
    if (low.empty() || high.empty()) continue;
    std::vector<std::vector<int>> split = pieces_of(low), upper = pieces_of(high);
    for (auto& u : upper) split.push_back(std::move(u));
    if (int(pieces.size() + split.size()) - 1 > opt.max_parts) continue;
    const bool fine = p.fine_triangles;
    const double parent_volume = 8.0 * p.box.half_extents.prod();
    const size_t first_child = pieces.size();
    for (auto& piece : split) add_piece(std::move(piece)), pieces.back().fine_triangles = fine;
    double children_volume = 0.0;
    for (size_t i = first_child; i < pieces.size(); ++i) children_volume += 8.0 * pieces[i].box.half_extents.prod();
    if (!fine && children_volume > opt.max_split_volume * parent_volume) {
      pieces.resize(first_child);  // large triangles and no gain: keep the part whole
      continue;
    }
    pieces.erase(pieces.begin() + worst);
  }
  std::vector<OrientedBox> boxes;
  for (size_t i = 0; i < pieces.size(); ++i) {
    for (int l : pieces[i].voxels) narrow_part[size_t(voxel_ids[size_t(l)])] = int(i);
    boxes.push_back(pieces[i].box);
  }
  narrow_parts = int(pieces.size());
  return boxes;
}

}  // namespace cagekit
