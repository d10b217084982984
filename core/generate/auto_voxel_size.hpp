// Automatic voxel size (paper, section 3.6, Algorithm 1): bisection on the voxel size until the
// guidance function f(s) = mean over narrow-part boxes of (shortest box edge) / s is in [mu0, mu1];
// the first size whose f is in range is the answer (AutoSizeResult::rule "paper"). f < mu0 moves
// s_f up, f > mu1 moves s_c down, so a higher [mu0, mu1] gives a coarser (or the same) size.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/generate/decompose.hpp"
#include "core/generate/oriented_box.hpp"
#include "core/generate/voxel_grid.hpp"
#include "core/mesh/mesh.hpp"

namespace cagekit {

struct AutoSizeOptions {
  double mu0 = 0.8;        // lower end of the accepted range of f
  double mu1 = 1.2;        // upper end
  int max_iterations = 14; // cap; the fallback (below) picks a step when f never enters the range
  double max_box_share = 0.3;     // a narrow box over this share of the model box: a shell (below)
  double volume_tolerance = 0.1;  // unconverged: steps within this of the least partial volume
  // s_f: the size at which the model box holds this many voxels: the grid cap ("s_f small": the
  // finest grid the method can take; the first midpoint is then sqrt(s_f s_c), docs/method.md).
  double finest_voxels = double(kMaxVoxels);
};

// The reference size holds this many voxels in the model box (20 along each edge of a cube; the
// fine bound before issue 27). Converged by the paper's rule without a budget, the tightened wrap
// has at least the method's vertex count there, and without tightening it is a second finalist
// (generate_cage): f is noisy, and the first step in range may be much coarser, or differ from
// one pose to the next.
constexpr double kReferenceVoxels = 8000.0;

// The size at which `box` holds `voxels` voxels, cbrt(box volume / voxels), at most L / 8 (L: its
// longest edge) and raised by 1.25 until the grid is within kMaxVoxels.
double box_voxel_size(const OrientedBox& box, double voxels);

struct AutoSizeIteration {
  double voxel_size = 0.0;
  double f = 0.0;          // guidance value (see choices below)
  int narrow_parts = 0;
  int64_t inner_voxels = 0;
  double broad_fraction = 0.0;  // share of the model's vertices in broad parts
  double partial_volume = 0.0;  // broad voxels plus narrow boxes (overlaps counted twice)
  double largest_box_share = 0.0;  // the largest narrow box's volume / the model box's
  // A narrow box holds over max_box_share of the model box: the model's shell (a holed block at a
  // coarse size), not a narrow part. f is reported but not used (the paper's rule skips the
  // step), and the size counts as too coarse, as without inner voxels.
  bool shell = false;
};

// A size's voxels and parts as a step computed them: the method's first two stages at that size
// (the same model, box and size give the same grid and parts), for the run that follows.
struct SizeLayers {
  VoxelGrid grid;
  Decomposition parts;
};

struct AutoSizeResult {
  double voxel_size = 0.0;            // the chosen size
  bool converged = false;             // f(voxel_size) in [mu0, mu1]
  // Which rule decided: "paper" (converged: the first step in range), "least volume" (the
  // fallback below) or "no step" (no iteration ran).
  std::string rule;
  double mu0 = 0.0, mu1 = 0.0;        // the range searched (AutoSizeOptions)
  double finest_candidate = 0.0;      // not converged: the finest step the choice considered
  std::vector<AutoSizeIteration> iterations;
  // Every evaluated size's layers, by size (a few MB each on a million-triangle model: a caller
  // takes the ones it uses and clears the map).
  std::map<double, std::shared_ptr<const SizeLayers>> layers;
};

// f as the paper reads it: the P_j^n are all groups of surface voxels outside the dilated
// groups, shell remnants included (decompose() joins those to broad parts and splits loose
// parts, and its boxes hold every touching triangle: about two voxels thicker, f above any mu1),
// each bounded by the PCA box of the model vertices in its voxels. f then grows with s (remnants
// are thin at fine sizes, limbs and merged parts thicker at coarse ones), as the direction rule
// assumes; not strictly (measurements: docs/method.md).
// Choices where the paper is silent:
//  - bounds: s_f = cbrt(box volume / finest_voxels) (the voxel cap by default; at most L / 8, L:
//    longest model box edge) and s_c = L / 3; s_f raised until the grid is within the voxel cap. Each step takes the
//    geometric mean (sizes span decades), s_f and s_c themselves are not steps; the search stops
//    once s_c < 1.01 s_f;
//  - a thin model (box under 4 s_f thick): s_f is probed first and, without inner voxels, shrinks
//    by 1.5 until it has some (down to L / 256), each probe an iteration (in range: the answer);
//  - no inner voxel at s (all narrow): f = +infinity, i.e. s is too coarse and moves s_c down;
//    for a point cloud, or at s <= L / 128, the search stops there instead (a point cloud or an
//    open surface has no interior at any size; the steps would go on towards s_f, the voxel cap);
//  - no narrow part at s (all broad, a torus or a ball): f = 0, i.e. s can grow: moves s_f up;
//  - a shell at s (a narrow box over `max_box_share` of the model box: AutoSizeIteration::shell):
//    f is not used, s is too coarse and moves s_c down; at s <= L / 128 the search stops there;
//  - only when no step's f is in range: the search closes at s_f while a narrow box still holds
//    over `max_box_share` of the model box's volume (one shell around a holed block): s_f shrinks
//    by 1.5, the new s_f is the next step, and the search goes on (down to L / 128); then the
//    fallback "least volume" picks, among the steps without a box over `max_box_share` (if any),
//    the one whose partial cages (broad voxels and narrow boxes) hold the least volume, and among
//    those within `volume_tolerance` of it the coarsest (finest_candidate: the finest of them).
// Throws Error for mu0 <= 0 or mu1 < mu0, Cancelled when `keep_going` returns false.
AutoSizeResult auto_voxel_size(const Mesh& model, const OrientedBox& model_box,
                               const AutoSizeOptions& options,
                               const std::function<bool(double)>& keep_going = {});

}  // namespace cagekit
