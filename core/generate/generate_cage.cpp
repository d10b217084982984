#include "core/generate/generate_cage.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>

#include "core/mesh/cage_checks.hpp"
#include "core/generate/convex_hull_cage.hpp"
#include "core/generate/symmetric_cage.hpp"
#include "core/mesh/mesh_topology.hpp"
#include "core/mesh/model_clearance.hpp"
#include "core/mesh/unit_scale.hpp"
#include "core/generate/voxelize.hpp"
#include "core/generate/wrap_model.hpp"

namespace cagekit {
namespace {

class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

OrientedBox validated_model_box(const Mesh& model) {
  if (model.V.rows() == 0) throw Error("the model has no vertices");
  if (!model.V.allFinite()) throw Error("the model has NaN or infinite coordinates");
  for (Eigen::Index f = 0; f < model.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (model.F(f, k) < 0 || model.F(f, k) >= model.V.rows())
        throw Error("face " + std::to_string(f) + " refers to a vertex that does not exist");
  const OrientedBox box = model_oriented_box(model);
  const double largest = box.half_extents.maxCoeff();
  if (!(largest > 0.0)) throw Error("the model is a single point: nothing to enclose");
  if (box.half_extents.minCoeff() <= 1e-9 * largest)
    throw Error("the model is flat (no thickness along one axis): a cage needs a solid model");
  return box;
}

namespace {

// The model's volume moments for E_c comparisons, measured once per generation on first use
// (from any thread): the hull candidate of each finalist size and the finalists' comparison
// all need them, and measuring orients the whole model.
class SharedMeasure {
 public:
  explicit SharedMeasure(const Mesh& model) : model_(model) {}
  const ModelMeasure& get() {
    std::call_once(once_, [this] { measure_ = measure_model(model_); });
    return measure_;
  }

 private:
  const Mesh& model_;
  std::once_flag once_;
  ModelMeasure measure_;
};

// The model box as its own frame: centre 0, axes the identity (box coordinates, partial_cages.hpp).
OrientedBox own_frame(const OrientedBox& box) {
  OrientedBox local;
  local.half_extents = box.half_extents;
  return local;
}

// Maps what was computed in box coordinates of `box` (frame, narrow boxes) to world coordinates.
void frame_to_world(const OrientedBox& box, VoxelGrid& grid, Decomposition& parts) {
  grid.frame.origin = box.center + box.axes * grid.frame.origin;
  grid.frame.axes = box.axes * grid.frame.axes;
  for (OrientedBox& b : parts.narrow_boxes) {
    b.center = box.center + box.axes * b.center;
    b.axes = box.axes * b.axes;
  }
}

// Multiplies the lengths of the layers by `unit` (a power of two: exact).
void scale_layers(double unit, OrientedBox& box, VoxelGrid& grid, Decomposition& parts) {
  auto scale_box = [unit](OrientedBox& b) {
    b.center *= unit;
    b.half_extents *= unit;
  };
  scale_box(box);
  grid.frame.origin *= unit;
  grid.frame.voxel_size *= unit;
  for (OrientedBox& b : parts.narrow_boxes) scale_box(b);
}

}  // namespace

VoxelLayers compute_voxel_layers(const Mesh& world_model, double voxel_size) {
  const double unit = unit_scale(world_model.V);  // as generate_cage works
  const Mesh model = scaled_down(world_model, unit);
  VoxelLayers layers;
  layers.model_box = validated_model_box(model);
  const Mesh local = world_to_box(layers.model_box, model);
  layers.grid = voxelize(local, make_voxel_frame(own_frame(layers.model_box), voxel_size / unit));
  layers.parts = decompose(local, layers.grid);
  frame_to_world(layers.model_box, layers.grid, layers.parts);
  scale_layers(unit, layers.model_box, layers.grid, layers.parts);
  return layers;
}

std::vector<Mesh> union_inputs(const PartialCages& partial) {
  std::vector<Mesh> pieces;
  if (partial.voxel_hull.F.rows() > 0) pieces.push_back(merge_coplanar_faces(partial.voxel_hull, 1e-9));
  for (const Mesh& b : partial.boxes) pieces.push_back(b);
  return pieces;
}

namespace {

// The model in grid coordinates as refinement holds it: each loose point (a point cloud's, a
// vertex in no face) also as the 8 corners of a cube kLoosePointMargin voxels around it. The
// exact checks hold in grid coordinates, and the mapping back to world coordinates rounds: a
// point exactly on a cage face or edge in world coordinates may be a hair inside in grid ones
// (the 8-point cloud at voxel 0.1: each point's cube collapsed to a tetrahedron with the point on
// an edge or a face, 3 points not strictly inside). With the corners, no cage face comes that
// near a loose point.
constexpr double kLoosePointMargin = 1e-6;
Mesh held_model(Mesh grid_model) {
  const std::vector<int> loose = loose_vertices(grid_model);
  if (loose.empty()) return grid_model;
  const Eigen::Index n = grid_model.V.rows();
  grid_model.V.conservativeResize(n + 8 * Eigen::Index(loose.size()), 3);
  Eigen::Index k = n;
  for (const int v : loose)
    for (int c = 0; c < 8; ++c, ++k)
      for (int a = 0; a < 3; ++a)
        grid_model.V(k, a) = grid_model.V(v, a) + ((c >> a) & 1 ? kLoosePointMargin : -kLoosePointMargin);
  return grid_model;
}

// Voxels, parts, partial cages, union and refinement at r.voxel_size (r.model_box set), with
// progress from `from` to `to`; fills r's stages and adds to its stage timings (evaluation
// excluded). All in box coordinates: `model` and r.model_box are in the box's own frame; the
// union and refinement run in grid coordinates, where the voxel hull's corners are integers
// (exact in every pose: in box coordinates, rounding made lattice points a little off their
// lines and planes, differently in each pose, and exact predicates saw contacts in one pose and
// not in another). The model's clearance structure, in grid coordinates too, builds on a second
// thread meanwhile.
void cage_at_size(const Mesh& model, const GenerateOptions& opt, const std::function<void(double, const char*)>& step,
                  double from, double to, SharedMeasure& measure, CageResult& r,
                  const std::shared_ptr<const SizeLayers>& layers = nullptr) {
  Stopwatch clock;
  auto at = [&](double t) { return from + t * (to - from); };
  const VoxelFrame frame = make_voxel_frame(r.model_box, r.voxel_size);
  std::future<std::unique_ptr<ModelClearance>> clearance_future;
  if (opt.refine)
    clearance_future = std::async(std::launch::async, [&model, &frame] {
      return std::make_unique<ModelClearance>(held_model(world_to_grid(frame, model)));
    });
  step(at(0.0), "voxelizing");
  r.grid = layers ? layers->grid : voxelize(model, frame);  // the auto-size step's, if it computed them
  r.ms.voxelize += clock.lap();

  step(at(0.1), "decomposing");
  r.parts = layers ? layers->parts : decompose(model, r.grid);
  r.ms.decompose += clock.lap();

  step(at(0.2), "building partial cages");
  r.partial = build_partial_cages(r.grid, r.parts);
  const std::vector<Mesh> pieces = union_inputs(r.partial);
  r.ms.partial_cages += clock.lap();

  step(at(0.3), "uniting partial cages");
  UnionResult u = union_meshes(pieces, opt.union_method);
  r.union_path = u.path;
  r.union_fallback_reason = u.fallback_reason;
  r.initial_cage = grid_to_world(frame, u.mesh);
  r.ms.union_ += clock.lap();

  step(at(0.6), "refining");
  r.refine_stats = {};
  r.cage_source = "voxels";
  if (!opt.refine) {
    r.cage = r.initial_cage;
    r.ms.refine += clock.lap();
    return;
  }
  Mesh merged = merge_coplanar_faces(u.mesh, 1e-7, &r.refine_stats);
  // In voxels, at most a quarter of the grid's longest side: beyond it every collapse the model
  // allows is taken anyway, and the degenerate-face threshold (which grows with the distance)
  // refused them all (--delta 100 on cow left the 777-vertex union).
  const double longest_side = double(frame.interior_dims().maxCoeff());
  const double delta = std::min((opt.delta == 0.0 ? r.voxel_size : opt.delta) / r.voxel_size, 0.25 * longest_side);
  if (delta > 0.0) {
    const std::unique_ptr<ModelClearance> clearance_ptr = clearance_future.get();
    const ModelClearance& model_clearance = *clearance_ptr;
    auto refine = [&](Mesh cage, RefineStats* stats) {  // grid coordinates
      cage = simplify_cage(cage, opt.simplify_distance * delta, model_clearance, stats);
      cage = shrink_toward_model(cage, 0.5, model_clearance, stats);
      // Shrinking leaves vertices the first pass could not remove (they sat on the voxel
      // staircase) on smoother ground: a second pass, measured on the shrunk cage, removes
      // many. It leaves faces where the first shrink could not reach: tighten again, with a
      // finer step last.
      auto simplify_and_tighten = [&](double distance, int min_vertices) {
        cage = simplify_cage(cage, distance * delta, model_clearance, stats, min_vertices);
        cage = shrink_toward_model(cage, 0.5, model_clearance, stats);
        cage = shrink_toward_model(cage, 0.25, model_clearance, stats);
      };
      if (opt.resimplify_distance > 0.0) simplify_and_tighten(opt.resimplify_distance, 0);
      double distance = std::max(opt.simplify_distance, opt.resimplify_distance);
      for (int pass = 0; pass < kBudgetPasses && opt.max_cage_vertices > 0 && cage.V.rows() > opt.max_cage_vertices &&
                         distance * delta < longest_side;  // farther allows nothing more
           ++pass)
        simplify_and_tighten(distance *= 1.5, opt.max_cage_vertices);
      return grid_to_world(frame, cage);
    };
    // A convex or nearly convex model: its inflated convex hull, refined the same way (on a
    // second thread), may make the better cage (a ball's voxel staircase costs vertices its
    // shape does not need). Tried for models of at most 100000 vertices (the hull's time) when
    // the hull has at most 400 vertices and 3.5 times the union's volume (refinement rarely
    // wins more back).
    struct Candidate {
      Mesh cage;
      RefineStats stats;
    };
    std::future<std::optional<Candidate>> hull_future;
    if (opt.try_convex_hull && model.V.rows() <= 100000) {
      const double union_volume = std::abs(signed_volume(merged)) * std::pow(r.voxel_size, 3);
      hull_future = std::async(std::launch::async, [&, union_volume]() -> std::optional<Candidate> {
        constexpr Eigen::Index kMaxHullVertices = 400;
        // Grown about one voxel where the model is thinnest, so that collapses have room.
        Mesh hull;
        try {
          hull = inflated_convex_hull(model, r.voxel_size / r.model_box.half_extents.minCoeff());
        } catch (const Error&) {  // vertices spanning no volume: no candidate
          return std::nullopt;
        }
        if (hull.V.rows() > kMaxHullVertices || std::abs(signed_volume(hull)) > 3.5 * union_volume)
          return std::nullopt;
        Candidate c;
        // Snapped to 2^-16 voxel, far below the hull's growth: exact binary fractions, the
        // same in every pose (box-to-grid rounding differs).
        Mesh grid_hull = world_to_grid(frame, hull);
        grid_hull.V = (grid_hull.V.array() * 65536.0).round() / 65536.0;
        c.cage = refine(std::move(grid_hull), &c.stats);
        // Refinement keeps a cage free of self-intersections if it starts so, and the snap can
        // fold a sliver face (a nearly flat facet's) over its neighbour; refinement often removes
        // such a fold (mpi), not always (corner, far pose): a refined hull that meets itself is no
        // candidate.
        if (self_intersects(c.cage)) return std::nullopt;
        (void)measure.get();  // measured on this thread, while the voxel cage is refined
        return c;
      });
    }
    const Mesh unrefined = merged;
    r.cage = refine(std::move(merged), &r.refine_stats);
    // A refined cage that meets itself gives way to the union it came from (the corpus's
    // 2562-point sphere at voxel 0.0807: the exact tests ran in grid coordinates and the mapping
    // back rounded two faces into contact).
    if (self_intersects(r.cage)) r.cage = grid_to_world(frame, unrefined), r.refine_stats = RefineStats{};
    r.voxel_cage_vertices = int(r.cage.V.rows());
    if (std::optional<Candidate> hull = hull_future.valid() ? hull_future.get() : std::nullopt) {
      // The stats are those of the cage kept.
      const ModelMeasure& measured = measure.get();  // E_c does not depend on the frame
      if (better_cage(cage_quality(hull->cage, measured), int(hull->cage.V.rows()),
                      cage_quality(r.cage, measured), int(r.cage.V.rows()), opt.max_cage_vertices)) {
        r.cage = std::move(hull->cage);
        r.refine_stats = hull->stats;
        r.cage_source = "convex hull";
      }
    }
  } else {
    r.cage = grid_to_world(frame, merged);
  }
  r.ms.refine += clock.lap();
}

// The tightening candidate: the model's alpha wrap tightened to `target` vertices (model in box
// coordinates). Empty when the wrap fails.
struct TightCandidate {
  Mesh cage;
  TightenStats stats;
  double wrap_ms = 0.0, tighten_ms = 0.0;
};

using SharedClearance = std::shared_future<std::shared_ptr<const ModelClearance>>;

// The model's clearance structure, built on another thread.
SharedClearance clearance_of(const Mesh& model) {
  return std::async(std::launch::async, [&model] { return std::make_shared<const ModelClearance>(model); }).share();
}

// Mirror mode's starts: wrap vertices nearer the plane than these many mean edge lengths go onto
// it (two starts per distance; cow, dino, camel at the stock count: 1.025, 1.025, 1.016 times the
// asymmetric ratio with both, 1.025, 1.025, 1.046 with 0.1 alone).
constexpr double kPlaneSnaps[] = {0.1, 0.3};

// `clearance`: of `model`, ready by the time the wrap is (built meanwhile on another thread).
// `mirror_axis` >= 0: the model is symmetric across the plane where that coordinate is 0; the
// wrap is cut there and a half mirrored, then tightened in mirror mode: an exactly symmetric cage.
TightCandidate tightened_wrap(const Mesh& model, const GenerateOptions& opt, int target, const SharedClearance& clearance,
                              const std::function<bool()>& keep_going, int mirror_axis) {
  TightCandidate c;
  Stopwatch clock;
  const double diag = bounding_diagonal(model.V);
  Mesh wrap;
  try {
    wrap = wrap_model(model, opt.wrap_alpha * diag, opt.wrap_offset * diag);
  } catch (const Error&) {
    return c;
  }
  TightenOptions t;
  t.max_vertices = target;
  t.sweeps = opt.tighten_sweeps;
  t.margin = 1e-4 * diag;
  t.keep_going = keep_going;
  if (mirror_axis < 0) {
    c.wrap_ms = clock.lap();
    c.cage = tighten_cage(wrap, model.V, *clearance.get(), t, &c.stats);
  } else {
    // Vertices near the plane go onto it first, where they may: its crossing edges then cut far
    // from their ends, not into slivers whose angles stall the edits (without: cow 1.366 and
    // camel 2.137 at their no-budget counts; with: 1.25 and 1.40). The result varies by several
    // percent with the snap distance and the half kept (tightening is chaotic): each snap
    // distance's halves, mirrored, are starts, and the tightest result within the target is kept.
    c.wrap_ms = clock.lap();
    t.mirror_axis = mirror_axis;
    double best_volume = INFINITY;
    for (const double snap : kPlaneSnaps) {
      const Mesh snapped = snap_to_plane(wrap, *clearance.get(), mirror_axis, snap);
      for (const int side : {+1, -1}) {
        std::optional<MirroredCage> start = mirrored_half(snapped, side, mirror_axis);
        if (!start) start = mirrored_half(wrap, side, mirror_axis);  // the wrap as it is
        if (!start) continue;
        TightenStats stats;
        Mesh cage = tighten_cage(start->cage, model.V, *clearance.get(), t, &stats);
        if (!exact_mirror_pairing(cage, mirror_axis)) continue;  // not expected: no candidate
        const double volume = std::abs(signed_volume(cage)) + (target > 0 && cage.V.rows() > target ? INFINITY : 0.0);
        if (c.cage.V.rows() == 0 || volume < best_volume) c.cage = std::move(cage), c.stats = stats, best_volume = volume;
      }
    }
  }
  c.tighten_ms = clock.lap();
  return c;
}

// Symmetric generation (mirror_x): `pca`, the PCA box of a model symmetric across x = 0, with its
// axis nearest x made exactly +-x, the others exactly in the plane, its centre on the plane and its
// extents remeasured. Box coordinates then mirror exactly (one coordinate negated, the others
// equal bit for bit). `axis`: that coordinate.
OrientedBox mirror_aligned_box(const OrientedBox& pca, const Points& V, int& axis) {
  axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(pca.axes(0, k)) > std::abs(pca.axes(0, axis))) axis = k;
  OrientedBox box;
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;  // cyclic: col(j) = col(axis) x col(i) is right-handed
  box.axes.col(axis) = Vec3(pca.axes(0, axis) < 0 ? -1.0 : 1.0, 0.0, 0.0);
  Vec3 u = pca.axes.col(i);
  u.x() = 0.0;
  if (!(u.norm() > 0.0)) u = Vec3::UnitY();
  box.axes.col(i) = u.normalized();
  box.axes.col(j) = box.axes.col(axis).cross(box.axes.col(i));
  box.center = pca.center;
  box.center.x() = 0.0;
  for (int pass = 0; pass < 2; ++pass) {  // centred along i and j, then measured
    Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
    for (Eigen::Index v = 0; v < V.rows(); ++v) {
      const Vec3 b = box.axes.transpose() * (V.row(v).transpose() - box.center);
      lo = lo.cwiseMin(b), hi = hi.cwiseMax(b);
    }
    if (pass == 0) {
      box.center += box.axes.col(i) * (0.5 * (lo[i] + hi[i])) + box.axes.col(j) * (0.5 * (lo[j] + hi[j]));
      box.center.x() = 0.0;
    } else {
      box.half_extents = 0.5 * (hi - lo);
      box.half_extents[axis] = std::max(hi[axis], -lo[axis]);
    }
  }
  return box;
}

}  // namespace

namespace {

// generate_cage on a model whose largest coordinate is about 1 (see unit_scale.hpp). `mirror_x`:
// the model is exactly symmetric across x = 0; its box is aligned to the plane
// (mirror_aligned_box) and the tightened wrap is symmetric (tightened_wrap); the method's cage,
// if kept, is not.
CageResult generate_at_unit_scale(const Mesh& world_model, const GenerateOptions& opt, const ProgressCallback& progress,
                                  bool mirror_x = false) {
  auto step = [&](double fraction, const char* stage) {
    if (progress && !progress(fraction, stage)) throw Cancelled();
  };
  Stopwatch clock, total;
  CageResult r;
  int mirror_axis = -1;
  const OrientedBox world_box = mirror_x ? mirror_aligned_box(validated_model_box(world_model), world_model.V, mirror_axis)
                                         : validated_model_box(world_model);
  // The method runs in the box's own frame (box coordinates): a rotated or moved model is the
  // same model there but for rounding, where in world coordinates rounding decided near ties
  // (voxel planes a little tilted, folds seen or not by exact predicates) differently in every
  // pose. The results are mapped to world coordinates at the end.
  const Mesh model = world_to_box(world_box, world_model);
  r.model_box = own_frame(world_box);

  // Tightening: with a budget, beside the method from the start (its target is known); without
  // one, after it. Stopped (Cancelled inside) when the method fails or is cancelled.
  const bool tighten = opt.tighten && opt.refine && (model.F.rows() == 0 || loose_vertices(model).empty()) &&
                       (opt.max_cage_vertices > 0 || model.F.rows() <= opt.tighten_max_faces_without_budget);
  std::atomic<bool> stop_tight{false};
  const auto tight_keep_going = [&stop_tight] { return !stop_tight.load(); };
  std::future<TightCandidate> tight_run;
  const bool tighten_beside = tighten && opt.max_cage_vertices > 0;
  if (tighten_beside) {
    // Two threads in all: the wrap, and here the clearance structure and then the method (a
    // third thread slowed the wrap by half).
    std::promise<std::shared_ptr<const ModelClearance>> clearance;
    const SharedClearance ready = clearance.get_future().share();
    tight_run = std::async(std::launch::async, [&, ready] {
      try {
        return tightened_wrap(model, opt, opt.max_cage_vertices, ready, tight_keep_going, mirror_axis);
      } catch (const Cancelled&) {  // the method failed or was cancelled
        return TightCandidate{};
      } catch (const std::exception&) {  // no candidate: the method's cage is kept
        return TightCandidate{};
      }
    });
    try {
      clearance.set_value(std::make_shared<const ModelClearance>(model));
    } catch (...) {
      clearance.set_exception(std::current_exception());
    }
  }
  struct StopTightOnExit {  // a failed or cancelled method stops the tightening before waiting
    std::atomic<bool>& stop;
    ~StopTightOnExit() { stop = true; }
  } stop_tight_on_exit{stop_tight};

  // Beside it the method goes as far as the union (the viewer's layers) on one thread (one
  // auto-size finalist); it refines only when the tightening gives no cage within the budget.
  GenerateOptions method_opt = opt;
  if (tighten_beside) method_opt.refine = false;

  step(0.0, "choosing voxel size");
  if (opt.voxel_size != 0.0) {
    r.voxel_size = opt.voxel_size;
  } else if (opt.resolution != 0) {
    r.voxel_size = voxel_size_for_resolution(r.model_box, opt.resolution);
  } else {
    r.auto_sized = true;
    r.auto_size = auto_voxel_size(model, r.model_box, opt.auto_size,
                                  [&](double f) { return !progress || progress(0.3 * f, "auto voxel size"); });
    r.voxel_size = r.auto_size.voxel_size;
  }
  (void)make_voxel_frame(r.model_box, r.voxel_size);  // a bad size or a grid over the cap throws here
  r.ms.auto_size = clock.lap();

  // Unconverged auto size: Algorithm 1's pick is a guess from partial-cage volumes, which favour
  // coarse grids whose few vertices cannot follow the model. The finest candidate step, when it
  // is over 10% finer, is carried through too, and the better cage is kept (better_cage).
  // A failure at the finer size keeps the first cage.
  // The two sizes run at once (a single run leaves the second core idle most of the time):
  // the finer on another thread, which reports progress only once the first is done (so that
  // one thread at a time calls `progress`) and stops at its next stage when the first stops.
  //
  // Converged by the paper's rule, without a budget: the tightened wrap's target is the larger of
  // the method's count at the chosen size and at the reference size, where the model box holds
  // kReferenceVoxels voxels (f is noisy: the first step in [mu0, mu1] may lie far coarser than
  // another pose's, and a coarse method cage has a few vertices; measured: docs/method.md). The
  // reference size, when finer, goes through the method the same way, for its count only (the
  // cage stays the chosen size's). Without tightening (a model over tighten_max_faces_without_budget
  // triangles, --no-tighten) the method's cage is the cage: the reference size, when over 10%
  // finer, is then a finalist as above (bunny00 subdivided to 1.2M triangles: the paper's size
  // gave 47 vertices at volume ratio 1.666, the least-volume rule's 87 at 1.286).
  double finest = 0.0;
  bool count_only = false;
  if (r.auto_sized && opt.refine && !tighten_beside) {
    if (!r.auto_size.converged) {
      finest = r.auto_size.finest_candidate;
    } else if (!tighten || opt.max_cage_vertices <= 0) {
      finest = box_voxel_size(r.model_box, kReferenceVoxels);
      count_only = tighten;
    }
  }
  const bool second = finest > 0.0 && finest < (count_only ? r.voxel_size : r.voxel_size / 1.1);
  // The auto-size steps at the sizes carried on computed their voxels and parts already.
  std::shared_ptr<const SizeLayers> chosen_layers, fine_layers;
  if (r.auto_sized) {
    auto taken = [&](double s) {
      const auto it = r.auto_size.layers.find(s);
      return it == r.auto_size.layers.end() ? nullptr : it->second;
    };
    chosen_layers = taken(r.voxel_size);
    if (second) fine_layers = taken(finest);
    r.auto_size.layers.clear();
  }
  SharedMeasure measure(model);
  // The model's measure for E_c (orienting a 1.2M-triangle model takes 0.3 s) on the second
  // core, which the single-size method leaves idle after the clearance structure is built.
  std::future<void> early_measure;
  if (opt.evaluate && !second && !tighten_beside)
    early_measure = std::async(std::launch::async, [&measure] { (void)measure.get(); });

  CageResult fine;
  std::future<void> fine_run;
  std::atomic<bool> first_done{false}, stop_fine{false};
  if (second) {
    fine = r;
    fine.voxel_size = finest;
    fine_run = std::async(std::launch::async, [&] {
      const auto fine_step = [&](double fraction, const char* stage) {
        if (stop_fine) throw Cancelled();
        if (first_done) step(fraction, stage);
      };
      try {
        cage_at_size(model, method_opt, fine_step, 0.6, 0.9, measure, fine, fine_layers);
      } catch (const Error&) {  // a failure at the finer size keeps the first cage
        fine.cage = Mesh();
      }
    });
  }
  try {
    cage_at_size(model, method_opt, step, 0.3, second ? 0.6 : 0.9, measure, r, chosen_layers);
  } catch (...) {
    stop_fine = true;  // fine_run's destructor waits for it
    throw;
  }
  first_done = true;
  if (second) fine_run.get();
  if (second && count_only) {
    if (fine.cage.V.rows() > 0) {
      r.reference_size = finest;
      r.reference_vertices = int(fine.cage.V.rows());
    }
    r.ms.voxelize += fine.ms.voxelize;  // the stages of both runs (auto size once)
    r.ms.decompose += fine.ms.decompose;
    r.ms.partial_cages += fine.ms.partial_cages;
    r.ms.union_ += fine.ms.union_;
    r.ms.refine += fine.ms.refine;
  } else if (second && fine.cage.V.rows() > 0) {
    const ModelMeasure& measured = measure.get();
    const double q_chosen = cage_quality(r.cage, measured), q_fine = cage_quality(fine.cage, measured);
    const std::vector<SizeFinalist> finalists = {{r.voxel_size, q_chosen, int(r.cage.V.rows())},
                                                 {finest, q_fine, int(fine.cage.V.rows())}};
    StageTimings both = r.ms;  // the stages of both runs (auto size once)
    both.voxelize += fine.ms.voxelize;
    both.decompose += fine.ms.decompose;
    both.partial_cages += fine.ms.partial_cages;
    both.union_ += fine.ms.union_;
    both.refine += fine.ms.refine;
    if (better_cage(q_fine, int(fine.cage.V.rows()), q_chosen, int(r.cage.V.rows()), opt.max_cage_vertices))
      r = std::move(fine);
    r.auto_finalists = finalists;
    r.ms = both;
  }

  if (tighten) {
    TightCandidate tight;
    if (tight_run.valid()) {
      tight = tight_run.get();
      r.tighten_target = opt.max_cage_vertices;
      r.tighten_target_from = "the budget";
      if (tight.cage.V.rows() == 0 || tight.cage.V.rows() > r.tighten_target) {
        // No tightened cage within the budget: the method's own refined cage, as without tightening.
        step(0.85, "refining");
        cage_at_size(model, opt, step, 0.85, 0.9, measure, r, chosen_layers);
        r.method_volume = std::abs(signed_volume(r.cage));
      }
    } else {
      step(0.85, "tightening");
      // The voxel cage's count as a floor at most half the model's (a cage with as many vertices
      // as its model is none: mpi_triang's 90-vertex model had a 235-vertex voxel cage).
      const int voxel_floor = std::min(r.voxel_cage_vertices, int(model.V.rows()) / 2);
      r.tighten_target = std::max({int(r.cage.V.rows()), voxel_floor, r.reference_vertices});
      r.tighten_target_from = r.reference_size > 0.0 && r.tighten_target == r.reference_vertices
                                  ? "the method's count at the reference size"
                              : r.cage_source != "voxels" && r.tighten_target == voxel_floor
                                  ? "the method's voxel cage's count"
                                  : "the method's count";
      r.method_volume = std::abs(signed_volume(r.cage));
      const SharedClearance clearance = clearance_of(model);
      const auto keep_tightening = [&] { return !progress || progress(0.85, "tightening"); };
      try {
        tight = tightened_wrap(model, opt, r.tighten_target, clearance, keep_tightening, mirror_axis);
      } catch (const Error&) {  // no candidate: the method's cage is kept
      }
      // The method kept the convex hull, and the voxel cage it beat set the target: the wrap at
      // the hull's count too, and the better of the two by E_c (not when the reference size set
      // it: its count stands, whether or not the hull won at the chosen size).
      if (r.cage_source == "convex hull" && r.cage.V.rows() < r.tighten_target &&
          r.reference_vertices < r.tighten_target) {
        try {
          TightCandidate few = tightened_wrap(model, opt, int(r.cage.V.rows()), clearance, keep_tightening, mirror_axis);
          const ModelMeasure& measured = measure.get();
          if (few.cage.V.rows() > 0 &&
              (tight.cage.V.rows() == 0 || better_cage(cage_quality(few.cage, measured), int(few.cage.V.rows()),
                                                      cage_quality(tight.cage, measured), int(tight.cage.V.rows()))))
            few.wrap_ms += tight.wrap_ms, few.tighten_ms += tight.tighten_ms, tight = std::move(few);
        } catch (const Error&) {
        }
      }
    }
    r.ms.wrap = tight.wrap_ms;
    r.ms.tighten = tight.tighten_ms;
    r.tighten_stats = tight.stats;
    if (tight.cage.V.rows() > 0) {
      // Without a budget the target set above is one: the tightened cage may not have more.
      r.tightened_volume = std::abs(signed_volume(tight.cage));
      // Without a budget, a wrap the tightening could not take down to the target still counts
      // with no more vertices than the voxel cage (the target is capped at half the model's count).
      const int limit = tighten_beside ? r.tighten_target : std::max(r.tighten_target, r.voxel_cage_vertices);
      const bool method_over = r.cage.V.rows() > limit;  // the unrefined union beside a budget
      const bool tight_over = tight.cage.V.rows() > limit;
      // Within the target beats over it; both over (a missed budget), fewer vertices win.
      // The convex hull, kept by the method with fewer vertices than the target (the voxel
      // cage's count then): by E_c, as the hull beat the voxel cage (a convex model's hull is
      // its best cage; a wrap a hair tighter with more vertices is not worth them).
      const bool fewer_hull = r.cage_source == "convex hull" && r.cage.V.rows() < tight.cage.V.rows();
      const ModelMeasure* measured = fewer_hull ? &measure.get() : nullptr;
      const bool tight_wins =
          method_over != tight_over ? !tight_over
          : method_over && tight.cage.V.rows() != r.cage.V.rows()
              ? tight.cage.V.rows() < r.cage.V.rows()
          : fewer_hull ? better_cage(cage_quality(tight.cage, *measured), int(tight.cage.V.rows()),
                                     cage_quality(r.cage, *measured), int(r.cage.V.rows()))
                       : r.method_volume == 0.0 || r.tightened_volume < r.method_volume;
      if (tight_wins) {
        r.cage = std::move(tight.cage);
        r.cage_source = "tightened wrap";
      }
    }
  }

  r.model_box = world_box;
  frame_to_world(world_box, r.grid, r.parts);
  r.initial_cage = box_to_world(world_box, r.initial_cage);
  const Mesh box_cage = std::move(r.cage);
  r.cage = box_to_world(world_box, box_cage);
  r.max_cage_vertices = std::max(0, opt.max_cage_vertices);
  r.vertex_budget_met = r.max_cage_vertices == 0 || r.cage.V.rows() <= r.max_cage_vertices;

  if (opt.evaluate) {
    step(0.9, "checking the cage");
    Stopwatch check;
    // E_c in the box frame, from the model's measure if a comparison took it already (orienting
    // a 1.2M-triangle model for its moments takes 0.3 s); the checks on what is returned.
    r.evaluation = evaluate_quality(box_cage, measure.get());
    r.evaluation.checks = check_cage(r.cage, world_model);
    r.ms.evaluate = check.lap();
  }
  r.ms.total = total.lap();
  step(1.0, "done");
  return r;
}

// Multiplies every length of `r` by `unit` (a power of two: exact), volumes by its cube.
void scale_result(CageResult& r, double unit) {
  scale_layers(unit, r.model_box, r.grid, r.parts);
  r.voxel_size *= unit;
  r.auto_size.voxel_size *= unit;
  r.auto_size.finest_candidate *= unit;
  r.reference_size *= unit;
  for (AutoSizeIteration& it : r.auto_size.iterations) {
    it.voxel_size *= unit;
    it.partial_volume *= unit * unit * unit;
  }
  for (SizeFinalist& f : r.auto_finalists) f.voxel_size *= unit;
  r.initial_cage.V *= unit;
  r.cage.V *= unit;
  const double cube = unit * unit * unit;
  r.method_volume *= cube;
  r.tightened_volume *= cube;
  r.evaluation.model_volume *= cube;
  r.evaluation.cage_volume *= cube;
}

// The plane generate_cage mirrors across, or why none (options.symmetry, the model at unit scale).
SymmetryResult symmetry_of(const Mesh& model, SymmetryMode mode) {
  SymmetryResult s;
  if (mode == SymmetryMode::Off) return s;
  if (model.F.rows() == 0) {
    s.reason = "a point cloud has no surface to mirror";
    return s;
  }
  s.measured = true;
  if (mode == SymmetryMode::Auto) {
    s.plane = find_symmetry_plane(model);
    if (!s.plane.symmetric) {
      std::ostringstream why;
      why << "the model is not symmetric (mean asymmetry " << s.plane.mean << " of its diagonal, over "
          << kSymmetricMean << ")";
      s.reason = why.str();
    }
    return s;
  }
  const int axis = mode == SymmetryMode::X ? 0 : mode == SymmetryMode::Y ? 1 : 2;
  const MirrorPlane seed = axis_mirror_plane(model.V, axis);
  s.plane = refine_symmetry_plane(model, seed);
  if (std::abs(s.plane.plane.normal.dot(seed.normal)) < std::cos(10.0 * M_PI / 180.0))
    s.plane = refine_symmetry_plane(model, seed, 5000, 0);  // refinement turned away: the axis's own
  return s;
}

// The symmetric cage of `model` (unit scale) across `sym.plane`: the cage of the model and its
// mirror image, made in the plane's frame, cut there and one half mirrored (mirrored_half; the
// half giving the smaller valid cage). Sets `sym`; nullopt (with sym.reason) when no half gives a
// valid cage or none within the budget.
std::optional<CageResult> symmetric_at_unit_scale(const Mesh& model, const GenerateOptions& opt, SymmetryResult& sym,
                                                  const ProgressCallback& progress) {
  Stopwatch total;
  const OrientedBox frame = mirror_plane_frame(sym.plane.plane);
  const Mesh both = with_mirror_image(world_to_box(frame, model));
  GenerateOptions inner = opt;
  inner.evaluate = false;
  inner.tighten_max_faces_without_budget = int(std::min<int64_t>(INT32_MAX, 2 * int64_t(opt.tighten_max_faces_without_budget)));
  CageResult r;
  std::optional<MirroredCage> best;
  for (int pass = 0; pass < kSymmetricPasses; ++pass) {
    try {
      r = generate_at_unit_scale(both, inner, progress, true);
    } catch (const Error& e) {
      sym.reason = std::string("the cage of the model and its mirror image failed: ") + e.what();
      return std::nullopt;
    }
    best.reset();
    if (r.cage_source == "tightened wrap") {  // symmetric already (mirror mode)
      best = exact_mirror_pairing(r.cage);
      if (best && !check_cage(best->cage, both).all_pass()) best.reset();
    } else {  // the method's cage: cut, and the smaller valid half mirrored
      for (const int side : {+1, -1}) {
        std::optional<MirroredCage> m = mirrored_half(r.cage, side);
        if (!m || !check_cage(m->cage, both).all_pass()) continue;
        if (!best || std::abs(signed_volume(m->cage)) < std::abs(signed_volume(best->cage))) best = std::move(m);
      }
    }
    if (!best) {
      sym.reason = "neither half of the cage of the model and its mirror image, mirrored, is a valid cage";
      return std::nullopt;
    }
    const int over = int(best->cage.V.rows()) - opt.max_cage_vertices;
    if (opt.max_cage_vertices <= 0 || over <= 0) break;
    // Over the budget: a lower target helps the tightened wrap (the method's cut cage was the
    // fallback of a wrap that could not reach the target, and a lower one would not either).
    if (r.cage_source != "tightened wrap" || pass + 1 == kSymmetricPasses || inner.max_cage_vertices - over < 4) {
      std::ostringstream why;
      why << "no symmetric cage within the budget of " << opt.max_cage_vertices << " vertices (the nearest has "
          << best->cage.V.rows() << ")";
      sym.reason = why.str();
      return std::nullopt;
    }
    inner.max_cage_vertices -= over;  // aim lower by the excess
  }

  r.model_box.center = frame.center + frame.axes * r.model_box.center;
  r.model_box.axes = frame.axes * r.model_box.axes;
  frame_to_world(frame, r.grid, r.parts);
  r.initial_cage = box_to_world(frame, r.initial_cage);
  r.cage = box_to_world(frame, best->cage);
  r.max_cage_vertices = std::max(0, opt.max_cage_vertices);
  r.vertex_budget_met = r.max_cage_vertices == 0 || r.cage.V.rows() <= r.max_cage_vertices;
  sym.symmetric_cage = true;
  sym.pairs = std::move(best->pairs);
  sym.on_plane = std::move(best->on_plane);
  if (opt.evaluate) {
    Stopwatch check;
    // As generate_at_unit_scale: E_c in the model box's frame, the checks on what is returned.
    const OrientedBox box = validated_model_box(model);
    r.evaluation = evaluate_quality(world_to_box(box, r.cage), measure_model(world_to_box(box, model)));
    r.evaluation.checks = check_cage(r.cage, model);
    r.ms.evaluate = check.lap();
  }
  r.ms.total = total.lap();
  return r;
}

}  // namespace

CageResult generate_cage(const Mesh& model, const GenerateOptions& options, const ProgressCallback& progress) {
  // Options in model units go to the unit scale with the model; the fractions of its size stay.
  // Far pieces found at the model's unit scale; dropped, the rest gets a unit scale of its own.
  const double model_unit = unit_scale(model.V);
  Mesh scaled = scaled_down(model, model_unit);
  const PieceSplit split = find_far_pieces(scaled);
  const bool drop = options.drop_far_pieces && !split.far.empty();
  double unit = model_unit;
  if (drop) {
    const Mesh rest = without_far_pieces(model, split);
    unit = unit_scale(rest.V);
    scaled = scaled_down(rest, unit);
  }
  if (options.voxel_size != 0.0) {  // its errors in the model's units
    OrientedBox box = validated_model_box(scaled);
    box.center *= unit;
    box.half_extents *= unit;
    (void)make_voxel_frame(box, options.voxel_size);
    const double longest = 2.0 * box.half_extents.maxCoeff();
    if (options.voxel_size > longest) {
      std::ostringstream msg;
      msg << "voxel size " << options.voxel_size << " is larger than the model (its longest box edge is "
          << longest << "): give at most that";
      throw Error(msg.str());
    }
  }
  GenerateOptions opt = options;
  opt.voxel_size /= unit;
  if (opt.delta > 0.0) opt.delta /= unit;
  SymmetryResult symmetry = symmetry_of(scaled, options.symmetry);
  std::optional<CageResult> symmetric;
  if (symmetry.measured && symmetry.reason.empty())
    symmetric = symmetric_at_unit_scale(scaled, opt, symmetry, progress);
  CageResult r = symmetric ? std::move(*symmetric) : generate_at_unit_scale(scaled, opt, progress);
  scale_result(r, unit);
  r.symmetry = std::move(symmetry);
  r.symmetry.plane.plane.point *= unit;
  r.far_pieces = split.far;
  for (FarPiece& p : r.far_pieces) p.size *= model_unit, p.distance *= model_unit;
  r.far_pieces_dropped = drop;
  return r;
}

}  // namespace cagekit
