// Automatic voxel size (paper, section 3.6, Algorithm 1): bisection on the voxel size until the
// guidance function f(s) = mean over narrow-part boxes of (shortest box edge) / s is in [mu0, mu1].
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "core/generate/decompose.hpp"
#include "core/generate/oriented_box.hpp"
#include "core/generate/voxel_grid.hpp"
#include "core/mesh/mesh.hpp"

namespace cagekit {

struct AutoSizeOptions {
  double mu0 = 0.8;        // lower end of the accepted range of f
  double mu1 = 1.2;        // upper end
  int max_iterations = 14; // cap, s_f's step included; the best candidate seen is kept when f
                           // never enters the range
  double max_box_share = 0.3;     // unconverged: no narrow box over this share of the model box
  double volume_tolerance = 0.1;  // steps within this of the least partial volume are as good
  double finest_voxels = 8000.0;  // s_f: the size at which the model box holds this many voxels
};

struct AutoSizeIteration {
  double voxel_size = 0.0;
  double f = 0.0;          // guidance value (see choices below)
  int narrow_parts = 0;
  int64_t inner_voxels = 0;
  double broad_fraction = 0.0;  // share of the model's vertices in broad parts
  double partial_volume = 0.0;  // broad voxels plus narrow boxes (overlaps counted twice)
  double largest_box_share = 0.0;  // the largest narrow box's volume / the model box's
  // f was in [mu0, mu1] but the step was refused: its partial cages held more than
  // volume_tolerance over the least volume seen up to it (a looser cage to come).
  bool refused_by_volume = false;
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
  double finest_candidate = 0.0;      // not converged: the finest step the choice considered
  std::vector<AutoSizeIteration> iterations;
  // Every evaluated size's layers, by size (a few MB each on a million-triangle model: a caller
  // takes the ones it uses and clears the map).
  std::map<double, std::shared_ptr<const SizeLayers>> layers;
};

// f uses, like the paper, the PCA box of the model vertices inside each narrow part (P_j^n).
// Choices where the paper is silent:
//  - start: s_f = cbrt(box volume / finest_voxels) (at most L / 8, L: longest model box edge)
//    and s_c = L / 3; s_f raised if the grid would exceed the voxel cap. A size from the box
//    volume rather than from L changes little when the model is stretched along one axis.
//    Each step takes the geometric mean (sizes span decades); the search stops early once
//    s_c < 1.01 s_f;
//  - a thin model (box under 4 s_f thick) without inner voxels at s_f: s_f shrinks by 1.5 until
//    it has some (down to L / 256), each probe an iteration;
//  - no inner voxel at s (all narrow): f = +infinity, i.e. s is too coarse and moves s_c down;
//  - no narrow part at s (all broad, a torus or a ball): f = 0, i.e. s can grow: moves s_f up;
//  - the search closes at s_f (every f above mu1) while a narrow box still holds over
//    `max_box_share` of the model box's volume (one shell around a holed block): s_f was too
//    coarse for the narrow parts; it shrinks by 1.5, the new s_f is the next step, and the
//    search goes on (down to L / 128);
//  - best candidate: the first step in range; else (f rarely enters the range on real models:
//    a narrow part is by construction under about three voxels thick) among the steps without a
//    box over `max_box_share` (if any; one box around a compact model holds little volume but
//    makes a loose cage), the one whose partial cages (broad voxels and narrow boxes) hold the
//    least volume, the main term of E_c, and among those within `volume_tolerance` of it the
//    coarsest;
//  - s_f itself is the first step evaluated, and a step whose f is in range counts as converged
//    only if its partial cages hold at most `volume_tolerance` more than the least seen so far;
//    otherwise it is treated as too coarse (f in range at 9x8x3 on the default creature gave
//    E_c 0.07).
// Throws Error for mu0 <= 0 or mu1 < mu0, Cancelled when `keep_going` returns false.
AutoSizeResult auto_voxel_size(const Mesh& model, const OrientedBox& model_box,
                               const AutoSizeOptions& options,
                               const std::function<bool(double)>& keep_going = {});

}  // namespace cagekit
