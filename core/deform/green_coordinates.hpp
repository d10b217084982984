// Green coordinates for closed triangle cages (Lipman, Levin and Cohen-Or, "Green Coordinates",
// SIGGRAPH 2008): a point x inside the cage is
//   x = sum_i phi_i v_i + sum_j psi_j n_j
// (v_i the cage vertices, n_j the faces' outward unit normals), and a deformed cage maps it to
//   x' = sum_i phi_i v_i' + sum_j psi_j s_j n_j',
// with s_j the face's stretch (green_face_stretch): the deformation is quasi-conformal, details
// keep their shape. Defined inside the cage only (outside it, the identity does not hold).
#pragma once
#include <Eigen/Core>

#include "core/mesh/mesh.hpp"

namespace cagekit {

struct GreenCoordinates {
  Eigen::VectorXd phi;  // one per cage vertex
  Eigen::VectorXd psi;  // one per cage face
};

// The paper's pseudo-code in plain double precision (GCTriInt for each of the face's three
// triangles about x's projection and the three about x itself), with its robust treatment of x
// near a face's plane (a face whose w vanishes adds nothing to phi). The binding in
// cage_deformer.hpp uses a faster closed form of the same integrals (green_kernel.hpp).
GreenCoordinates green_coordinates(const Mesh& cage, const Vec3& x);

// s_j of every face: sqrt(|u'|^2 |v|^2 - 2 (u'.v')(u.v) + |v'|^2 |u|^2) / (sqrt(8) area_j), with
// u, v the face's edge vectors from its first corner at rest and u', v' deformed; 1 for a
// rigid motion, k for a scaling by k. `deformed` has the rest cage's vertex count.
Eigen::VectorXd green_face_stretch(const Mesh& rest, const Points& deformed);

// s_j n_j' of one face: rest corners (a, b, c) and deformed corners (a2, b2, c2).
Vec3 green_face_term(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& a2, const Vec3& b2, const Vec3& c2);

// The terms s_j n_j' of every face (#faces x 3): what psi multiplies.
Points green_face_terms(const Mesh& rest, const Points& deformed);

}  // namespace cagekit
