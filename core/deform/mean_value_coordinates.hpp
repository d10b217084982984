// Mean value coordinates for closed triangle cages (Ju, Schaefer, Warren, "Mean Value
// Coordinates for Closed Triangular Meshes", SIGGRAPH 2005), with the paper's robust evaluation:
// a point at a cage vertex, on a face or an edge, or in the plane of a face.
#pragma once
#include <Eigen/Core>

#include "core/mesh/mesh.hpp"

namespace cagekit {

// Weights of point x with respect to the vertices of `cage` (closed, consistently oriented
// triangle mesh): w has cage.V.rows() entries, sums to one, and reproduces linear functions
// (sum_i w_i p_i = x). At a cage vertex (within 1e-12 of the cage diagonal) w is that vertex's
// unit vector; on a face or edge, the face's barycentric coordinates. Defined outside the cage too.
// This is the plain double-precision evaluation of the paper's pseudocode (angles by atan2, which
// stays accurate near pi, instead of 2 asin(l / 2)); the
// binding in cage_deformer.hpp uses a faster version of the same formulas.
Eigen::VectorXd mean_value_coordinates(const Mesh& cage, const Vec3& x);

}  // namespace cagekit
