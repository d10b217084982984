// Cage refinement by edge collapses (paper, section 3.5): coplanar merge, then close-vertex merge.
#pragma once
#include "core/mesh/mesh.hpp"
#include "core/mesh/model_clearance.hpp"

namespace cagekit {

struct RefineStats {
  int coplanar_merges = 0;  // collapses that kept the surface exactly (within the tolerance)
  int close_merges = 0;     // collapses by merge_close_vertices and simplify_cage
  int refused = 0;          // collapses or moves refused because they would break enclosure
  int shrink_moves = 0;     // vertex moves towards the model
};

// Collapses edges whose removal leaves the surface unchanged: the kept vertex lies on the plane
// of every face around the removed one (within `plane_tolerance`, model units) and no face
// flips. Merges coplanar faces and vertices inside straight crease lines; corners stay.
// Precondition: closed, 2-manifold, oriented triangle mesh. Throws Error otherwise.
Mesh merge_coplanar_faces(const Mesh& closed_mesh, double plane_tolerance, RefineStats* stats = nullptr);

// Collapses edges no longer than `delta`, shortest first (a priority queue; a refused edge is
// tried again only after a collapse next to it).
// A collapse is accepted only if the region it sweeps meets no part of the model, no face flips
// or degenerates, and no new face meets another face of the cage. So a cage that strictly
// enclosed the model and was free of self-intersections stays so.
Mesh merge_close_vertices(const Mesh& cage, double delta, const ModelClearance& model,
                          RefineStats* stats = nullptr);

// Collapses edges in order of increasing outward error, each onto the endpoint with the smaller
// error, until the cheapest collapse would move the surface outwards by more than about
// `max_distance` (model units). The error of a collapse is a lopsided version of Garland and
// Heckbert's quadric error: the sum of squared distances of the kept position to the planes
// of the input cage's faces around both endpoints (each plane once per vertex, lists merged on
// collapse), those it lies inside of weighted 0.3, compared with max_distance^2. Moving inwards
// costs less: it tightens the cage, and the acceptance rule of merge_close_vertices (which
// keeps enclosure) decides how far it may go.
// It stops early once the cage has `min_vertices` vertices (0: no such stop).
Mesh simplify_cage(const Mesh& cage, double max_distance, const ModelClearance& model,
                   RefineStats* stats = nullptr, int min_vertices = 0);

// Moves each vertex inwards along its normal by `step` (or half, or a quarter; a vertex whose
// quarter step is refused stays), four rounds, a vertex retried only if it or a neighbour moved,
// accepting a move only under the same conditions as merge_close_vertices, with the swept region
// tested 25% deeper than the move so the cage keeps some clearance from the model. Tightens the
// cage, which the voxel hull leaves up to a voxel away from the surface.
Mesh shrink_toward_model(const Mesh& cage, double step, const ModelClearance& model,
                         RefineStats* stats = nullptr);

}  // namespace cagekit
