// The model's reflective symmetry plane (issue 26, its first part; mirrored editing uses it):
// candidates from the PCA frame of the vertices through their centroid, each refined like ICP
// (pairs of a vertex and the model's point nearest its mirror image give the plane that bisects
// them), measured by the one-sided distance of the reflected surface to the model.
#pragma once
#include "core/edit/mirror_pairs.hpp"
#include "core/mesh/mesh.hpp"

namespace cagekit {

struct SymmetryPlane {
  MirrorPlane plane;
  double mean = 0.0, max = 0.0;  // distance of the reflected vertices to the model's surface,
                                 // over the bounding-box diagonal
  bool symmetric = false;        // mean below kSymmetricMean
};

// Below this mean (of the diagonal) a model is symmetric: homer 0.0008, ogre 0.0002, cow 0.0002
// measured; armadillo 0.012 and elephant 0.034 are not (issue 26's table).
constexpr double kSymmetricMean = 0.002;

// The best plane found (the least mean), symmetric or not. Error for a model without faces. Up
// to `samples` vertices are measured (evenly strided).
SymmetryPlane find_symmetry_plane(const Mesh& model, int samples = 5000);

// `seed` refined the same way (a plane the user chose, such as a world axis's), at most `steps`
// steps, and measured.
SymmetryPlane refine_symmetry_plane(const Mesh& model, const MirrorPlane& seed, int samples = 5000, int steps = 8);

}  // namespace cagekit
