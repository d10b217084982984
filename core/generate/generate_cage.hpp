// The whole method, stage by stage: model -> voxels -> parts -> partial cages -> union -> refine.
// Every intermediate result is kept for the viewer's layers and the report.
#pragma once
#include <array>
#include <functional>
#include <string>

#include "core/generate/auto_voxel_size.hpp"
#include "core/generate/cage_union.hpp"
#include "core/generate/decompose.hpp"
#include "core/evaluate/evaluate.hpp"
#include "core/generate/partial_cages.hpp"
#include "core/generate/refine.hpp"
#include "core/generate/tighten_cage.hpp"
#include "core/generate/voxel_grid.hpp"
#include "core/mesh/far_pieces.hpp"
#include "core/mesh/symmetry_plane.hpp"

namespace cagekit {

constexpr int kBudgetPasses = 10;
constexpr int kSymmetricPasses = 4;  // see CageResult::symmetry  // see GenerateOptions::max_cage_vertices

// Symmetric cages (symmetric_cage.hpp). Off by default: at the stock recipe's vertex count a
// symmetric cage is up to 3% looser (docs/method.md#symmetric-cages), which would loosen the
// standing tightness marks. Auto: when the model is symmetric (find_symmetry_plane).
// X, Y, Z: across the plane normal to that world axis through the model's bounding-box centre,
// refined (refine_symmetry_plane) unless that turns it over 10 degrees, whether or not the model
// is symmetric. Off: never, and nothing is measured.
enum class SymmetryMode { Auto, Off, X, Y, Z };

struct GenerateOptions {
  double voxel_size = 0.0;   // > 0: fixed voxel edge length (model units)
  int resolution = 0;        // > 0 (and no voxel_size): voxels along the longest box axis
                             // neither: automatic voxel size (Algorithm 1)
  AutoSizeOptions auto_size; // mu0, mu1, iteration cap
  double delta = 0.0;        // refinement distance unit: 0 means the voxel size, < 0 no collapses
  double simplify_distance = 2.0;    // outward-error collapses stop at this many delta (see simplify_cage)
  double resimplify_distance = 3.0;  // the same after shrinking, on the shrunk cage's planes, then
                                     // two more shrinks (steps 0.5 and 0.25 voxel); 0: none
  // > 0: a vertex budget. Refinement goes on with coarser collapses (the outward error allowed
  // grown 1.5 times a pass, at most kBudgetPasses passes, each followed by two shrinks) until the
  // cage has at most this many vertices; enclosure is kept whatever the budget, so a budget too
  // small for the model is missed (CageResult::vertex_budget_met).
  int max_cage_vertices = 0;
  UnionMethod union_method = UnionMethod::Corefine;
  bool refine = true;        // false: the cage is the union itself
  bool try_convex_hull = true;  // also refine the inflated convex hull; keep it if better (better_cage)
  bool evaluate = true;      // false: skip E_c and the checks (the editor's live preview)
  // Tightening (tighten_cage.hpp): CGAL's alpha wrap of the model, tightened to the budget (or,
  // without one, to the method's vertex count). Without a budget the cage with the smaller
  // volume is kept. With one, the method runs beside it up to the union (the viewer's layers)
  // and refines only when the tightening gives no cage within the budget. Needs refine; skipped
  // for a model with loose vertices (the wrap of its triangles would not hold them).
  bool tighten = true;
  // Without a budget, models with more triangles keep the method's cage (a large scan's wrap
  // and exact tests take seconds: armadillo x16, 832k triangles, 3.2 s and 2.5 s here).
  int tighten_max_faces_without_budget = 300000;
  double wrap_alpha = 0.05;   // the wrap's alpha, as a fraction of the model box's diagonal
  double wrap_offset = 0.01;  // the wrap's distance from the model, the same way
  int tighten_sweeps = 3;     // rounds of vertex moves and flips at the end
  // Pieces of the model far from the rest (far_pieces.hpp) are always reported; true: the cage
  // encloses the rest only (and is checked against it).
  bool drop_far_pieces = false;
  SymmetryMode symmetry = SymmetryMode::Off;
};

// What symmetric generation found and made (model units, world coordinates).
struct SymmetryResult {
  bool measured = false;        // a plane was looked for (not Off, a model with faces)
  SymmetryPlane plane;          // the model's plane and its asymmetry (see symmetry_plane.hpp)
  bool symmetric_cage = false;  // the cage is exactly mirror-symmetric across plane.plane
  std::string reason;           // why not, when measured and not symmetric_cage
  std::vector<std::array<int, 2>> pairs;  // cage vertices that are each other's mirror images
  std::vector<int> on_plane;              // cage vertices on the plane (their own images)
};

struct StageTimings {  // milliseconds; with two auto-size finalists, stages sum both runs
  double auto_size = 0, voxelize = 0, decompose = 0, partial_cages = 0, union_ = 0, refine = 0,
         wrap = 0, tighten = 0,  // the tightening (beside the method when there is a budget)
         evaluate = 0, total = 0;
};

// A voxel size carried through the whole method when auto size did not converge.
struct SizeFinalist {
  double voxel_size = 0.0;
  double quality = 0.0;  // E_c of its cage
  int cage_vertices = 0;
};

struct CageResult {
  OrientedBox model_box;      // PCA box of the model's vertices
  double voxel_size = 0.0;
  bool auto_sized = false;
  AutoSizeResult auto_size;   // iterations, when auto_sized
  std::vector<SizeFinalist> auto_finalists;  // Algorithm 1's pick and the finest candidate step,
                                             // when both were carried through (the better cage,
                                             // see better_cage, is kept: voxel_size)
  VoxelGrid grid;
  Decomposition parts;
  PartialCages partial;       // grid coordinates (grid.frame)
  Mesh initial_cage;          // world coordinates: the union, before refinement
  Mesh cage;                  // world coordinates: the final cage
  std::string union_path;     // "corefine", "nef", or "a->b" after a fallback
  std::string union_fallback_reason;
  std::string cage_source = "voxels";  // "voxels" (the method), "convex hull" or "tightened wrap"
                                       // (see options)
  int tighten_target = 0;              // the vertex count tightening aimed at (0: it did not run)
  std::string tighten_target_from;     // what set it: "the budget", "the method's count" or a floor
                                       // ("... at the reference size", "the method's voxel cage's count")
  // The method's refined voxel cage's vertex count, before the convex hull may replace it (without
  // a budget the tightening target is at least this, up to half the model's count: a hull's few
  // vertices say nothing of the model's detail). 0: not refined.
  int voxel_cage_vertices = 0;
  // Auto size by the paper's rule without a budget: the reference size (the model box holds
  // kReferenceVoxels voxels), when it is finer than the chosen size, and the method's vertex
  // count there (run for the count only: the tightening target is at least it, docs/method.md).
  // 0: not run.
  double reference_size = 0.0;
  int reference_vertices = 0;
  double method_volume = 0.0;          // the method's refined cage's volume (0: not refined, see
                                       // GenerateOptions::tighten)
  double tightened_volume = 0.0;       // the tightened wrap's volume (when it ran)
  TightenStats tighten_stats;
  int max_cage_vertices = 0;           // the vertex budget asked for (0: none)
  bool vertex_budget_met = true;       // the cage has at most that many vertices
  RefineStats refine_stats;
  Evaluation evaluation;      // E_c and checks of `cage` (when options.evaluate)
  std::vector<FarPiece> far_pieces;  // pieces of the model far from the rest (model units)
  bool far_pieces_dropped = false;   // the cage encloses the model without them (drop_far_pieces)
  // A symmetric cage encloses the model and its mirror image (checked); its vertex count, pairs
  // two each and plane vertices one, is what the budget limits. With a budget the cut at the
  // plane adds vertices, so the target is lowered by the excess and the run repeated (at most
  // kSymmetricPasses runs, while the cage comes from the tightened wrap); a symmetric cage still
  // over the budget gives way to today's cage.
  SymmetryResult symmetry;
  StageTimings ms;
};

// Progress: called between stages with the fraction done and the stage name; returning false
// cancels (generate_cage then throws Cancelled and nothing is changed anywhere).
using ProgressCallback = std::function<bool(double fraction, const char* stage)>;

// Throws Error with a one-line message when the model cannot be caged: no vertex, non-finite
// coordinates, a flat or degenerate model (a box extent below 1e-9 of its largest), an invalid
// option, a grid over the voxel cap, or a union that fails with both methods.
CageResult generate_cage(const Mesh& model, const GenerateOptions& options,
                         const ProgressCallback& progress = {});

// The cheap stages alone (box, voxels, parts), for previews while a slider moves.
struct VoxelLayers {
  OrientedBox model_box;
  VoxelGrid grid;
  Decomposition parts;
};
VoxelLayers compute_voxel_layers(const Mesh& model, double voxel_size);

// The meshes that go into the union: the voxel hull with its flat faces merged (exact in grid
// coordinates) and the narrow boxes.
std::vector<Mesh> union_inputs(const PartialCages& partial);

// Checks that the model can be voxelized (see generate_cage) and returns its PCA box.
OrientedBox validated_model_box(const Mesh& model);

}  // namespace cagekit
