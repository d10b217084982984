// Tightening: the enclosing cage with the least volume the project can make at a vertex budget.
// A start with fewer than twice the budget's vertices is subdivided first (the same surface).
// The cage then goes down to twice, then 1.4 times the budget, tightened at each, then to the
// budget, with three kinds of edits, each accepted only when it keeps the cage closed,
// 2-manifold, free of self-intersections and strictly around the model (the exact tests of
// refinement):
// 1. Volume-optimal collapses (after Sander et al. 2000, "Silhouette clipping", progressive
//    hulls): each edge collapse places the merged vertex by a small linear program that
//    minimises the volume the collapse adds, outside the planes of the faces around both
//    endpoints; the collapse adding the least volume goes first; the merged vertex then moves
//    as in 2.
// 2. Vertex moves: each vertex goes where it removes the most volume with its neighbours fixed
//    while the model's vertices stay behind its faces (a linear program: the plane of a face
//    through two fixed corners is linear in the third), or as far towards there as the exact
//    tests allow (halving), or else against its volume gradient (bisection), keeping a margin.
//    A move never adds volume.
// 3. Edge flips that remove volume (the tetrahedron between the two diagonals).
// No edit makes a face with an angle below min_angle_degrees (tightness must not come from slivers).
#pragma once
#include <functional>

#include "core/mesh/mesh.hpp"
#include "core/mesh/model_clearance.hpp"

namespace cagekit {

struct TightenOptions {
  int max_vertices = 0;            // collapse down to this many vertices (0: no collapses)
  int sweeps = 3;                  // rounds of inward moves and flips after the collapses
  double min_angle_degrees = 7.5;  // no edited face gets a smaller angle
  double margin = 1e-3;            // model units: inward moves keep about this far from the model
  std::function<bool()> keep_going;  // if set, asked often; false: tighten_cage throws Cancelled
  // >= 0: mirror mode (symmetric cages). The start and the model are exactly symmetric across
  // the plane where this coordinate is 0 (the start: mirrored_half's output); so is the result.
  // Every edit is made with its mirror image (see Mirror in tighten_cage.cpp).
  int mirror_axis = -1;
};

struct TightenStats {
  int collapses = 0, moves = 0, flips = 0, refused = 0;
  double collapse_ms = 0.0, sweep_ms = 0.0;
};

// start: closed, 2-manifold, oriented outward, free of self-intersections, strictly enclosing
// the model that `model` was built from (same coordinates). Returns a cage with the same
// guarantees and at most max_vertices vertices when the model allows it (collapses stop where
// every one left would break a guarantee); without collapses (max_vertices 0) its volume is no
// larger than the start's. Throws Error for a non-manifold start, Cancelled when keep_going
// says so. model_vertices: the model's vertices (they guide the moves; the exact tests decide).
Mesh tighten_cage(const Mesh& start, const Points& model_vertices, const ModelClearance& model,
                  const TightenOptions& options, TightenStats* stats = nullptr);

// Mirror mode's start (symmetric cages): each vertex nearer than `reach_edges` mean edge lengths
// to the plane where coordinate `axis` is 0 goes onto it, nearest first, where it has neighbours
// on both sides, no face would lie in the plane, and the move keeps the cage enclosing the model
// and free of self-intersections (the exact tests); the others stay. Cutting the result at the
// plane then makes no slivers at those vertices.
Mesh snap_to_plane(const Mesh& cage, const ModelClearance& model, int axis, double reach_edges);

}  // namespace cagekit
