// Edits of a cage as a mesh (issue 24): move a vertex, split an edge, subdivide a face, collapse
// an edge, delete a vertex, flip an edge. Each edit takes a closed, 2-manifold, consistently
// oriented triangle cage and returns one that is again closed, 2-manifold and oriented, with the
// map from the old vertex numbers to the new, or throws EditRefused (nothing changed) saying why.
// Whether the edited cage still encloses the model is not decided here: check_cage says it
// (cage_checks.hpp), and callers choose to refuse or to show it.
//
// Written on the index arrays rather than on OpenMesh: each edit touches the two to three faces
// around one edge or vertex, and the numbering rules (kept vertices keep their order, new ones
// are appended) are the contract callers rely on to carry poses and animation keys along.
#pragma once
#include <string>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit {

// An edit that would break the cage's topology, or that names no vertex, edge or face of it.
struct EditRefused : Error {
  EditRefused(const std::string& why, bool names_nothing_) : Error(why), names_nothing(names_nothing_) {}
  bool names_nothing;  // the edit names no vertex, edge or face of the cage (else: topology)
};

// How an edit renumbers vertices. Kept vertices keep their relative order; removed ones map to
// -1; new vertices are appended in order, each an affine blend of old ones (a midpoint, a
// centroid), so that any pose of the old cage (rest, posed, an animation key) gives the new
// vertex's position in that pose the same way (apply_vertex_map).
struct VertexMap {
  std::vector<int> new_of_old;  // per old vertex: its new number, or -1 when removed
  struct Blend {
    std::vector<int> from;        // old vertex numbers
    std::vector<double> weights;  // summing to one
  };
  std::vector<Blend> appended;  // the new vertices, numbered after the kept ones
  int new_count() const;
  static VertexMap identity(int vertices);
};

// Positions of the old cage's vertices (#old x 3) -> the edited cage's (#new x 3).
Points apply_vertex_map(const Points& old_positions, const VertexMap& map);
// `first`, then `second` (a map of first's result): the map from first's old numbers to the end.
VertexMap compose(const VertexMap& first, const VertexMap& second);

struct EditResult {
  Mesh cage;
  VertexMap map;
};

// Vertex `v` to `to` (finite). Topology unchanged.
EditResult move_vertex(const Mesh& cage, int v, const Vec3& to);
// A new vertex at the midpoint of edge (i, j); the two faces beside the edge become four.
EditResult split_edge(const Mesh& cage, int i, int j);
// A new vertex at the centroid of the face with corners i, j, k (any order); it becomes three.
EditResult subdivide_face(const Mesh& cage, int i, int j, int k);
// Vertex j merges into vertex i (which keeps its position); the two faces beside the edge go.
// Refused when the cage would stop being a 2-manifold (the two vertices share a neighbour other
// than the edge's two opposite corners) or would have fewer than four vertices.
EditResult collapse_edge(const Mesh& cage, int i, int j);
// Vertex `v` removed and its hole filled: a fan from one of its neighbours (the edge to that
// neighbour collapsed into it). Of the neighbours whose fan keeps the cage a 2-manifold, the
// first, nearest first, whose fan turns no face over (a face's normal against its old one);
// else the nearest such. Refused when none keeps the topology.
EditResult delete_vertex(const Mesh& cage, int v);
// Edge (i, j) replaced by the other diagonal of its two faces. Refused when that diagonal is an
// edge already (the cage would stop being a 2-manifold).
EditResult flip_edge(const Mesh& cage, int i, int j);

// The faces around edge (i, j): the one that runs i -> j and the one that runs j -> i, or
// EditRefused when (i, j) is not an edge of the cage.
std::pair<int, int> edge_faces(const Mesh& cage, int i, int j);

}  // namespace cagekit
