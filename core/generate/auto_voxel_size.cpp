#include "core/generate/auto_voxel_size.hpp"

#include <cstdio>
#include <cmath>
#include <future>
#include <limits>
#include <mutex>

#include "core/generate/decompose.hpp"
#include "core/generate/voxelize.hpp"

namespace cagekit {

namespace {
bool within_cap(const OrientedBox& box, double s) {
  try {
    (void)make_voxel_frame(box, s);
    return true;
  } catch (const Error&) {
    return false;
  }
}
}  // namespace

double box_voxel_size(const OrientedBox& box, double voxels) {
  const double longest = 2.0 * box.half_extents.maxCoeff();
  double s = std::min(longest / 8.0, std::cbrt(8.0 * box.half_extents.prod() / voxels));
  while (!within_cap(box, s)) s *= 1.25;
  return s;
}

AutoSizeResult auto_voxel_size(const Mesh& model, const OrientedBox& box, const AutoSizeOptions& opt,
                               const std::function<bool(double)>& keep_going) {
  if (!(opt.mu0 > 0.0) || !(opt.mu1 >= opt.mu0))
  {
    char got[64];
    std::snprintf(got, sizeof got, "got %g and %g", opt.mu0, opt.mu1);
    throw Error(std::string("mu0 and mu1 must satisfy 0 < mu0 <= mu1 (") + got + ")");
  }
  const double longest = 2.0 * box.half_extents.maxCoeff();
  const double box_volume = 8.0 * box.half_extents.prod();
  double fine = box_voxel_size(box, opt.finest_voxels), coarse = longest / 3.0;
  AutoSizeResult result;
  result.mu0 = opt.mu0;
  result.mu1 = opt.mu1;
  const double inf = std::numeric_limits<double>::infinity();
  // The paper's rule reads f only where the parts are narrow (AutoSizeIteration::shell).
  auto in_range = [&](const AutoSizeIteration& step) {
    return !step.shell && step.f >= opt.mu0 && step.f <= opt.mu1;
  };
  // Layers of every evaluated size, by size (a guess still running may add one after the result
  // has taken them: it is dropped with the store).
  struct Store {
    std::mutex mutex;
    std::map<double, std::shared_ptr<const SizeLayers>> layers;
  };
  const auto store = std::make_shared<Store>();
  auto taken = [](Store& st) {
    std::lock_guard<std::mutex> lock(st.mutex);
    return st.layers;
  };
  auto evaluate = [&, store](double s) {
    auto layers = std::make_shared<SizeLayers>();
    layers->grid = voxelize(model, make_voxel_frame(box, s));
    layers->parts = decompose(model, layers->grid);
    const VoxelGrid& grid = layers->grid;
    const Decomposition& parts = layers->parts;
    {
      std::lock_guard<std::mutex> lock(store->mutex);
      store->layers[s] = layers;
    }
    AutoSizeIteration step;
    step.voxel_size = s;
    step.narrow_parts = parts.narrow_parts;
    step.inner_voxels = grid.count(VoxelClass::Inner);
    int64_t broad = 0;
    for (int b : parts.vertex_broad_part) broad += b >= 0;
    step.broad_fraction = model.V.rows() > 0 ? double(broad) / double(model.V.rows()) : 0.0;
    int64_t broad_voxels = 0;
    for (int b : parts.broad_part) broad_voxels += b >= 0;
    step.partial_volume = double(broad_voxels) * s * s * s;
    for (const OrientedBox& b : parts.narrow_boxes) {
      const double v = 8.0 * b.half_extents.prod();
      step.partial_volume += v;
      step.largest_box_share = std::max(step.largest_box_share, v / box_volume);
    }
    step.shell = step.largest_box_share > opt.max_box_share;
    if (step.inner_voxels == 0) step.f = inf;
    else if (parts.paper_narrow_parts == 0) step.f = 0.0;
    else {
      // The paper's P_j^n, shell remnants included (decompose() joins those to a broad part, and
      // splits loose parts; its boxes also hold every touching triangle): the PCA box of the
      // model vertices lying in each one's voxels.
      std::vector<std::vector<Vec3>> points(static_cast<size_t>(parts.paper_narrow_parts));
      for (Eigen::Index v = 0; v < model.V.rows(); ++v) {
        const int p = parts.vertex_paper_narrow_part[size_t(v)];
        if (p >= 0) points[size_t(p)].push_back(vertex(model, int(v)));
      }
      double sum = 0.0;
      int counted = 0;
      for (const auto& pts : points)
        if (!pts.empty()) sum += pca_oriented_box(pts).shortest_edge() / s, ++counted;
      step.f = counted > 0 ? sum / counted : 0.0;
    }
    return step;
  };
  // A thin model (a plate, a squashed figure: its box less than 4 s_f thick) may have no inner
  // voxel at s_f: s_f then shrinks by 1.5 until it has one (down to L / 256 or the voxel cap),
  // so that the search can find broad parts at all.
  const double thinnest = 2.0 * box.half_extents.minCoeff();
  int it = 0;
  while (thinnest < 4.0 * fine && fine > longest / 256.0 && it < opt.max_iterations) {
    if (keep_going && !keep_going(double(it) / opt.max_iterations)) throw Cancelled();
    const AutoSizeIteration probe = evaluate(fine);
    result.iterations.push_back(probe);
    ++it;
    if (in_range(probe)) {
      result.converged = true;
      result.rule = "paper";
      result.voxel_size = fine;
      result.layers = taken(*store);
      return result;
    }
    if (probe.inner_voxels > 0 || !within_cap(box, fine / 1.5)) break;
    coarse = fine;
    fine /= 1.5;
  }
  bool probe_fine = false;
  // The step after s, when f(s) > mu1, is sqrt(fine * s): it is evaluated on a second thread
  // meanwhile, and used if it is the next step (the same size, so the same result; the search is
  // the same, only faster). Only once the fine end is a step (evaluated), not s_f itself: a wrong
  // guess runs to its end, and with s_f at the voxel cap the early guesses toward it are far finer
  // (cow: 0.0055 beside 0.0099, 224 ms of its 310 ms search, for nothing: f(0.0099) < mu0).
  std::future<AutoSizeIteration> ahead;
  double ahead_size = 0.0;
  auto evaluate_step = [&](double s) {
    if (ahead.valid() && s == ahead_size) {
      try {
        return ahead.get();
      } catch (const Error&) {  // evaluated again below, where the error surfaces as usual
      }
    }
    return evaluate(s);  // a wrong guess still running finishes meanwhile
  };
  for (; it < opt.max_iterations; ++it) {
    if (keep_going && !keep_going(double(it) / opt.max_iterations)) throw Cancelled();
    const double s = probe_fine ? fine : std::sqrt(fine * coarse);
    probe_fine = false;
    const double guess = std::sqrt(fine * s);
    std::future<AutoSizeIteration> next;
    bool fine_is_step = false;
    for (const AutoSizeIteration& done : result.iterations) fine_is_step |= done.voxel_size == fine;
    if (it + 1 < opt.max_iterations && s >= 1.01 * fine && fine_is_step)
      next = std::async(std::launch::async, [&evaluate, guess] { return evaluate(guess); });
    const AutoSizeIteration step = evaluate_step(s);
    ahead = std::move(next);
    ahead_size = guess;
    result.iterations.push_back(step);
    if (in_range(step)) {  // the paper's rule: the first size whose f is in [mu0, mu1]
      result.converged = true;
      result.rule = "paper";
      result.voxel_size = s;
      result.layers = taken(*store);
      return result;
    }
    // No inner voxel in a point cloud (no size has one), or though the grid is over 128 voxels
    // long (an open surface): no finer size has broad parts worth the voxels (each step finer
    // costs more, down to the cap).
    if (step.inner_voxels == 0 && (model.F.rows() == 0 || s <= longest / 128.0)) break;
    // A shell (too coarse for narrow parts) at 128 voxels or more along the box: a holed plate;
    // the fallback picks from the steps so far.
    if (step.shell && s <= longest / 128.0) break;
    if (step.f < opt.mu0 && !step.shell) fine = s;
    else coarse = s;
    if (coarse < 1.01 * fine) {
      // The interval has closed. If a narrow box still holds much of the model, s_f was too
      // coarse for its narrow parts: s_f shrinks, the new s_f is evaluated next (with f above
      // mu1, as it mostly is, that step closes the interval at once: one iteration per shrink,
      // not a bisection each), and the search goes on; else it stops.
      if (!step.shell || fine <= longest / 128.0 || !within_cap(box, fine / 1.5))
        break;
      coarse = fine;
      fine /= 1.5;
      probe_fine = true;
    }
  }
  // Not converged: among the steps without a narrow box over `max_box_share` of the model's box
  // (if there are such steps), the one whose partial cages hold the least volume (the tightest
  // cage to come); among those within `volume_tolerance` of it, the coarsest (fewer vertices).
  bool any_tight = false;
  for (const auto& step : result.iterations) any_tight |= step.largest_box_share <= opt.max_box_share;
  auto candidate = [&](const AutoSizeIteration& step) {
    return !any_tight || step.largest_box_share <= opt.max_box_share;
  };
  double least = inf;
  for (const auto& step : result.iterations)
    if (candidate(step)) least = std::min(least, step.partial_volume);
  result.voxel_size = 0.0;
  result.rule = "least volume";
  for (const auto& step : result.iterations)
    if (candidate(step)) {
      if (step.partial_volume <= (1.0 + opt.volume_tolerance) * least)
        result.voxel_size = std::max(result.voxel_size, step.voxel_size);
      if (result.finest_candidate == 0.0 || step.voxel_size < result.finest_candidate)
        result.finest_candidate = step.voxel_size;
    }
  if (result.iterations.empty()) result.voxel_size = std::sqrt(fine * coarse), result.rule = "no step";
  result.layers = taken(*store);
  return result;
}

}  // namespace cagekit
