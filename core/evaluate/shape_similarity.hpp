// Moment-based shape similarity of two solids, in the spirit of Elad, Tal and Ar (2001): compare
// low-order volume moments, normalised for scale, in the shared frame of the two shapes.
#pragma once
#include "core/mesh/mesh.hpp"

namespace cagekit {

struct VolumeMoments {
  double volume = 0.0;           // |signed volume|
  Vec3 centroid = Vec3::Zero();
  Mat3 covariance = Mat3::Zero();  // second central moment / volume (model units squared)
};

// Moments of the solid bounded by a closed triangle mesh (divergence theorem). For an open or
// self-intersecting mesh they are those of the signed "winding" volume, which is what such a
// mesh means. Orientation does not matter (inward meshes give the same moments).
VolumeMoments volume_moments(const Mesh& mesh);

// S(C, M) in [0, 1]:  S = exp(-( |Cc' - Cm'|_F / |Cm'|_F + |cc - cm| / Vm^(1/3) ))
// with C' = covariance / volume^(2/3) (scale-free second moments) and c the centroids.
// S = 1 exactly when both solids have the same normalised second moments and centroid, so a
// cage that is a scaled copy of the model about its centroid scores 1 (size is judged by the
// volume term of E_c, not here). Returns 0 when either volume is zero.
double shape_similarity(const Mesh& cage, const Mesh& model);
// The same from the two solids' moments.
double shape_similarity(const VolumeMoments& cage, const VolumeMoments& model);

}  // namespace cagekit
