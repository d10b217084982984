// Automatic voxel size (paper, section 3.6, Algorithm 1): bisection on the voxel size until the
// guidance function f(s) = mean over narrow-part boxes of (shortest box edge) / s is in [mu0, mu1].
#pragma once
#include <functional>
#include <vector>

#include "mesh.hpp"
#include "oriented_box.hpp"

namespace cagekit {

struct AutoSizeOptions {
  double mu0 = 0.8;        // lower end of the accepted range of f
  double mu1 = 1.2;        // upper end
  int max_iterations = 14; // cap; the best candidate seen is kept when f never enters the range
  double relative_broad_share = 0.9;  // candidates: broad share >= this times the best share seen
};

struct AutoSizeIteration {
  double voxel_size = 0.0;
  double f = 0.0;          // guidance value (see choices below)
  int narrow_parts = 0;
  int64_t inner_voxels = 0;
  double broad_fraction = 0.0;  // share of the model's vertices in broad parts
};

struct AutoSizeResult {
  double voxel_size = 0.0;            // the chosen size
  bool converged = false;             // f(voxel_size) in [mu0, mu1]
  std::vector<AutoSizeIteration> iterations;
};

// f uses, like the paper, the PCA box of the model vertices inside each narrow part (P_j^n).
// Choices where the paper is silent:
//  - start: s_f = L / 32 and s_c = L / 3 (L: longest model box edge), s_f raised if the grid
//    would exceed the voxel cap; each step takes the geometric mean (sizes span decades);
//  - no inner voxel at s (all narrow): f = +infinity, i.e. s is too coarse and moves s_c down;
//  - no narrow part at s (all broad, a torus or a ball): f = 0, i.e. s can grow: moves s_f up;
//  - best candidate: the first step in range; else, among the steps whose share of model
//    vertices in broad parts is at least `relative_broad_share` times the best share seen, the
//    one whose f is nearest to the range in log scale, and among equals the coarser one (fewer
//    cage vertices); when none of them has a finite positive f (all broad, f = 0), the finest of
//    them. A grid so coarse that boxes hold most of the model gives a loose cage however f
//    looks (the camel at 10x7x3: E_c 0.002; the hand at 5x4x4: 0.15 against 0.47 all broad).
// Throws Error for mu0 <= 0 or mu1 < mu0, Cancelled when `keep_going` returns false.
AutoSizeResult auto_voxel_size(const Mesh& model, const OrientedBox& model_box,
                               const AutoSizeOptions& options,
                               const std::function<bool(double)>& keep_going = {});

}  // namespace cagekit
