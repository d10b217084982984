// Oriented bounding boxes by principal component analysis (paper, sections 3.1 and 3.3).
#pragma once
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit {

struct OrientedBox {
  Vec3 center = Vec3::Zero();
  Mat3 axes = Mat3::Identity();       // columns: orthonormal, right-handed, by decreasing extent
  Vec3 half_extents = Vec3::Zero();   // along each axis, >= 0

  Vec3 corner(int i) const;           // i in [0, 8): bit k set means +axis k
  double shortest_edge() const { return 2.0 * half_extents.minCoeff(); }
  // True when p lies in the box grown by `margin` on every side.
  bool contains(const Vec3& p, double margin = 0.0) const;
};

// Box around all `points`, axes from the eigenvectors of their covariance, extents tight.
// Axis signs are fixed so the box does not depend on the eigen solver's sign choice.
// Precondition: at least one point. Degenerate sets (one point, collinear, coplanar) give zero
// extents along the missing directions.
OrientedBox pca_oriented_box(const std::vector<Vec3>& points);
OrientedBox pca_oriented_box(const Points& points);

// The model's box, which the voxel grid follows: the PCA box, except where the PCA axes are
// ambiguous (two covariance eigenvalues within 20%: a cube, a cross, a rotor, a sphere). There
// the candidates are the PCA frame and the frames spanned by the normals of two of the largest
// faces. A model with half or more of its area facing along some candidate's axes (a machined
// part, a cross) gets the candidate aligning the most area (PCA's turn about a symmetry axis is
// set by rounding, so a rotated copy would get another grid); else the one with the least box
// volume, PCA's unless another is 2% smaller. Rotating the model rotates the box, except for
// round models without such faces, where PCA's turn stays arbitrary.
OrientedBox model_oriented_box(const Mesh& model);

// The box as a closed triangle mesh (8 vertices, 12 outward triangles), grown by `margin`.
Mesh box_mesh(const OrientedBox& box, double margin);

}  // namespace cagekit
