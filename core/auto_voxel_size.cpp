#include "auto_voxel_size.hpp"

#include <cmath>
#include <limits>

#include "decompose.hpp"
#include "voxelize.hpp"

namespace cagekit {

AutoSizeResult auto_voxel_size(const Mesh& model, const OrientedBox& box, const AutoSizeOptions& opt,
                               const std::function<bool(double)>& keep_going) {
  if (!(opt.mu0 > 0.0) || !(opt.mu1 >= opt.mu0))
    throw Error("mu0 and mu1 must satisfy 0 < mu0 <= mu1 (got " + std::to_string(opt.mu0) + ", " +
                std::to_string(opt.mu1) + ")");
  const double longest = 2.0 * box.half_extents.maxCoeff();
  double fine = longest / 32.0, coarse = longest / 3.0;
  // Keep the finest grid within the cap.
  while (true) {
    try {
      (void)make_voxel_frame(box, fine);
      break;
    } catch (const Error&) {
      fine *= 1.25;
    }
  }
  AutoSizeResult result;
  const double inf = std::numeric_limits<double>::infinity();
  auto distance = [&](double f) {  // log distance of f to [mu0, mu1]
    if (f >= opt.mu0 && f <= opt.mu1) return 0.0;
    if (f <= 0.0 || f == inf) return inf;
    return f < opt.mu0 ? std::log(opt.mu0 / f) : std::log(f / opt.mu1);
  };
  for (int it = 0; it < opt.max_iterations; ++it) {
    if (keep_going && !keep_going(double(it) / opt.max_iterations)) throw Cancelled();
    const double s = std::sqrt(fine * coarse);
    const VoxelGrid grid = voxelize(model, make_voxel_frame(box, s));
    const Decomposition parts = decompose(model, grid);
    AutoSizeIteration step;
    step.voxel_size = s;
    step.narrow_parts = parts.narrow_parts;
    step.inner_voxels = grid.count(VoxelClass::Inner);
    int64_t broad = 0;
    for (int b : parts.vertex_broad_part) broad += b >= 0;
    step.broad_fraction = model.V.rows() > 0 ? double(broad) / double(model.V.rows()) : 0.0;
    if (step.inner_voxels == 0) step.f = inf;
    else if (parts.narrow_parts == 0) step.f = 0.0;
    else {
      // The paper's boxes of P_j^n: the model vertices lying in each narrow part's voxels
      // (the enclosing boxes of decompose() also hold every touching triangle, so they are
      // about two voxels thicker and would keep f above any mu1).
      std::vector<std::vector<Vec3>> points(size_t(parts.narrow_parts));
      for (Eigen::Index v = 0; v < model.V.rows(); ++v) {
        const int p = parts.vertex_narrow_part[size_t(v)];
        if (p >= 0) points[size_t(p)].push_back(vertex(model, int(v)));
      }
      double sum = 0.0;
      int counted = 0;
      for (const auto& pts : points)
        if (!pts.empty()) sum += pca_oriented_box(pts).shortest_edge() / s, ++counted;
      step.f = counted > 0 ? sum / counted : 0.0;
    }
    result.iterations.push_back(step);
    if (distance(step.f) == 0.0) {
      result.converged = true;
      result.voxel_size = s;
      return result;
    }
    if (step.f < opt.mu0) fine = s;
    else coarse = s;
  }
  // Not converged: the candidates are the steps whose share of vertices in broad parts is
  // within `relative_broad_share` of the best share seen; among them the f nearest to the range
  // (ties: the coarser), or, when no candidate has a finite positive f, the finest candidate.
  double best_share = 0.0;
  for (const auto& step : result.iterations) best_share = std::max(best_share, step.broad_fraction);
  double best_distance = inf, finest = inf;
  result.voxel_size = 0.0;
  for (const auto& step : result.iterations) {
    if (step.broad_fraction < opt.relative_broad_share * best_share) continue;
    finest = std::min(finest, step.voxel_size);
    const double d = distance(step.f);
    if (d < best_distance || (d == best_distance && d < inf && step.voxel_size > result.voxel_size)) {
      best_distance = d;
      result.voxel_size = step.voxel_size;
    }
  }
  if (best_distance == inf) result.voxel_size = finest;
  if (result.iterations.empty()) result.voxel_size = std::sqrt(fine * coarse);
  return result;
}

}  // namespace cagekit
