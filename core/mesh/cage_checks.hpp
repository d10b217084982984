// Verification of a cage against its model: the product's promise, checked after every run.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit {

struct CageChecks {
  bool closed = false;             // no border edge
  bool manifold = false;           // every edge two faces, every vertex one fan
  bool oriented_outward = false;   // consistent orientation and positive volume
  bool self_intersecting = true;   // PMP::does_self_intersect
  int64_t vertices_outside = -1;   // model vertices not strictly inside (Side_of_triangle_mesh)
  bool surfaces_intersect = true;  // a model triangle meets a cage triangle (exact, ModelClearance)
  bool encloses = false;           // all of the above hold: the model is strictly inside

  bool all_pass() const { return encloses; }
  // Names of the failed checks, comma separated ("" when all pass).
  std::string failures() const;
};

// Runs every check. The model may be open, non-manifold or self-intersecting (only its vertices
// and triangles are used); the cage must be a triangle mesh. Never throws for bad geometry: a
// cage that cannot be examined fails the checks it could not pass.
CageChecks check_cage(const Mesh& cage, const Mesh& model);

// The closed triangle mesh meets itself anywhere but in shared corners and edges
// (PMP::does_self_intersect, as the check above).
bool self_intersects(const Mesh& closed_mesh);

// The faces (indices, ascending, each once) that meet another face of the mesh anywhere but in
// shared corners and edges (PMP::self_intersections): empty when self_intersects is false.
std::vector<int> self_intersecting_faces(const Mesh& closed_mesh);

// The model with its faces oriented consistently and outward, component by component (CGAL
// orient_polygon_soup and orient_to_bound_a_volume), for volumes and moments of files whose faces
// point every which way. A model that already is consistently oriented, or that CGAL cannot
// orient (open, non-manifold), is returned as it is.
Mesh outward_oriented(const Mesh& model);
// No face to turn: outward_oriented would return the model as it is.
bool is_outward_oriented(const Mesh& model);

// Points not strictly inside a closed, oriented triangle mesh (CGAL Side_of_triangle_mesh; a
// point on the surface counts as outside). Parallel (OpenMP).
int64_t count_points_not_inside(const Mesh& closed_mesh, const Points& points);

}  // namespace cagekit
